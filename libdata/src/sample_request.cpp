#include "rose/data/sample_request.h"

#include "rose/core/common_options.h"
#include "rose/core/setting_text.h"

namespace rose::data {

namespace {

using Request = SampleRequest;
using core::Option;
using core::within;

constexpr int kLeastSide = 16, kMostSide = 16384;

// --size WIDTHxHEIGHT, each side whole and within [kLeastSide, kMostSide].
Option<Request> size_row() {
  Option<Request> row = core::make_option<Request>(
      "size",
      "Image size WIDTHxHEIGHT, " + std::to_string(kLeastSide) + " to " +
          std::to_string(kMostSide) + " per side",
      core::OptionForm::kValue,
      [](core::SettingsReader& from, Request& into) {
        const std::string text = from.text("size", "");
        const std::size_t x = text.find('x');
        const std::optional<int> width =
            x == std::string::npos ? std::nullopt : core::whole_number<int>(text.substr(0, x));
        const std::optional<int> height =
            x == std::string::npos ? std::nullopt : core::whole_number<int>(text.substr(x + 1));
        if (!width || !height || *width < kLeastSide || *width > kMostSide ||
            *height < kLeastSide || *height > kMostSide)
          from.fail("size", "'" + text + "' is not WIDTHxHEIGHT with sides of " +
                                std::to_string(kLeastSide) + " to " + std::to_string(kMostSide));
        into.scene.width = *width;
        into.scene.height = *height;
      },
      [](const Request& request) {
        return nlohmann::json(std::to_string(request.scene.width) + "x" +
                              std::to_string(request.scene.height));
      });
  row.value_name = "WxH";
  return row;
}

}  // namespace

const core::OptionTable<SampleRequest>& sample_request_options() {
  using Scene = StreetSceneOptions;
  const auto scene = [](Option<Scene> row) { return within(&Request::scene, std::move(row)); };
  static const core::OptionTable<Request> table(
      "rose-synth sample",
      {
          core::text_option("out", &Request::out, "Output folder").required_option(),
          scene(core::number_option("frames", &Scene::frames, 1, 100000, "Number of stereo pairs")),
          size_row(),
          scene(core::seed_option(&Scene::seed, "Scene seed")),
          scene(core::named_option("look", &Scene::look, street_look_from_name, street_look_name,
                                   "city (the sample) or suburb: a second domain with other "
                                   "textures, lighting and layout, for adapting to scenes a "
                                   "network did not train on")),
          scene(core::number_option("texture_scale", &Scene::texture_scale, 0.05, 20.0,
                                    "Size of every texture's grain, relative to the sample's")),
          scene(core::switch_option("varied", &Scene::varied,
                                    "Each frame draws its own texture grain (0.5 to 2 times "
                                    "--texture-scale), and the city its own sun, light level and "
                                    "colour: a source set that covers more than one appearance, "
                                    "for pre-training that must carry over to other scenes")),
      });
  return table;
}

}  // namespace rose::data
