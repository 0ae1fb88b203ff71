#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

TEST(Kitti2012Adapter, ScansColouredPairsWithGroundTruth) {
  TemporaryFolder root;
  testing::write_pair(root.path(), "training/colored_0/000007_10.png",
                      "training/colored_1/000007_10.png");
  testing::write_disparity_file(root / "training/disp_occ/000007_10.png");
  testing::write_disparity_file(root / "training/disp_noc/000007_10.png");
  testing::write_text(root / "training/calib/000007.txt",
                      "P2: 7.07e+02 0 6.0e+02 4.6e+01 0 7.07e+02 1.8e+02 0 0 0 1 0\n"
                      "P3: 7.07e+02 0 6.0e+02 -3.3e+02 0 7.07e+02 1.8e+02 0 0 0 1 0\n");
  testing::write_pair(root.path(), "testing/colored_0/000003_10.png",
                      "testing/colored_1/000003_10.png");
  const auto adapter = make_dataset_adapter("kitti2012");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 2u);
  const StereoSample& sample = scan.samples[0];
  EXPECT_EQ(sample.split, "training");
  EXPECT_EQ(sample.frame, "000007_10");
  EXPECT_EQ(sample.files.disparity, "training/disp_occ/000007_10.png");
  EXPECT_EQ(sample.files.disparity_noc, "training/disp_noc/000007_10.png");
  EXPECT_FALSE(sample.files.object_map);
  EXPECT_EQ(sample.files.calibration, "training/calib/000007.txt");
  EXPECT_NEAR(adapter->read_calibration(root.path(), sample).baseline_m, 376.0 / 707.0, 1e-9);
  EXPECT_EQ(scan.samples[1].split, "testing");
}

TEST(Kitti2012Adapter, RejectsAKitti2015Tree) {
  TemporaryFolder root;
  testing::write_pair(root.path(), "training/image_2/000000_10.png",
                      "training/image_3/000000_10.png");
  EXPECT_THROW(make_dataset_adapter("kitti2012")->scan(root.path()), core::FileError);
}

}  // namespace
}  // namespace rose::data
