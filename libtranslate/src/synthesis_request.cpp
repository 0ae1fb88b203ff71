#include "rose/translate/synthesis_request.h"

#include "rose/core/common_options.h"
#include "rose/core/text_list.h"
#include "rose/translate/translator.h"
#include "rose/translate/translator_registry.h"

namespace rose::translate {

namespace {

using Request = SynthesisRequest;

std::string weather_help() {
  std::vector<std::string> weathers, corruptions;
  for (const std::string& name : physics_weathers())
    (name.rfind("rig-", 0) == 0 ? corruptions : weathers).push_back(name);
  return "Comma-separated weathers (default: " + core::joined(default_physics_weathers()) +
         "): physics " + core::joined(weathers) + ", or the stereo-rig corruptions " +
         core::joined(corruptions) +
         " (the built-in sample only; docs/rig.md); the label of a "
         "torchscript translator's output (default: its rose.json)";
}

}  // namespace

std::vector<std::string> default_physics_weathers() { return {"night", "fog", "rain"}; }

const core::OptionTable<SynthesisRequest>& synthesis_request_options() {
  static const core::OptionTable<Request> table(
      "rose-synth run",
      {
          core::text_option("db", &Request::db, "Catalog file").not_recorded().required_option(),
          core::text_option("out", &Request::out, "Output folder").required_option(),
          core::list_option("weather", &Request::weather, weather_help()),
          core::text_option("translator", &Request::translator, translator_spec_help()),
          core::number_option<Request, std::size_t>(
              "batch", &Request::batch, 1, 4096,
              "Pairs per network forward (torchscript; default: by device, one view per forward "
              "on the CPU, 4 pairs per forward on CUDA)")
              .showing_default(""),
          core::forward_timeout_option(&Request::timeout),
          core::device_option(&Request::device, "torchscript translators"),
          core::switch_option("stereo_fuse", &Request::stereo_fuse,
                              "torchscript: make the right view agree with the left one where the "
                              "ground truth says both see the same surface"),
          core::number_option("severity", &Request::severity, 0, 5,
                              "1-5 (0: each weather's default, 3); selects manifests/weather and "
                              "manifests/rig presets"),
          core::text_option("params", &Request::params, "YAML file of key: value overrides")
              .not_recorded(),
          core::repeated_option("set", &Request::set,
                                "Override a parameter: key=value (repeatable)")
              .not_recorded(),
          core::resolved_value<Request>(
              "overrides",
              [](const Request& request) { return nlohmann::json(request.overrides); }),
          core::seed_option(&Request::seed, "Global seed (0 to 2^64-1)"),
          core::jobs_option(&Request::jobs),
          core::switch_option("force", &Request::force, "Redo finished items").not_recorded(),
          core::shard_option(&Request::shard),
          core::choice_option("format", &Request::format, {"png", "jpg"},
                              "png or jpg (default: the input's format)"),
          core::positive_option("max_inconsistency", &Request::max_inconsistency,
                                "Mark renditions whose consistency score exceeds this as rejected")
              .showing_default(""),
          core::text_option(
              "depth", &Request::depth,
              "Where the weathers that need depth (fog, rain, night, snow) take it from; required "
              "for them, no default: a rose-bench predictor (sgbm, raft-stereo:FILE, rose:FILE, "
              "dir:DIR, ...) that estimates it from the clear pair, once per sample, cached in "
              "OUT/.depth, so no label reaches the images (what the self-supervised training "
              "steps take), or gt, the sample's ground truth (test renditions; rose-train refuses "
              "them unless its recipe says rendition_depth: any)"),
          core::repeated_option("depth_params", &Request::depth_params,
                                "A parameter of the --depth predictor: key=value (repeatable)")
              .named_on_command_line("depth-param"),
          core::text_option("split", &Request::split, "Only samples of this split"),
          core::text_option("dataset", &Request::dataset, "Only samples of this dataset"),
          core::list_option("sequences", &Request::sequences,
                            "Only samples of these sequences (comma-separated); with --dataset, a "
                            "name of one of its manifest's sequence_lists (e.g. good_visibility) "
                            "stands for its sequences, so the renditions are those a recipe "
                            "selecting it trains on"),
          core::text_option("source_weather", &Request::source_weather,
                            "Translate the samples with this weather label (e.g. DrivingStereo's "
                            "sunny)"),
          core::switch_option("quiet", &Request::quiet, "No progress output").not_recorded(),
      });
  return table;
}

}  // namespace rose::translate
