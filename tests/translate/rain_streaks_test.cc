#include "rose/translate/rain_streaks.h"

#include <gtest/gtest.h>

#include <cmath>

#include "preset_weather.h"
#include "rose/translate/translator.h"

namespace rose::translate {
namespace {

data::Calibration kitti_rig() {
  data::Calibration rig;
  rig.fx = rig.fy = 721.5377;
  rig.cx = 620.0;
  rig.cy = 187.0;
  rig.baseline_m = 0.54;
  return rig;
}

double coverage_centroid_u(const cv::Mat1f& coverage) {
  double sum = 0, weight = 0;
  for (int v = 0; v < coverage.rows; ++v)
    for (int u = 0; u < coverage.cols; ++u) {
      sum += u * static_cast<double>(coverage(v, u));
      weight += coverage(v, u);
    }
  return weight > 0 ? sum / weight : std::nan("");
}

TEST(RainStreaks, RightViewIsShiftedByTheDropsDisparity) {
  const data::Calibration rig = kitti_rig();
  const cv::Mat1f far(375, 1242, 0.0f);  // nothing but sky behind the drop
  for (const double z : {2.0, 5.0, 12.0}) {
    const RainDrop drop{0.3, -0.2, z, 0.0, 0.05, 0.002};
    ParticleCover left_cover, right_cover;
    const cv::Mat1f left =
        render_rain_streaks({drop}, far, CameraView::left(rig), rig, 0.5, false, &left_cover);
    const cv::Mat1f right =
        render_rain_streaks({drop}, far, CameraView::right(rig), rig, 0.5, false, &right_cover);
    ASSERT_GT(cv::sum(left)[0], 0.0);
    const double shift = coverage_centroid_u(left) - coverage_centroid_u(right);
    EXPECT_NEAR(shift, rig.fx * rig.baseline_m / z, 1.0) << "Z = " << z;  // 195 px at 2 m
    // Each view says which particle covers a pixel: this one, with its disparity, and all of the
    // coverage is its own; the drawing is the same with or without being asked.
    EXPECT_EQ(cv::norm(left, render_rain_streaks({drop}, far, CameraView::left(rig), rig, 0.5),
                       cv::NORM_INF),
              0.0);
    for (const auto& [coverage, cover] : {std::pair{&left, &left_cover}, {&right, &right_cover}}) {
      EXPECT_EQ(cv::norm(*coverage, cover->coverage, cv::NORM_INF), 0.0) << "Z = " << z;
      for (int v = 0; v < coverage->rows; ++v)
        for (int u = 0; u < coverage->cols; ++u) {
          if ((*coverage)(v, u) > 0.0f)
            ASSERT_FLOAT_EQ(cover->disparity(v, u), static_cast<float>(rig.focal_baseline() / z));
          else
            ASSERT_TRUE(std::isnan(cover->disparity(v, u)));
        }
    }
  }
}

TEST(RainStreaks, APixelsParticleIsTheOneThatCoversItMost) {
  const data::Calibration rig = kitti_rig();
  const cv::Mat1f far(375, 1242, 0.0f);
  // A thin far drop and a wide near one over the same pixels of the left view.
  const RainDrop near{0.0, 0.0, 2.0, 0.0, 0.05, 0.004};
  const RainDrop thin{0.0, 0.0, 15.0, 0.0, 0.4, 0.0005};
  for (const auto& order : {std::vector<RainDrop>{near, thin}, std::vector<RainDrop>{thin, near}}) {
    ParticleCover cover;
    render_rain_streaks(order, far, CameraView::left(rig), rig, 0.5, false, &cover);
    const int u = static_cast<int>(std::lround(rig.cx)), v = static_cast<int>(std::lround(rig.cy));
    EXPECT_FLOAT_EQ(cover.disparity(v + 2, u), static_cast<float>(rig.focal_baseline() / near.z));
    const cv::Mat1f alone = render_rain_streaks({near}, far, CameraView::left(rig), rig, 0.5);
    EXPECT_FLOAT_EQ(cover.coverage(v + 2, u), alone(v + 2, u));
  }
}

TEST(RainStreaks, HiddenBehindNearerSurfaces) {
  const data::Calibration rig = kitti_rig();
  const RainDrop drop{0.0, 0.0, 10.0, 0.0, 0.05, 0.002};
  const cv::Mat1f wall(375, 1242, static_cast<float>(rig.fx * rig.baseline_m / 5.0));  // at 5 m
  EXPECT_EQ(cv::sum(render_rain_streaks({drop}, wall, CameraView::left(rig), rig, 0.5))[0], 0.0);
  const cv::Mat1f behind(375, 1242, static_cast<float>(rig.fx * rig.baseline_m / 20.0));
  EXPECT_GT(cv::sum(render_rain_streaks({drop}, behind, CameraView::left(rig), rig, 0.5))[0], 0.0);
}

TEST(RainStreaks, HeavierRainHasMoreDropsAndStreaksFallDownwards) {
  const data::Calibration rig = kitti_rig();
  const WeatherSpec light = testing::preset_weather("rain", 0, {{"rain_rate_mm_h", 5}});
  const WeatherSpec heavy = testing::preset_weather("rain", 0, {{"rain_rate_mm_h", 100}});
  const auto few = place_rain_drops(rig, {1242, 375}, light, 3);
  const auto many = place_rain_drops(rig, {1242, 375}, heavy, 3);
  EXPECT_GT(many.size(), 5 * few.size());
  for (const RainDrop& drop : many) {
    ASSERT_GT(drop.dy, 0.0);  // y points down
    ASSERT_GE(drop.z, 1.0);
    ASSERT_LE(drop.z, 20.0);
  }
  // Deterministic for a seed.
  EXPECT_EQ(place_rain_drops(rig, {1242, 375}, heavy, 3).front().x, many.front().x);
}

}  // namespace
}  // namespace rose::translate
