// A weather's folder and split label: one name, qualified the same way in both.

#include "rose/data/rendition_name.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"

namespace rose::data {
namespace {

TEST(RenditionName, FolderAndLabelComeFromTheSameParts) {
  EXPECT_EQ(preset_rendition_name("fog", 3, 3).folder, "fog");
  EXPECT_EQ(preset_rendition_name("fog", 3, 3).split_label, "syn-fog");
  EXPECT_EQ(preset_rendition_name("rain", 1, 3).folder, "rain_s1");
  EXPECT_EQ(preset_rendition_name("rain", 1, 3).split_label, "syn-rain-s1");
  EXPECT_EQ(network_rendition_name("night", "turbo").folder, "night_turbo");
  EXPECT_EQ(network_rendition_name("night", "turbo").split_label, "syn-night-turbo");
}

TEST(RenditionName, EveryFolderNamesOneWeatherAndOneSeverityOrNetwork) {
  // night_s5 is the physics night at severity 5: a network of that name would share its folder.
  EXPECT_THROW(network_rendition_name("night", "s5"), core::UsageError);
  EXPECT_THROW(network_rendition_name("night", "S5"), core::UsageError);
  EXPECT_THROW(network_rendition_name("night", ""), core::UsageError);
  // night_turbo is night's network turbo, never a weather "night_turbo".
  EXPECT_THROW(preset_rendition_name("night_turbo", 3, 3), core::UsageError);
  EXPECT_THROW(network_rendition_name("heavy_rain", "turbo"), core::UsageError);
  EXPECT_EQ(network_rendition_name("rain", "turbo_v2").folder, "rain_turbo_v2");
  EXPECT_EQ(network_rendition_name("night", "s").folder, "night_s");
  EXPECT_EQ(network_rendition_name("night", "s5x").folder, "night_s5x");
  EXPECT_EQ(network_rendition_name("night", "sd-turbo").split_label, "syn-night-sd-turbo");
}

}  // namespace
}  // namespace rose::data
