#include <gtest/gtest.h>

#include <cmath>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/pfm.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

const char* const kCalibration =
    "cam0=[3979.911 0 1244.772; 0 3979.911 1019.507; 0 0 1]\n"
    "cam1=[3979.911 0 1369.115; 0 3979.911 1019.507; 0 0 1]\n"
    "doffs=124.343\nbaseline=193.001\nwidth=8\nheight=6\nndisp=270\n";

void write_scene(const std::filesystem::path& folder, bool ground_truth, bool gt_suffix) {
  testing::write_pair(folder, "im0.png", "im1.png");
  testing::write_text(folder / "calib.txt", kCalibration);
  if (!ground_truth) return;
  cv::Mat1f disparity(6, 8, 42.5f);
  disparity(1, 1) = std::numeric_limits<float>::infinity();
  write_pfm(folder / (gt_suffix ? "disp0GT.pfm" : "disp0.pfm"), disparity);
  write_pfm(folder / (gt_suffix ? "disp1GT.pfm" : "disp1.pfm"), disparity);
  testing::write_rgb_png(folder / "mask0nocc.png", 8, 6);
}

TEST(Middlebury2014Adapter, ScenesAnywhereWithSplitFromParent) {
  TemporaryFolder root;
  write_scene(root / "trainingQ/Adirondack", true, true);
  write_scene(root / "testQ/Australia", false, false);
  write_scene(root / "Motorcycle-perfect", true, false);
  const auto adapter = make_dataset_adapter("middlebury2014");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 3u);
  // Lexicographic folder order: Motorcycle-perfect, testQ/..., trainingQ/...
  const StereoSample& motorcycle = scan.samples[0];
  EXPECT_EQ(motorcycle.split, "training");
  EXPECT_EQ(motorcycle.sequence, "Motorcycle-perfect");
  EXPECT_EQ(motorcycle.files.disparity, "Motorcycle-perfect/disp0.pfm");
  EXPECT_EQ(motorcycle.files.disparity_right, "Motorcycle-perfect/disp1.pfm");
  const StereoSample& australia = scan.samples[1];
  EXPECT_EQ(australia.split, "testQ");
  EXPECT_FALSE(australia.files.disparity);
  const StereoSample& adirondack = scan.samples[2];
  EXPECT_EQ(adirondack.split, "trainingQ");
  EXPECT_EQ(adirondack.files.left, "trainingQ/Adirondack/im0.png");
  EXPECT_EQ(adirondack.files.disparity, "trainingQ/Adirondack/disp0GT.pfm");
  EXPECT_EQ(adirondack.files.noc_mask, "trainingQ/Adirondack/mask0nocc.png");

  const Calibration c = adapter->read_calibration(root.path(), adirondack);
  EXPECT_DOUBLE_EQ(c.doffs, 124.343);
  EXPECT_DOUBLE_EQ(c.baseline_m, 0.193001);
  const StereoFrame frame = adapter->load(root.path(), adirondack);
  EXPECT_TRUE(std::isnan(frame.disparity(1, 1)));  // +inf = unknown
  EXPECT_EQ(frame.disparity(0, 0), 42.5f);
  EXPECT_FALSE(frame.noc_mask.empty());
}

TEST(Middlebury2014Adapter, RejectsFoldersWithoutScenes) {
  TemporaryFolder root;
  testing::write_pair(root.path(), "a/left.png", "a/right.png");
  EXPECT_THROW(make_dataset_adapter("middlebury2014")->scan(root.path()), core::FileError);
}

}  // namespace
}  // namespace rose::data
