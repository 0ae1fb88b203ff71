#include <gtest/gtest.h>

#include <algorithm>

#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

const std::string kSequence = "2018-07-09-16-11-56";

std::string calibration_text() {
  return "calib_time: 2018-07-09\n"
         "P_rect_101: 1003.556 0 438.208 0 0 1003.556 191.339 0 0 0 1 0\n"
         "P_rect_103: 1003.556 0 438.208 -547.07 0 1003.556 191.339 0 0 0 1 0\n";
}

const StereoSample& find_split(const ScanResult& scan, const std::string& split) {
  const auto it = std::find_if(scan.samples.begin(), scan.samples.end(),
                               [&](const StereoSample& s) { return s.split == split; });
  if (it == scan.samples.end()) throw std::runtime_error("no sample in split " + split);
  return *it;
}

TEST(DrivingStereoAdapter, FindsTrainTestAndWeatherFolders) {
  TemporaryFolder root;
  const std::string frame = kSequence + "_2018-07-09-16-11-56-502";
  // Training: <seq>/ subfolders, half-size disparity and depth.
  testing::write_pair(root.path(), "train-left-image/" + kSequence + "/" + frame + ".jpg",
                      "train-right-image/" + kSequence + "/" + frame + ".jpg");
  testing::write_disparity_file(root / ("train-disparity-map/" + kSequence + "/" + frame + ".png"));
  testing::write_disparity_file(root / ("train-depth-map/" + kSequence + "/" + frame + ".png"));
  // Testing: nested half-size folders.
  testing::write_pair(root.path(),
                      "test-left-image/left-image-half-size/" + kSequence + "/" + frame + ".jpg",
                      "test-right-image/right-image-half-size/" + kSequence + "/" + frame + ".jpg");
  testing::write_disparity_file(
      root / ("test-disparity-map/disparity-map-half-size/" + kSequence + "/" + frame + ".png"));
  // A weather subset buried two levels deep, images directly in the folder, full size.
  const std::string weather = "weather/foggy/";
  testing::write_pair(root.path(), weather + "left-image-full-size/" + frame + ".jpg",
                      weather + "right-image-full-size/" + frame + ".jpg");
  testing::write_disparity_file(root / (weather + "disparity-map-full-size/" + frame + ".png"), 8,
                                6, 128.0);
  testing::write_text(root / ("calib/half-image-calib/" + kSequence + ".txt"), calibration_text());
  testing::write_text(root / ("calib/full-image-calib/" + kSequence + ".txt"), calibration_text());

  const auto adapter = make_dataset_adapter("drivingstereo");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 3u);

  const StereoSample& train = find_split(scan, "train");
  EXPECT_EQ(train.sequence, kSequence);
  EXPECT_EQ(train.frame, frame);
  EXPECT_EQ(train.weather, "clear");
  EXPECT_EQ(train.files.right, "train-right-image/" + kSequence + "/" + frame + ".jpg");
  EXPECT_EQ(train.files.disparity, "train-disparity-map/" + kSequence + "/" + frame + ".png");
  EXPECT_EQ(train.files.depth, "train-depth-map/" + kSequence + "/" + frame + ".png");
  EXPECT_EQ(train.disparity_scale, 256.0);
  EXPECT_EQ(train.files.calibration, "calib/half-image-calib/" + kSequence + ".txt");
  EXPECT_NEAR(adapter->read_calibration(root.path(), train).baseline_m, 547.07 / 1003.556, 1e-9);

  const StereoSample& test = find_split(scan, "test");
  EXPECT_EQ(test.files.disparity,
            "test-disparity-map/disparity-map-half-size/" + kSequence + "/" + frame + ".png");

  const StereoSample& foggy = find_split(scan, "foggy");
  EXPECT_EQ(foggy.weather, "foggy");
  EXPECT_EQ(foggy.sequence, kSequence);  // from the file name
  EXPECT_EQ(foggy.disparity_scale, 128.0);
  EXPECT_EQ(foggy.files.calibration, "calib/full-image-calib/" + kSequence + ".txt");
  const StereoFrame loaded = adapter->load(root.path(), foggy);
  const cv::Mat1f expected = testing::make_disparity(8, 6);
  // Written at 1/128 resolution and read back with the same scale.
  for (int x = 0; x < 8; ++x)
    if (!std::isnan(expected(0, x))) {
      EXPECT_NEAR(loaded.disparity(0, x), expected(0, x), 0.5 / 128);
    }
}

TEST(DrivingStereoAdapter, MissingCalibrationIsReportedPerSample) {
  TemporaryFolder root;
  testing::write_pair(root.path(), "train-left-image/seq/seq_1.jpg",
                      "train-right-image/seq/seq_1.jpg");
  const auto adapter = make_dataset_adapter("drivingstereo");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 1u);
  try {
    adapter->read_calibration(root.path(), scan.samples[0]);
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_NE(error.problem().find("no calibration file for sequence 'seq'"), std::string::npos);
  }
}

TEST(DrivingStereoAdapter, RejectsFoldersWithoutLeftImages) {
  TemporaryFolder root;
  testing::write_text(root / "readme.txt", "nothing here");
  EXPECT_THROW(make_dataset_adapter("drivingstereo")->scan(root.path()), core::FileError);
}

}  // namespace
}  // namespace rose::data
