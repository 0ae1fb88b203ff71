#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/pfm.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

void write_frame(const std::filesystem::path& subset, const std::string& pass,
                 const std::string& inner, const std::string& frame, float disparity) {
  testing::write_pair(subset, pass + "/" + inner + "/left/" + frame + ".png",
                      pass + "/" + inner + "/right/" + frame + ".png");
  write_pfm(subset / ("disparity/" + inner + "/left/" + frame + ".pfm"),
            cv::Mat1f(6, 8, disparity));
  write_pfm(subset / ("disparity/" + inner + "/right/" + frame + ".pfm"),
            cv::Mat1f(6, 8, disparity));
}

TEST(SceneFlowAdapter, ScansAllSubsets) {
  TemporaryFolder root;
  write_frame(root / "FlyingThings3D", "frames_finalpass", "TRAIN/A/0000", "0006", 12.0f);
  write_frame(root / "FlyingThings3D", "frames_finalpass", "TEST/B/0001", "0007", 3.0f);
  // A clean pass next to a final pass is ignored.
  write_frame(root / "FlyingThings3D", "frames_cleanpass", "TRAIN/A/0000", "0006", 12.0f);
  write_frame(root / "Monkaa", "frames_cleanpass", "a_rain_of_stones_x2", "0000", -5.0f);
  write_frame(root / "Driving", "frames_finalpass", "15mm_focallength/scene_forwards/fast", "0001",
              7.0f);

  const auto adapter = make_dataset_adapter("sceneflow");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 4u);
  const StereoSample& driving = scan.samples[0];
  EXPECT_EQ(driving.sequence, "Driving/15mm_focallength/scene_forwards/fast");
  EXPECT_EQ(driving.split, "train");
  EXPECT_EQ(adapter->read_calibration(root.path(), driving).fx, 450.0);

  // Lexicographic order: TEST before TRAIN.
  EXPECT_EQ(scan.samples[1].split, "test");
  const StereoSample& train = scan.samples[2];
  EXPECT_EQ(train.split, "train");
  EXPECT_EQ(train.sequence, "FlyingThings3D/TRAIN/A/0000");
  EXPECT_EQ(train.files.left, "FlyingThings3D/frames_finalpass/TRAIN/A/0000/left/0006.png");
  EXPECT_EQ(train.files.disparity, "FlyingThings3D/disparity/TRAIN/A/0000/left/0006.pfm");
  EXPECT_EQ(train.files.disparity_right, "FlyingThings3D/disparity/TRAIN/A/0000/right/0006.pfm");
  EXPECT_EQ(adapter->read_calibration(root.path(), train).fx, 1050.0);

  const StereoSample& monkaa = scan.samples[3];
  EXPECT_EQ(monkaa.files.left, "Monkaa/frames_cleanpass/a_rain_of_stones_x2/left/0000.png");
  // Negative stored disparity is read as its magnitude.
  EXPECT_EQ(adapter->load(root.path(), monkaa).disparity(0, 0), 5.0f);
}

TEST(SceneFlowAdapter, RejectsRootsWithoutRenderPasses) {
  TemporaryFolder root;
  testing::write_pair(root.path(), "left/0000.png", "right/0000.png");
  EXPECT_THROW(make_dataset_adapter("sceneflow")->scan(root.path()), core::FileError);
}

}  // namespace
}  // namespace rose::data
