#include "rose/translate/weather_spec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/translate/camera_model.h"
#include "rose/translate/translator.h"
#include "test_support.h"

namespace rose::translate {
namespace {

TEST(WeatherSpec, EveryPhysicsWeatherHasAPresetWithFiveSeverities) {
  const auto folder = data::default_manifest_folder() / "weather";
  const auto folders = preset_folders(data::default_manifest_folder());
  for (const std::string& weather : physics_weathers()) {
    const WeatherPreset preset = load_weather_preset(find_weather_preset(folders, weather));
    EXPECT_EQ(preset.weather, weather);
    if (weather == "identity") continue;
    EXPECT_EQ(preset.severities.size(), 5u) << weather;
    EXPECT_EQ(preset.default_severity, 3) << weather;
  }
  const WeatherPreset fog = load_weather_preset(folder / "fog.yaml");
  EXPECT_EQ(resolve_weather(fog, 1).get("visibility_m"), 300.0);
  EXPECT_EQ(resolve_weather(fog, 5).get("visibility_m"), 30.0);
  // `camera: true` brings the camera's parameters, with their ranges, into the resolved spec.
  EXPECT_TRUE(fog.camera);
  EXPECT_EQ(resolve_weather(fog, 3).get("camera_full_well_e"),
            camera_parameter_defaults().at("camera_full_well_e").value);
  EXPECT_EQ(resolve_weather(fog, 3, {{"camera_max_gain", 2.0}}).get("camera_max_gain"), 2.0);
  EXPECT_THROW(resolve_weather(fog, 3, {{"camera_max_gain", 0.5}}), core::UsageError);
  EXPECT_FALSE(load_weather_preset(folder / "identity.yaml").camera);
}

TEST(WeatherSpec, RigPresetsAreFoundBesideTheWeathersAndCheckedAlike) {
  const auto manifests = data::default_manifest_folder();
  const auto folders = preset_folders(manifests);
  EXPECT_EQ(find_weather_preset(folders, "fog"), manifests / "weather" / "fog.yaml");
  EXPECT_EQ(find_weather_preset(folders, "rig-vshift"), manifests / "rig" / "rig-vshift.yaml");
  try {
    find_weather_preset(folders, "rig-shift");
    ADD_FAILURE() << "a weather without a preset was found";
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("rig-shift"), std::string::npos) << error.what();
  }
  // A rig preset goes through the same schema: a misspelt key, at the top or in a severity, is
  // refused by name.
  testing::TemporaryFolder folder;
  const std::string body =
      "weather: rig-vshift\nseverities:\n  3: {vertical_shift_px: 2}\n"
      "ranges: {vertical_shift_px: [-50, 50]}\n";
  testing::write_text(folder / "rig-vshift.yaml", body);
  EXPECT_EQ(load_weather_preset(find_weather_preset({folder.path()}, "rig-vshift"))
                .severities.at(3)
                .at("vertical_shift_px"),
            2.0);
  testing::write_text(folder / "rig-vshift.yaml", body + "defualt_severity: 3\n");
  try {
    load_weather_preset(folder / "rig-vshift.yaml");
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.problem(), "defualt_severity: unknown key");
  }
  testing::write_text(
      folder / "rig-vshift.yaml",
      "weather: rig-vshift\nseverities:\n  3: {vertical_shift_px: 2, vertical_shfit_px: 2}\n"
      "ranges: {vertical_shift_px: [-50, 50]}\n");
  try {
    load_weather_preset(folder / "rig-vshift.yaml");
    ADD_FAILURE() << "a misspelt parameter was accepted";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("vertical_shfit_px"), std::string::npos)
        << error.what();
  }
}

TEST(WeatherSpec, OverridesWinAndUnknownSeveritiesAreRefused) {
  WeatherPreset preset;
  preset.weather = "fog";
  preset.shared = {{"heterogeneity", 0.3}};
  preset.severities = {{1, {{"visibility_m", 1000}}}, {2, {{"visibility_m", 600}}}};
  preset.ranges = {{"heterogeneity", {0, 1}}, {"visibility_m", {1, 1e6}}};
  preset.default_severity = 2;
  const WeatherSpec spec = resolve_weather(preset, 0, {{"heterogeneity", 0.0}});
  EXPECT_EQ(spec.severity, 2);
  EXPECT_EQ(spec.get("visibility_m"), 600.0);
  EXPECT_EQ(spec.get("heterogeneity"), 0.0);
  EXPECT_EQ(spec.parameters_json(), R"({"heterogeneity":0.0,"visibility_m":600.0})");
  EXPECT_THROW(resolve_weather(preset, 4), core::UsageError);
  EXPECT_THROW(spec.get("rain_rate_mm_h"), core::UsageError);
}

TEST(WeatherSpec, OverridesMustBeFiniteAndInTheSchema) {
  WeatherPreset preset;
  preset.weather = "rain";
  preset.shared = {{"near_m", 1.0}, {"far_m", 20.0}};
  preset.ranges = {{"near_m", {0.1, 1000}}, {"far_m", {0.2, 10000}}, {"rain_rate_mm_h", {0, 500}}};
  preset.increasing = {{"near_m", "far_m"}};
  preset.severities = {{3, {{"rain_rate_mm_h", 30}}}};
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL, -1.0, 501.0}) {
    try {
      resolve_weather(preset, 3, {{"rain_rate_mm_h", bad}});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const core::UsageError& error) {
      EXPECT_NE(std::string(error.what()).find("rain_rate_mm_h"), std::string::npos)
          << error.what();
    }
  }
  EXPECT_THROW(resolve_weather(preset, 3, {{"near_m", 30.0}}), core::UsageError);  // near >= far
  // Another weather's parameter is left to that weather; one of no weather is a typo.
  EXPECT_EQ(resolve_weather(preset, 3, {{"visibility_m", 50.0}}).parameters.count("visibility_m"),
            0u);
  EXPECT_NO_THROW(require_known_overrides({preset}, {{"far_m", 30.0}}));
  try {
    require_known_overrides({preset}, {{"rain_rate", 30.0}});
    ADD_FAILURE() << "a typo was accepted";
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("rain: far_m, near_m, rain_rate_mm_h"),
              std::string::npos)
        << error.what();
  }
}

TEST(WeatherSpec, PresetsAreCheckedAgainstTheirOwnSchema) {
  testing::TemporaryFolder folder;
  testing::write_text(folder / "fog.yaml", "weather: fog\nseverities:\n  3: {visibility_m: 300}\n");
  EXPECT_THROW(load_weather_preset(folder / "fog.yaml"), core::FileError);  // no range
  testing::write_text(folder / "fog.yaml",
                      "weather: fog\nseverities:\n  3: {visibility_m: .nan}\n"
                      "ranges: {visibility_m: [1, 1000]}\n");
  EXPECT_THROW(load_weather_preset(folder / "fog.yaml"), core::FileError);
  testing::write_text(folder / "fog.yaml",
                      "weather: fog\nseverities:\n  3: {visibility_m: 300}\n"
                      "ranges: {visibility_m: [1, 1000]}\n");
  EXPECT_EQ(load_weather_preset(folder / "fog.yaml").ranges.size(), 1u);
  // Every parameter with a range has a value at every severity: translators have no defaults.
  testing::write_text(folder / "fog.yaml",
                      "weather: fog\nseverities:\n  2: {visibility_m: 300, guided_radius: 4}\n"
                      "  3: {visibility_m: 200}\nranges: {visibility_m: [1, 1000], "
                      "guided_radius: [0, 200]}\n");
  try {
    load_weather_preset(folder / "fog.yaml");
    ADD_FAILURE() << "a parameter without a value at severity 3 was accepted";
  } catch (const core::FileError& error) {
    EXPECT_NE(
        std::string(error.what()).find("'guided_radius' has a range and no value at severity 3"),
        std::string::npos)
        << error.what();
  }
  // A key no preset has (a typo) is refused by name, as a recipe's is.
  testing::write_text(folder / "fog.yaml",
                      "weather: fog\nseverities:\n  3: {visibility_m: 300}\n"
                      "ranges: {visibility_m: [1, 1000]}\ndefault_severty: 2\n");
  try {
    load_weather_preset(folder / "fog.yaml");
    ADD_FAILURE() << "a misspelt key was accepted";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.problem(), "default_severty: unknown key");
  }
  // Found by fuzz_weather_preset: a severity that is not a number, a document that is a scalar.
  for (const char* text : {"weather: fog\nseverities:\n  x: {a: b}\n", "just text\n",
                           "weather: [fog]\n", "weather: fog\ndefault_severity: high\n"}) {
    testing::write_text(folder / "bad.yaml", text);
    EXPECT_THROW(load_weather_preset(folder / "bad.yaml"), core::FileError) << text;
  }
}

TEST(WeatherSpec, ParsesOverrides) {
  EXPECT_EQ(parse_override("visibility_m=150"),
            (std::pair<std::string, double>{"visibility_m", 150}));
  EXPECT_THROW(parse_override("visibility_m"), core::UsageError);
  EXPECT_THROW(parse_override("visibility_m=far"), core::UsageError);
  testing::TemporaryFolder folder;
  testing::write_text(folder / "o.yaml", "visibility_m: 50\nheterogeneity: 0\n");
  EXPECT_EQ(load_overrides(folder / "o.yaml").at("visibility_m"), 50.0);
  testing::write_text(folder / "bad.yaml", "visibility_m: very\n");
  EXPECT_THROW(load_overrides(folder / "bad.yaml"), core::FileError);
  // Found by fuzz_weather_preset: a key that is itself a map or a list.
  for (const char* text : {"? {a: b}\n: 1\n", "? [a, b]\n: 1\n", "? gmg$s: x\n"}) {
    testing::write_text(folder / "bad.yaml", text);
    EXPECT_THROW(load_overrides(folder / "bad.yaml"), core::FileError) << text;
    EXPECT_THROW(load_weather_preset(folder / "bad.yaml"), core::FileError) << text;
  }
  testing::write_text(folder / "bad.yaml", "weather: fog\nparameters:\n  ? [a]\n  : 1\n");
  EXPECT_THROW(load_weather_preset(folder / "bad.yaml"), core::FileError);
}

}  // namespace
}  // namespace rose::translate
