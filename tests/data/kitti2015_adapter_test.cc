#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

TEST(Kitti2015Adapter, ScansTrainingAndTesting) {
  TemporaryFolder root;
  testing::write_kitti2015_frame(root.path(), "training", 0, true);
  testing::write_kitti2015_frame(root.path(), "training", 1, true);
  testing::write_kitti2015_frame(root.path(), "testing", 0, false);
  const auto adapter = make_dataset_adapter("kitti2015");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 3u);
  const StereoSample& first = scan.samples[0];
  EXPECT_EQ(first.dataset, "kitti2015");
  EXPECT_EQ(first.split, "training");
  EXPECT_EQ(first.frame, "000000_10");
  EXPECT_EQ(first.weather, "clear");
  EXPECT_EQ(first.files.left, "training/image_2/000000_10.png");
  EXPECT_EQ(first.files.right, "training/image_3/000000_10.png");
  EXPECT_EQ(first.files.disparity, "training/disp_occ_0/000000_10.png");
  EXPECT_EQ(first.files.disparity_noc, "training/disp_noc_0/000000_10.png");
  EXPECT_EQ(first.files.object_map, "training/obj_map/000000_10.png");
  EXPECT_EQ(first.files.calibration, "training/calib_cam_to_cam/000000.txt");
  const StereoSample& test = scan.samples[2];
  EXPECT_EQ(test.split, "testing");
  EXPECT_FALSE(test.files.disparity);

  const Calibration c = adapter->read_calibration(root.path(), first);
  EXPECT_NEAR(c.baseline_m, 0.5327, 1e-4);
  const StereoFrame frame = adapter->load(root.path(), first);
  EXPECT_EQ(frame.left.size(), cv::Size(8, 6));
  EXPECT_EQ(frame.disparity.size(), cv::Size(8, 6));
  EXPECT_EQ(frame.disparity_noc.size(), cv::Size(8, 6));
}

TEST(Kitti2015Adapter, RejectsOtherLayouts) {
  TemporaryFolder root;
  testing::write_pair(root.path(), "colored_0/000000_10.png", "colored_1/000000_10.png");
  try {
    make_dataset_adapter("kitti2015")->scan(root.path());
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), root.path());
    EXPECT_NE(error.problem().find("not a kitti2015 layout"), std::string::npos);
  }
}

}  // namespace
}  // namespace rose::data
