#include "rose/translate/translator_registry.h"

#include <utility>

#include "rose/core/error.h"

namespace rose::translate {

namespace {

// The one loaded network behind every translator a torchscript factory returns: the file is
// read once, and its forwards are serialised by the translator itself.
class SharedTranslator : public Translator {
 public:
  explicit SharedTranslator(std::shared_ptr<const Translator> loaded)
      : loaded_(std::move(loaded)) {}
  std::string id() const override { return loaded_->id(); }
  std::string version() const override { return loaded_->version(); }
  bool needs_depth() const override { return loaded_->needs_depth(); }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override {
    return loaded_->translate(scene, weather, seed);
  }
  std::vector<TranslatedPair> translate_batch(
      const std::vector<const StereoScene*>& scenes, const WeatherSpec& weather,
      const std::vector<std::uint64_t>& seeds) const override {
    return loaded_->translate_batch(scenes, weather, seeds);
  }

 private:
  std::shared_ptr<const Translator> loaded_;
};

TranslatorFactory physics_factory(const std::string&, const TranslatorRequest& request) {
  if (request.network.stereo_fuse)
    throw core::UsageError(
        "--stereo-fuse is for torchscript translators (physics ones are "
        "stereo-consistent by construction)");
  if (request.weathers.empty()) throw core::UsageError("physics: no weather to synthesise");
  for (const std::string& weather : request.weathers)
    make_physics_translator(weather);  // an unknown weather: its error, listing the known ones
  TranslatorFactory factory;
  factory.weathers = request.weathers;
  factory.make = make_physics_translator;
  return factory;
}

TranslatorFactory torchscript_factory(const std::string& file, const TranslatorRequest& request) {
  if (request.weathers.size() > 1)
    throw core::UsageError("a torchscript translator makes one weather; give one --weather");
  LoadedTranslator loaded = load_torchscript_translator(file, request.network, request.warnings);
  TranslatorFactory factory;
  factory.weathers =
      request.weathers.empty() ? std::vector<std::string>{loaded.weather} : request.weathers;
  factory.network_name = loaded.name;
  factory.preferred_batch = loaded.preferred_batch;
  std::shared_ptr<const Translator> network = std::move(loaded.translator);
  factory.make = [network](const std::string&) -> std::unique_ptr<Translator> {
    return std::make_unique<SharedTranslator>(network);
  };
  return factory;
}

}  // namespace

TranslatorFactory make_translator_factory(const std::string& spec,
                                          const TranslatorRequest& request) {
  const std::size_t colon = spec.find(':');
  const std::string scheme = spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  // "physics" takes no argument; a network needs its file.
  const bool well_formed = scheme == "physics" ? colon == std::string::npos
                                               : colon != std::string::npos && !argument.empty();
  if (scheme == "physics" && well_formed) return physics_factory(argument, request);
  if (scheme == "torchscript" && well_formed) return torchscript_factory(argument, request);
  throw core::UsageError("unknown translator '" + spec + "' (" + translator_spec_help() + ")");
}

std::string translator_spec_help() {
  return "physics, or torchscript:FILE.pt (an exported image-to-image network; a program: "
         "loading it runs its code, give only files you trust)";
}

}  // namespace rose::translate
