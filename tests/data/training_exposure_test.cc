// What a trained network has seen: a frame is known by what its left image shows, across catalogs,
// copies and re-encodes, and another frame at the same relative path is another; exposures add up,
// survive JSON, and older records still match by their file heads.

#include "rose/data/training_exposure.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/image_io.h"
#include "rose/data/sample_inspection.h"
#include "rose/data/street_scene.h"
#include "test_support.h"

namespace rose::data {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

StereoSample first_frame() {
  StereoSample sample;
  sample.dataset = "kitti2015";
  sample.files.left = "training/image_2/000000_10.png";
  return sample;
}

// One frame of the built-in scene at `root` (first_frame() names it).
void write_one_frame(const fs::path& root, int width, int height, std::uint64_t seed = 1) {
  StreetSceneOptions scene;
  scene.width = width;
  scene.height = height;
  scene.frames = 1;
  scene.seed = seed;
  write_street_scene_dataset(root, scene);
}

TEST(FrameIdentity, IsWhatTheLeftImageShowsNotItsBytes) {
  TemporaryFolder folder;
  write_one_frame(folder / "a", 160, 64);
  fs::copy(folder / "a", folder / "copy", fs::copy_options::recursive);
  write_one_frame(folder / "b", 160, 64, 2);
  const StereoSample sample = first_frame();
  const std::uint64_t a = frame_identity(folder / "a", sample);
  EXPECT_EQ(frame_identity(folder / "copy", sample), a);
  EXPECT_NE(frame_identity(folder / "b", sample), a);
  // The same pixels in other bytes (a TIFF) and under another dataset's name are the same frame;
  // the file-head identity of older records told them apart.
  const cv::Mat pixels = read_image(folder / "a" / sample.files.left);
  StereoSample reencoded = sample;
  reencoded.files.left = "left.tif";
  fs::create_directories(folder / "reencoded");
  write_image(folder / "reencoded" / reencoded.files.left, pixels);
  EXPECT_EQ(frame_identity(folder / "reencoded", reencoded), a);
  EXPECT_NE(file_head_identity(folder / "reencoded", reencoded),
            file_head_identity(folder / "a", sample));
  StereoSample other_dataset = sample;
  other_dataset.dataset = "kitti2012";
  EXPECT_EQ(frame_identity(folder / "a", other_dataset), a);
  // One changed pixel is another frame.
  cv::Mat changed = pixels.clone();
  changed.at<cv::Vec3b>(3, 5)[1] ^= 1;
  write_image(folder / "reencoded" / reencoded.files.left, changed);
  EXPECT_NE(frame_identity(folder / "reencoded", reencoded), a);
  for (const fs::path& root : {folder / "missing", folder.path()}) {
    if (root == folder.path()) {
      fs::create_directories((root / sample.files.left).parent_path());
      testing::write_text(root / sample.files.left, "not an image");
    }
    try {
      frame_identity(root, sample);
      ADD_FAILURE() << "an unreadable image has no identity";
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), root / sample.files.left);
    }
  }
}

TEST(TrainingExposure, AddsUpAndRoundTripsThroughJson) {
  TrainingExposure pretrain;
  pretrain.frames = {1, 2, 0xfedcba9876543210ULL};
  pretrain.runs = {"sample-pretrain (pretrain, 3 samples)"};
  TrainingExposure self;
  self.frames = {2, 5};
  self.runs = {"sample-self (self, 2 samples)"};
  self.add(pretrain);
  self.add(pretrain);  // a run named once
  EXPECT_EQ(self.frames, (std::set<std::uint64_t>{1, 2, 5, 0xfedcba9876543210ULL}));
  EXPECT_EQ(self.runs.size(), 2u);
  const TrainingExposure back = training_exposure_from_json(to_json(self));
  EXPECT_EQ(back.frames, self.frames);
  EXPECT_TRUE(back.file_heads.empty());
  EXPECT_EQ(back.runs, self.runs);
  EXPECT_EQ(to_json(self)["frames"][3], "fedcba9876543210");
  EXPECT_FALSE(to_json(self).contains("samples"));
  EXPECT_TRUE(training_exposure_from_json(nlohmann::json()).empty());
  EXPECT_THROW(training_exposure_from_json({{"runs", {}}, {"frames", {"xyz"}}}),
               std::invalid_argument);
  EXPECT_THROW(training_exposure_from_json({{"frames", "0000000000000001"}}),
               std::invalid_argument);
}

// A checkpoint of an older toolkit recorded file-head identities as "samples": they still match
// the frames they name, and survive a round trip beside the pixel identities.
TEST(TrainingExposure, OlderRecordsMatchByTheirFileHeads) {
  TemporaryFolder folder;
  write_one_frame(folder / "a", 96, 32);
  const StereoSample sample = first_frame();
  const std::uint64_t head = file_head_identity(folder / "a", sample);
  const TrainingExposure older = training_exposure_from_json(
      {{"runs", {"old (pretrain, 1 samples)"}}, {"samples", {identity_hex(head)}}});
  EXPECT_FALSE(older.empty());
  EXPECT_TRUE(saw_frame(older, /*identity=*/12345, folder / "a", sample));
  TrainingExposure current;
  current.frames = {frame_identity(folder / "a", sample)};
  EXPECT_TRUE(saw_frame(current, frame_identity(folder / "a", sample), folder / "a", sample));
  EXPECT_FALSE(saw_frame(current, 12345, folder / "a", sample));
  current.add(older);
  EXPECT_EQ(training_exposure_from_json(to_json(current)).file_heads, older.file_heads);
}

}  // namespace
}  // namespace rose::data
