#pragma once

// Weather for the translator tests from the presets that rose-synth reads (manifests/weather and
// manifests/rig, found as rose-synth finds them), so
// that every test runs weather someone synthesises; a test that wants a simpler scene says what it
// changes as overrides, which are checked against the preset's ranges.

#include <map>
#include <string>

#include "rose/data/dataset_manifest.h"
#include "rose/translate/weather_spec.h"

namespace rose::testing {

// `weather` at `severity` (0: the preset's default) with `overrides`.
inline translate::WeatherSpec preset_weather(const std::string& weather, int severity = 0,
                                             const std::map<std::string, double>& overrides = {}) {
  return translate::resolve_weather(
      translate::load_weather_preset(translate::find_weather_preset(
          translate::preset_folders(data::default_manifest_folder()), weather)),
      severity, overrides);
}

}  // namespace rose::testing
