#include "rose/translate/translator_registry.h"

#include <gtest/gtest.h>

#include <string>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::translate {
namespace {

// The UsageError's message for `spec` and `request` (the test fails when there is none).
std::string usage_error(const std::string& spec, const TranslatorRequest& request) {
  try {
    make_translator_factory(spec, request);
  } catch (const core::UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << spec << ": no usage error";
  return "";
}

TEST(TranslatorRegistry, PhysicsMakesEachWeatherAsOftenAsAsked) {
  TranslatorRequest request;
  request.weathers = {"night", "fog"};
  const TranslatorFactory factory = make_translator_factory("physics", request);
  EXPECT_EQ(factory.weathers, request.weathers);
  EXPECT_FALSE(factory.network_name.has_value());
  EXPECT_EQ(factory.preferred_batch, 1u);
  for (int time = 0; time < 2; ++time) {
    EXPECT_EQ(factory.make("night")->id(), "night");
    EXPECT_EQ(factory.make("fog")->id(), "fog");
  }
}

TEST(TranslatorRegistry, RefusesWhatDoesNotFitByName) {
  TranslatorRequest physics;
  physics.weathers = {"fog"};
  EXPECT_NE(usage_error("lidar", physics)
                .find("unknown translator 'lidar' (physics, or "
                      "torchscript:FILE.pt"),
            std::string::npos);
  EXPECT_NE(usage_error("physics:fog", physics).find("unknown translator 'physics:fog'"),
            std::string::npos);
  EXPECT_NE(usage_error("torchscript:", physics).find("unknown translator 'torchscript:'"),
            std::string::npos);

  TranslatorRequest unknown_weather;
  unknown_weather.weathers = {"fog", "hail"};
  EXPECT_NE(usage_error("physics", unknown_weather).find("'hail'"), std::string::npos);
  EXPECT_NE(usage_error("physics", unknown_weather)
                .find("fog, identity, night, rain, rig-defocus, rig-delay, rig-exposure, "
                      "rig-rotation, rig-vshift, rig-white-balance, snow"),
            std::string::npos);
  EXPECT_NE(usage_error("physics", TranslatorRequest{}).find("no weather"), std::string::npos);

  TranslatorRequest fused = physics;
  fused.network.stereo_fuse = true;
  EXPECT_NE(usage_error("physics", fused).find("--stereo-fuse is for torchscript"),
            std::string::npos);

  TranslatorRequest two_weathers;
  two_weathers.weathers = {"night", "fog"};
  EXPECT_NE(usage_error("torchscript:net.pt", two_weathers).find("makes one weather"),
            std::string::npos);
}

}  // namespace
}  // namespace rose::translate
