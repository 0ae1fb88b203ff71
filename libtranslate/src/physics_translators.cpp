#include "fog_translator.h"
#include "identity_translator.h"
#include "independent_views.h"
#include "night_translator.h"
#include "rain_translator.h"
#include "rig_alignment_translators.h"
#include "rig_camera_translators.h"
#include "rig_delay_translator.h"
#include "rose/core/named_registry.h"
#include "rose/translate/translator.h"
#include "snow_translator.h"

namespace rose::translate {

namespace {

template <typename Physics>
std::unique_ptr<Translator> make() {
  return std::make_unique<Physics>();
}

const core::NamedRegistry<Translator>& physics_registry() {
  static const core::NamedRegistry<Translator> translators(
      "weather", {{"fog", make<FogTranslator>},
                  {"identity", make<IdentityTranslator>},
                  {"night", make<NightTranslator>},
                  {"rain", make<RainTranslator>},
                  {"snow", make<SnowTranslator>},
                  // The stereo-rig corruptions (docs/rig.md): presets in manifests/rig.
                  {"rig-defocus", make<DefocusTranslator>},
                  {"rig-delay", make<DelayTranslator>},
                  {"rig-exposure", make<ExposureMismatchTranslator>},
                  {"rig-rotation", make<RotationTranslator>},
                  {"rig-vshift", make<VerticalShiftTranslator>},
                  {"rig-white-balance", make<WhiteBalanceMismatchTranslator>}});
  return translators;
}

}  // namespace

std::vector<std::string> physics_weathers() { return physics_registry().names(); }

std::unique_ptr<Translator> make_physics_translator(const std::string& weather) {
  return with_independent_views(physics_registry().make(weather));
}

}  // namespace rose::translate
