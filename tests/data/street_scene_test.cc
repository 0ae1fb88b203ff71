#include "rose/data/street_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rose/data/dataset_registry.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

StreetSceneOptions small_scene() {
  StreetSceneOptions options;
  options.width = 320;
  options.height = 96;
  options.frames = 2;
  options.seed = 7;
  return options;
}

TEST(StreetScene, SameSeedSamePixelsOtherSeedOtherScene) {
  const StreetSceneFrame a = render_street_scene(small_scene(), 0);
  const StreetSceneFrame b = render_street_scene(small_scene(), 0);
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.right, b.right, cv::NORM_INF), 0.0);
  StreetSceneOptions other = small_scene();
  other.seed = 8;
  EXPECT_GT(cv::norm(a.left, render_street_scene(other, 0).left, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(a.left, render_street_scene(small_scene(), 1).left, cv::NORM_L1), 0.0);
}

bool same_disparity(const cv::Mat1f& a, const cv::Mat1f& b) {
  for (int v = 0; v < a.rows; ++v)
    for (int u = 0; u < a.cols; ++u)
      if (std::isnan(a(v, u)) != std::isnan(b(v, u)) ||
          (!std::isnan(a(v, u)) && a(v, u) != b(v, u)))
        return false;
  return true;
}

TEST(StreetScene, VariedFramesKeepTheLayoutAndChangeTheLook) {
  for (const StreetLook look : {StreetLook::kCity, StreetLook::kSuburb}) {
    StreetSceneOptions plain = small_scene();
    plain.look = look;
    StreetSceneOptions varied = plain;
    varied.varied = true;
    for (int index = 0; index < 2; ++index) {
      const StreetSceneFrame a = render_street_scene(plain, index);
      const StreetSceneFrame b = render_street_scene(varied, index);
      EXPECT_TRUE(same_disparity(a.disparity, b.disparity)) << street_look_name(look) << index;
      EXPECT_TRUE(same_disparity(a.disparity_noc, b.disparity_noc));
      // Mean absolute difference per channel value: another grain (and, in the city, light).
      EXPECT_GT(cv::norm(a.left, b.left, cv::NORM_L1) / static_cast<double>(a.left.total() * 3),
                5.0)
          << street_look_name(look) << index;
      EXPECT_EQ(cv::norm(b.left, render_street_scene(varied, index).left, cv::NORM_INF), 0.0);
    }
  }
  // Each frame its own appearance: against the plain frames, the city's two are not lit alike.
  StreetSceneOptions plain = small_scene();
  StreetSceneOptions varied = plain;
  varied.varied = true;
  auto brightness = [](const cv::Mat& image) { return cv::sum(cv::mean(image))[0]; };
  const double first = brightness(render_street_scene(varied, 0).left) /
                       brightness(render_street_scene(plain, 0).left);
  const double second = brightness(render_street_scene(varied, 1).left) /
                        brightness(render_street_scene(plain, 1).left);
  EXPECT_GT(std::abs(first - second), 0.02) << first << " " << second;
}

TEST(StreetScene, RigIsKittiLike) {
  const Calibration rig = street_scene_rig(1242, 375);
  EXPECT_DOUBLE_EQ(rig.fx, 721.5377);
  EXPECT_DOUBLE_EQ(rig.baseline_m, 0.54);
  EXPECT_DOUBLE_EQ(street_scene_rig(621, 188).fx, 721.5377 / 2);
}

TEST(StreetScene, GroundTruthMatchesTheRightView) {
  const StreetSceneFrame frame = render_street_scene(small_scene(), 0);
  int valid = 0, noc = 0, sky = 0;
  double error_at_truth = 0.0, error_shifted = 0.0;
  double disparity_disagreement = 0.0;
  int right_missing = 0;
  for (int v = 0; v < frame.left.rows; ++v)
    for (int u = 0; u < frame.left.cols; ++u) {
      const float d = frame.disparity(v, u);
      if (std::isnan(d)) {
        ++sky;
        continue;
      }
      ++valid;
      const float d_noc = frame.disparity_noc(v, u);
      if (std::isnan(d_noc)) continue;
      EXPECT_EQ(d_noc, d);
      const int ur = static_cast<int>(std::lround(u - static_cast<double>(d)));
      if (ur < 3 || ur >= frame.right.cols - 3) continue;
      ++noc;
      const cv::Vec3b l = frame.left.at<cv::Vec3b>(v, u);
      const cv::Vec3b r = frame.right.at<cv::Vec3b>(v, ur);
      const cv::Vec3b r_off = frame.right.at<cv::Vec3b>(v, ur - 3);
      for (int c = 0; c < 3; ++c) {
        error_at_truth += std::abs(l[c] - r[c]);
        error_shifted += std::abs(l[c] - r_off[c]);
      }
      const float d_right = frame.disparity_right(v, ur);
      if (std::isnan(d_right))
        ++right_missing;
      else
        disparity_disagreement += std::abs(d_right - d);
    }
  ASSERT_GT(noc, valid / 2);
  EXPECT_GT(sky, 0);      // the sky has no ground truth
  EXPECT_LT(noc, valid);  // occlusions exist and are masked in the noc map
  const double mean_error = error_at_truth / (3.0 * noc);
  EXPECT_LT(mean_error, 6.0);                                // intensity levels
  EXPECT_GT(error_shifted / (3.0 * noc), 2.0 * mean_error);  // texture makes matching possible
  EXPECT_LT(right_missing, noc / 100);
  EXPECT_LT(disparity_disagreement / noc, 0.3);  // left and right GT agree
}

TEST(StreetScene, RoadDisparityFollowsTheGroundPlane) {
  const StreetSceneOptions options = small_scene();
  const StreetSceneFrame frame = render_street_scene(options, 0);
  const Calibration& rig = frame.calibration;
  // A road pixel at row v sees the ground at depth Z = h fy / (v - cy), so d = fx B (v - cy) / (h
  // fy).
  int matched = 0, road = 0;
  const int v = options.height - 1;
  for (int u = 0; u < options.width; ++u) {
    if (frame.object_map(v, u) != 0) continue;
    ++road;
    const double expected = rig.fx * rig.baseline_m * (v - rig.cy) / (1.65 * rig.fy);
    if (std::abs(frame.disparity(v, u) - expected) < 1e-3) ++matched;
  }
  ASSERT_GT(road, 0);
  EXPECT_GT(matched, road * 3 / 4);
}

TEST(StreetScene, WritesAKitti2015TreeThatIndexesAndIsByteIdentical) {
  TemporaryFolder a, b;
  write_street_scene_dataset(a.path(), small_scene());
  write_street_scene_dataset(b.path(), small_scene());
  const auto adapter = make_dataset_adapter("kitti2015");
  const ScanResult scan = adapter->scan(a.path());
  ASSERT_EQ(scan.samples.size(), 2u);
  for (const StereoSample& sample : scan.samples) {
    for (const SampleFileRef& file : list_files(sample.files))
      EXPECT_EQ(testing::read_bytes(a / file.path), testing::read_bytes(b / file.path))
          << file.path;
    const StereoFrame frame = adapter->load(a.path(), sample);
    EXPECT_EQ(frame.left.size(), cv::Size(320, 96));
    EXPECT_FALSE(frame.object_map.empty());
    double max_object = 0;
    cv::minMaxLoc(frame.object_map, nullptr, &max_object);
    EXPECT_GE(max_object, 1.0);  // at least one car
  }
  const Calibration rig = adapter->read_calibration(a.path(), scan.samples[0]);
  EXPECT_NEAR(rig.baseline_m, 0.54, 1e-9);
  EXPECT_NEAR(rig.fx, street_scene_rig(320, 96).fx, 1e-6);
}

}  // namespace
}  // namespace rose::data
