// What a trained network has seen: frames are the same frame across catalogs and copies and
// another frame at the same relative path is not; exposures add up and survive JSON.

#include "rose/data/training_exposure.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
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

TEST(FrameIdentity, CopiesAgreeAndAnotherRenderingDiffers) {
  TemporaryFolder folder;
  StreetSceneOptions scene;
  scene.width = 160;
  scene.height = 64;
  scene.frames = 1;
  write_street_scene_dataset(folder / "a", scene);
  fs::copy(folder / "a", folder / "copy", fs::copy_options::recursive);
  scene.seed = 2;
  write_street_scene_dataset(folder / "b", scene);
  const StereoSample sample = first_frame();
  const std::uint64_t a = frame_identity(folder / "a", sample);
  EXPECT_EQ(frame_identity(folder / "copy", sample), a);
  EXPECT_NE(frame_identity(folder / "b", sample), a);
  StereoSample other_dataset = sample;
  other_dataset.dataset = "kitti2012";
  EXPECT_NE(frame_identity(folder / "a", other_dataset), a);
  try {
    frame_identity(folder / "missing", sample);
    ADD_FAILURE() << "a missing image has no identity";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("000000_10.png"), std::string::npos);
  }
}

TEST(TrainingExposure, AddsUpAndRoundTripsThroughJson) {
  TrainingExposure pretrain;
  pretrain.samples = {1, 2, 0xfedcba9876543210ULL};
  pretrain.runs = {"sample-pretrain (pretrain, 3 samples)"};
  TrainingExposure self;
  self.samples = {2, 5};
  self.runs = {"sample-self (self, 2 samples)"};
  self.add(pretrain);
  self.add(pretrain);  // a run named once
  EXPECT_EQ(self.samples, (std::set<std::uint64_t>{1, 2, 5, 0xfedcba9876543210ULL}));
  EXPECT_EQ(self.runs.size(), 2u);
  const TrainingExposure back = training_exposure_from_json(to_json(self));
  EXPECT_EQ(back.samples, self.samples);
  EXPECT_EQ(back.runs, self.runs);
  EXPECT_EQ(to_json(self)["samples"][3], "fedcba9876543210");
  EXPECT_TRUE(training_exposure_from_json(nlohmann::json()).empty());
  EXPECT_THROW(training_exposure_from_json({{"runs", {}}, {"samples", {"xyz"}}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace rose::data
