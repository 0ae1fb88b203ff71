// A weather's folder and split label: one name, qualified the same way in both.

#include "rose/data/rendition_name.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rose::data
