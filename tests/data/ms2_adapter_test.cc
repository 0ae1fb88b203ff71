#include <gtest/gtest.h>

#include <cmath>

#include "numpy_pickle_writer.h"
#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/disparity_io.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

void write_sequence(const std::filesystem::path& root, const std::string& sequence,
                    bool depth_only) {
  const std::string images = "sync_data/" + sequence + "/rgb/";
  testing::write_pair(root, images + "img_left/000001.png", images + "img_right/000001.png");
  const testing::TestArray k{{3, 3}, {764.5, 0, 4.0, 0, 764.5, 3.0, 0, 0, 1}};
  const testing::TestArray t{{3}, {-299.0, 0.0, 0.0}};
  testing::write_bytes(root / ("sync_data/" + sequence + "/calib.npy"),
                       testing::numpy_saved_dict({{"K_rgbL", k}, {"T_rgbR", t}}));
  const std::string gt = "proj_depth/" + sequence + "/rgb/";
  cv::Mat1f depth(6, 8, 20.0f);  // 20 m everywhere
  depth(0, 0) = std::nanf("");   // no lidar return
  write_disparity(root / (gt + "depth_filtered/000001.png"), depth);
  if (!depth_only) testing::write_disparity_file(root / (gt + "disp_filtered/000001.png"));
}

TEST(Ms2Adapter, SplitsFromListsAndDisparityFromDepth) {
  TemporaryFolder root;
  write_sequence(root.path(), "_2021-08-06-11-23-45", true);
  write_sequence(root.path(), "_2021-08-13-22-36-41", false);
  testing::write_text(root / "train_list.txt", "_2021-08-06-11-23-45\n");
  testing::write_text(root / "test_night_list.txt", "_2021-08-13-22-36-41\n");
  const auto adapter = make_dataset_adapter("ms2");
  const ScanResult scan = adapter->scan(root.path());
  ASSERT_EQ(scan.samples.size(), 2u);

  const StereoSample& day = scan.samples[0];
  EXPECT_EQ(day.split, "train");
  EXPECT_EQ(day.weather, "clear");
  EXPECT_EQ(day.sequence, "_2021-08-06-11-23-45");
  EXPECT_EQ(day.frame, "000001");
  EXPECT_FALSE(day.files.disparity);
  EXPECT_EQ(day.files.depth, "proj_depth/_2021-08-06-11-23-45/rgb/depth_filtered/000001.png");

  const StereoSample& night = scan.samples[1];
  EXPECT_EQ(night.split, "test_night");
  EXPECT_EQ(night.weather, "night");
  EXPECT_EQ(night.files.disparity, "proj_depth/_2021-08-13-22-36-41/rgb/disp_filtered/000001.png");

  StereoSample with_calibration = day;
  with_calibration.calibration = adapter->read_calibration(root.path(), day);
  EXPECT_DOUBLE_EQ(with_calibration.calibration.baseline_m, 0.299);
  const StereoFrame frame = adapter->load(root.path(), with_calibration);
  EXPECT_TRUE(std::isnan(frame.disparity(0, 0)));
  EXPECT_NEAR(frame.disparity(2, 3), 764.5 * 0.299 / 20.0, 1e-3);  // d = fB / Z
  // Without a calibration the depth cannot become disparity: named, never a map of known zeros.
  try {
    adapter->load(root.path(), day);
    ADD_FAILURE() << "depth without a calibration became a disparity map";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("depth_filtered/000001.png"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("cannot become disparity"), std::string::npos)
        << error.what();
  }
}

TEST(Ms2Adapter, RejectsRootsWithoutSyncData) {
  TemporaryFolder root;
  EXPECT_THROW(make_dataset_adapter("ms2")->scan(root.path()), core::FileError);
}

}  // namespace
}  // namespace rose::data
