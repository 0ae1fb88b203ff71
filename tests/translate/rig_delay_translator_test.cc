// A right camera triggered late sees the built-in scene from where the car has driven to in the
// delay: every point's image moves away from the principal point by (p - c) s / (Z - s), s the
// distance driven, Z the point's depth. Other datasets cannot render a later instant and are told
// so.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "preset_weather.h"
#include "rose/catalog/catalog.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/street_scene.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/synthesis_pipeline.h"
#include "rose/translate/translator.h"
#include "test_support.h"

namespace rose::translate {
namespace {

data::StreetSceneOptions small_scene() {
  data::StreetSceneOptions options;
  options.width = 480;
  options.height = 144;
  return options;
}

StereoScene scene_with_later_instants(const data::StreetSceneOptions& options, int frame) {
  StereoScene scene =
      make_stereo_scene(data::to_stereo_frame(data::render_street_scene(options, frame)));
  scene.right_view_later = [options, frame](double seconds) {
    return data::render_street_scene_right_view(options, frame, seconds);
  };
  return scene;
}

cv::Mat1f grey(const cv::Mat& rgb) {
  cv::Mat g;
  cv::cvtColor(rgb, g, cv::COLOR_RGB2GRAY);
  g.convertTo(g, CV_32F);
  return g;
}

TEST(RigDelayTranslator, NoDelayIsTheRightViewOnDisk) {
  const data::StreetSceneOptions options = small_scene();
  const data::StreetSceneFrame frame = data::render_street_scene(options, 1);
  EXPECT_EQ(
      cv::norm(data::render_street_scene_right_view(options, 1, 0.0), frame.right, cv::NORM_INF),
      0.0);
}

// The clear right view as a right camera `driven` metres further down the road sees it: the pixel
// q of the later view shows what the clear view shows at c + (q - c) (1 - driven / Z), Z the depth
// at q (the clear view's, which differs from the later one's only at depth edges; the sky, with no
// disparity, stays put).
cv::Mat1f drive_forward(const cv::Mat1f& clear, const cv::Mat1f& right_disparity,
                        const data::Calibration& rig, double driven) {
  cv::Mat1f map_x(clear.size()), map_y(clear.size());
  for (int y = 0; y < clear.rows; ++y)
    for (int x = 0; x < clear.cols; ++x) {
      const float d = right_disparity(y, x);
      const double shrink = 1.0 - driven * (std::isfinite(d) ? d : 0.0) / rig.focal_baseline();
      map_x(y, x) = static_cast<float>(rig.cx + (x - rig.cx) * shrink);
      map_y(y, x) = static_cast<float>(rig.cy + (y - rig.cy) * shrink);
    }
  cv::Mat1f moved;
  cv::remap(clear, moved, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return moved;
}

double mean_difference(const cv::Mat1f& a, const cv::Mat1f& b) {
  const cv::Rect inner(8, 8, a.cols - 16, a.rows - 16);  // away from what enters at the borders
  return cv::mean(cv::abs(a(inner) - b(inner)))[0];
}

TEST(RigDelayTranslator, TheRightViewMovesAsTheCarDrivesInTheDelay) {
  const data::StreetSceneOptions options = small_scene();
  const data::StreetSceneFrame frame = data::render_street_scene(options, 0);
  const StereoScene scene = scene_with_later_instants(options, 0);
  // 40 ms at 50 km/h: 0.56 m down the road.
  const WeatherSpec spec = testing::preset_weather("rig-delay", 0, {{"delay_ms", 40.0}});
  const TranslatedPair pair = make_physics_translator("rig-delay")->translate(scene, spec, 0);
  EXPECT_EQ(cv::norm(pair.left, scene.left, cv::NORM_INF), 0.0);
  const double driven = options.speed_m_s * 0.040;

  // The later view is the clear one moved by the distance driven in the delay, and by no other.
  const cv::Mat1f clear = grey(frame.right), later = grey(pair.right);
  const double residual = mean_difference(
      drive_forward(clear, frame.disparity_right, frame.calibration, driven), later);
  const double unmoved = mean_difference(clear, later);
  std::cout << "mean |difference|: " << unmoved << " unmoved, " << residual << " driven\n";
  EXPECT_LT(residual, 0.35 * unmoved);
  for (const double wrong : {0.5, 1.5, 2.0})
    EXPECT_LT(residual, mean_difference(drive_forward(clear, frame.disparity_right,
                                                      frame.calibration, wrong * driven),
                                        later))
        << wrong << " x the distance driven";
}

TEST(RigDelayTranslator, ALongerDelayMovesTheViewFurtherAndTheLeftViewStays) {
  const data::StreetSceneOptions options = small_scene();
  const StereoScene scene = scene_with_later_instants(options, 0);
  const auto translator = make_physics_translator("rig-delay");
  EXPECT_TRUE(translator->needs_later_instant());
  EXPECT_FALSE(translator->keeps_stereo_geometry());
  double previous_delay = 0.0, previous_change = 0.0;
  for (int severity = 1; severity <= 5; ++severity) {
    const WeatherSpec spec = testing::preset_weather("rig-delay", severity);
    EXPECT_GT(spec.get("delay_ms"), previous_delay);
    previous_delay = spec.get("delay_ms");
    const TranslatedPair pair = translator->translate(scene, spec, 0);
    const double change = cv::norm(pair.right, scene.right, cv::NORM_L1);
    EXPECT_GT(change, previous_change) << severity;
    previous_change = change;
    EXPECT_EQ(cv::norm(pair.left, scene.left, cv::NORM_INF), 0.0);
  }
}

TEST(RigDelayTranslator, ADatasetThatCannotRenderAnInstantIsRefusedByName) {
  StereoScene scene = scene_with_later_instants(small_scene(), 0);
  scene.right_view_later = {};
  EXPECT_THROW(make_physics_translator("rig-delay")
                   ->translate(scene, testing::preset_weather("rig-delay"), 0),
               core::UsageError);

  // A KITTI 2015 folder that is not the built-in sample: the run is refused before it starts.
  testing::TemporaryFolder folder;
  testing::write_kitti2015_frame(folder / "kitti", "training", 0);
  catalog::Catalog catalog(folder / "catalog.db");
  catalog::index_dataset(catalog, *data::make_dataset_adapter("kitti2015"), folder / "kitti");
  SynthesisOptions options;
  options.output_root = folder / "out";
  options.weathers = {"rig-delay"};
  options.preset_folders = preset_folders(data::default_manifest_folder());
  try {
    run_synthesis(catalog, options);
    ADD_FAILURE() << "rig-delay was made from a dataset that cannot render a later instant";
  } catch (const core::UsageError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("rig-delay"), std::string::npos) << message;
    EXPECT_NE(message.find("kitti2015"), std::string::npos) << message;
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "out" / "rig-delay"));

  // The built-in sample's frames can: they are known by the marker beside them.
  testing::TemporaryFolder sample;
  data::StreetSceneOptions written = small_scene();
  written.frames = 2;
  written.width = 64;
  written.height = 32;
  data::write_street_scene_dataset(sample.path(), written);
  data::StereoSample frame_one;
  frame_one.files.left = "training/image_2/000001_10.png";
  frame_one.files.right = "training/image_3/000001_10.png";
  const auto source = data::street_scene_source(sample.path(), frame_one);
  ASSERT_TRUE(source);
  EXPECT_EQ(source->frame_index, 1);
  EXPECT_EQ(source->options.width, 64);
  frame_one.files.left = "training/image_2/000002_10.png";  // beyond the frames written
  frame_one.files.right = "training/image_3/000002_10.png";
  EXPECT_FALSE(data::street_scene_source(sample.path(), frame_one));
  EXPECT_FALSE(data::street_scene_source(folder / "kitti", frame_one));
}

}  // namespace
}  // namespace rose::translate
