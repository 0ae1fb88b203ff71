#include "rose/translate/weather_spec.h"

#include <gtest/gtest.h>

#include "rose/data/dataset_manifest.h"
#include "rose/data/error.h"
#include "rose/translate/translator.h"
#include "test_support.h"

namespace rose::translate {
namespace {

TEST(WeatherSpec, EveryPhysicsWeatherHasAPresetWithFiveSeverities) {
  const auto folder = data::default_manifest_folder() / "weather";
  for (const std::string& weather : physics_weathers()) {
    const WeatherPreset preset = load_weather_preset(folder / (weather + ".yaml"));
    EXPECT_EQ(preset.weather, weather);
    if (weather == "identity") continue;
    EXPECT_EQ(preset.severities.size(), 5u) << weather;
    EXPECT_EQ(preset.default_severity, 3) << weather;
  }
  const WeatherPreset fog = load_weather_preset(folder / "fog.yaml");
  EXPECT_EQ(resolve_weather(fog, 1).get("visibility_m"), 1000.0);
  EXPECT_EQ(resolve_weather(fog, 5).get("visibility_m"), 75.0);
}

TEST(WeatherSpec, OverridesWinAndUnknownSeveritiesAreRefused) {
  WeatherPreset preset;
  preset.weather = "fog";
  preset.shared = {{"heterogeneity", 0.3}};
  preset.severities = {{1, {{"visibility_m", 1000}}}, {2, {{"visibility_m", 600}}}};
  preset.default_severity = 2;
  const WeatherSpec spec = resolve_weather(preset, 0, {{"heterogeneity", 0.0}});
  EXPECT_EQ(spec.severity, 2);
  EXPECT_EQ(spec.get("visibility_m"), 600.0);
  EXPECT_EQ(spec.get("heterogeneity"), 0.0);
  EXPECT_EQ(spec.parameters_json(), R"({"heterogeneity":0.0,"visibility_m":600.0})");
  EXPECT_THROW(resolve_weather(preset, 4), data::UsageError);
  EXPECT_THROW(spec.get("rain_rate_mm_h"), data::UsageError);
}

TEST(WeatherSpec, ParsesOverrides) {
  EXPECT_EQ(parse_override("visibility_m=150"), (std::pair<std::string, double>{"visibility_m", 150}));
  EXPECT_THROW(parse_override("visibility_m"), data::UsageError);
  EXPECT_THROW(parse_override("visibility_m=far"), data::UsageError);
  testing::TemporaryFolder folder;
  testing::write_text(folder / "o.yaml", "visibility_m: 50\nheterogeneity: 0\n");
  EXPECT_EQ(load_overrides(folder / "o.yaml").at("visibility_m"), 50.0);
  testing::write_text(folder / "bad.yaml", "visibility_m: very\n");
  EXPECT_THROW(load_overrides(folder / "bad.yaml"), data::FileError);
}

}  // namespace
}  // namespace rose::translate
