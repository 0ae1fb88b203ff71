#include "rose/train/training_set.h"

#include <gtest/gtest.h>

#include "rose/catalog/dataset_indexer.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/image_io.h"
#include "rose/data/sample_inspection.h"
#include "rose/train/validation_holdout.h"
#include "rose/translate/synthesis_pipeline.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;

class TrainingSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    catalog_ = testing::index_street_scene(folder_.path(), 3, 160, 64);
    translate::SynthesisOptions synthesis;
    synthesis.output_root = folder_ / "adverse";
    synthesis.weathers = {"fog", "night"};
    synthesis.preset_folders = translate::preset_folders(data::default_manifest_folder());
    synthesis.jobs = 1;
    translate::run_synthesis(*catalog_, synthesis);
  }

  ExampleOptions options() const {
    ExampleOptions example;
    example.crop_width = 128;
    example.crop_height = 64;
    example.augmentation.occlusion_probability = 1.0;
    example.augmentation.occlusion_min_side = 10;
    example.augmentation.occlusion_max_side = 20;
    return example;
  }

  testing::TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
};

TEST_F(TrainingSetTest, ExamplesPairTheClearViewsWithARenditionAndAreSeededPerSample) {
  const TrainingSet set(*catalog_,
                        {std::nullopt, std::nullopt, {"fog", "night"}, false, {}, {}, 0.0, {}});
  ASSERT_EQ(set.size(), 3u);
  EXPECT_EQ(set.renditions_per_weather().at("fog"), 3u);
  const TrainingExample example = set.load(1, 0, 42, options());
  EXPECT_EQ(example.clear_left.sizes(), (std::vector<int64_t>{3, 64, 128}));
  EXPECT_EQ(example.adverse_right.sizes(), example.clear_left.sizes());
  EXPECT_EQ(example.disparity.sizes(), (std::vector<int64_t>{1, 64, 128}));
  EXPECT_TRUE(example.weather == "fog" || example.weather == "night");
  EXPECT_GE(example.clear_left.min().item<float>(), 0.0f);
  EXPECT_LE(example.adverse_left.max().item<float>(), 1.0f);
  // The adverse copy differs from the clear one; the disparity is known where valid.
  EXPECT_GT((example.adverse_left - example.clear_left).abs().mean().item<float>(), 0.01f);
  EXPECT_GT(example.disparity_valid.mean().item<float>(), 0.5f);

  // Same (seed, epoch, sample): the same bytes; another epoch: another draw.
  const TrainingExample again = set.load(1, 0, 42, options());
  EXPECT_TRUE(torch::equal(example.adverse_right, again.adverse_right));
  EXPECT_TRUE(torch::equal(example.clear_left, again.clear_left));
  const TrainingExample later = set.load(1, 1, 42, options());
  EXPECT_FALSE(torch::equal(example.adverse_right, later.adverse_right));

  const TrainingBatch batch = collate({example, later});
  EXPECT_EQ(batch.size(), 2u);
  EXPECT_EQ(batch.adverse_left.sizes(), (std::vector<int64_t>{2, 3, 64, 128}));
}

TEST_F(TrainingSetTest, TheClearPairCanStandInForTheAdverseCopy) {
  const TrainingSet set(*catalog_, {std::nullopt, std::nullopt, {"fog"}, false, {}, {}, 0.0, {}});
  ExampleOptions clear_only = options();
  clear_only.clear_as_adverse_probability = 1.0;
  clear_only.augmentation.occlusion_probability = 0.0;
  clear_only.augmentation.color.enabled = false;
  const TrainingExample example = set.load(0, 0, 1, clear_only);
  EXPECT_EQ(example.weather, "clear");
  EXPECT_TRUE(torch::equal(example.adverse_left, example.clear_left));
}

// The photometric losses compare the views as rendered: the plain copies carry no jitter, grid
// mask or occlusion, and the network's copies do.
TEST_F(TrainingSetTest, PlainCopiesAreTheViewsBeforeAugmentation) {
  const TrainingSet set(*catalog_, {std::nullopt, std::nullopt, {"fog"}, false, {}, {}, 0.0, {}});
  ExampleOptions augmented = options();
  augmented.augmentation.color_target = JitterTarget::kBoth;
  augmented.augmentation.grid_mask_probability = 1.0;
  const TrainingExample example = set.load(0, 0, 7, augmented);
  ExampleOptions plain = options();
  plain.augmentation.color.enabled = false;
  plain.augmentation.occlusion_probability = 0.0;
  const TrainingExample reference = set.load(0, 0, 7, plain);
  EXPECT_TRUE(torch::equal(example.plain_clear_left, reference.clear_left));
  EXPECT_TRUE(torch::equal(example.plain_clear_right, reference.clear_right));
  EXPECT_TRUE(torch::equal(example.plain_adverse_left, reference.adverse_left));
  EXPECT_TRUE(torch::equal(example.plain_adverse_right, reference.adverse_right));
  EXPECT_FALSE(torch::equal(example.clear_left, example.plain_clear_left));
  EXPECT_FALSE(torch::equal(example.adverse_right, example.plain_adverse_right));
  const TrainingBatch batch = collate({example, reference});
  EXPECT_TRUE(torch::equal(batch.plain_adverse_left[1], reference.adverse_left));
}

TEST_F(TrainingSetTest, ASplitLabelSelectsOneFolderOfAWeather) {
  translate::SynthesisOptions synthesis;
  synthesis.output_root = folder_ / "adverse";
  synthesis.weathers = {"fog"};
  synthesis.severity = 5;  // fog_s5 beside fog (the preset's default severity)
  synthesis.preset_folders = translate::preset_folders(data::default_manifest_folder());
  synthesis.jobs = 1;
  translate::run_synthesis(*catalog_, synthesis);
  fs::remove_all(folder_ / "adverse/fog");  // any draw of the default fog would now throw

  const TrainingSet severe(*catalog_,
                           {std::nullopt, std::nullopt, {"syn-fog-s5"}, false, {}, {}, 0.0, {}});
  EXPECT_EQ(severe.size(), 3u);
  EXPECT_EQ(severe.renditions_per_weather().at("syn-fog-s5"), 3u);
  // Every draw reads fog_s5: one of the default fog would throw, its files being gone.
  for (std::size_t epoch = 0; epoch < 8; ++epoch)
    for (std::size_t index = 0; index < severe.size(); ++index)
      EXPECT_EQ(severe.load(index, epoch, 7, options()).weather, "fog");

  // The weather's name takes both folders: some draw reads the removed default fog. Asked for
  // beside it, the label still counts its own renditions.
  const TrainingSet both(
      *catalog_, {std::nullopt, std::nullopt, {"fog", "syn-fog-s5"}, false, {}, {}, 0.0, {}});
  EXPECT_EQ(both.renditions_per_weather().at("fog"), 3u);
  EXPECT_EQ(both.renditions_per_weather().at("syn-fog-s5"), 3u);
  bool read_the_default = false;
  for (std::size_t epoch = 0; epoch < 8 && !read_the_default; ++epoch)
    for (std::size_t index = 0; index < both.size(); ++index) try {
        both.load(index, epoch, 7, options());
      } catch (const core::FileError&) {
        read_the_default = true;
      }
  EXPECT_TRUE(read_the_default);
}

TEST_F(TrainingSetTest, MissingRenditionsAreClearErrors) {
  try {
    TrainingSet(*catalog_, {std::nullopt, std::nullopt, {"fog", "rain"}, false, {}, {}, 0.0, {}});
    FAIL() << "no rain renditions";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("rain"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("rose-synth run"), std::string::npos);
  }
  EXPECT_THROW(
      TrainingSet(*catalog_, {std::string("kitti2012"), std::nullopt, {}, false, {}, {}, 0.0, {}}),
      core::FileError);
}

// A crop larger than the frames (KITTI's 375 rows under the paper's 384) takes them padded as the
// released transforms pad: rows added at the top repeat the first row, columns at the right the
// last column, and the disparity is unknown there; the rendition is padded alike.
TEST_F(TrainingSetTest, ACropLargerThanTheFrameTakesItPaddedAtTheTopAndRight) {
  const TrainingSet set(*catalog_, {std::nullopt, std::nullopt, {"fog"}, true, {}, {}, 0.0, {}});
  ExampleOptions larger;
  larger.crop_width = 192;  // the frames are 160 x 64
  larger.crop_height = 96;
  larger.augmentation.color.enabled = false;
  const TrainingExample example = set.load(0, 0, 1, larger);
  ASSERT_EQ(example.clear_left.sizes(), (std::vector<int64_t>{3, 96, 192}));
  ASSERT_EQ(example.adverse_left.sizes(), (std::vector<int64_t>{3, 96, 192}));
  using torch::indexing::Slice;
  const torch::Tensor first_row = example.plain_clear_left.index({Slice(), Slice(32, 33), Slice()});
  EXPECT_TRUE(torch::equal(example.plain_clear_left.index({Slice(), Slice(0, 32), Slice()}),
                           first_row.expand({3, 32, 192})));
  const torch::Tensor last_column =
      example.plain_adverse_left.index({Slice(), Slice(), Slice(159, 160)});
  EXPECT_TRUE(torch::equal(example.plain_adverse_left.index({Slice(), Slice(), Slice(160, 192)}),
                           last_column.expand({3, 96, 32})));
  EXPECT_EQ(example.disparity_valid.index({Slice(), Slice(0, 32), Slice()}).sum().item<float>(), 0);
  EXPECT_EQ(example.disparity_valid.index({Slice(), Slice(), Slice(160, 192)}).sum().item<float>(),
            0);
  EXPECT_GT(
      example.disparity_valid.index({Slice(), Slice(32, 96), Slice(0, 160)}).mean().item<float>(),
      0.5f);
}

// The holdout follows each sample's identity: training leaves out exactly the samples validation
// keeps, whatever the catalog.
TEST_F(TrainingSetTest, TheValidationHoldoutIsLeftOutOfTraining) {
  TrainingSelection selection{std::nullopt, std::nullopt, {}, true, {}, {}, 0.0, {}};
  const std::size_t all = TrainingSet(*catalog_, selection).size();
  std::size_t held_out = 0;
  for (const catalog::CatalogSample& row : catalog_->samples({}))
    held_out += held_out_for_validation(row.sample, 0.5);
  selection.validation_holdout = 0.5;
  if (held_out == all) {
    EXPECT_THROW(TrainingSet(*catalog_, selection), core::FileError);
  } else {
    EXPECT_EQ(TrainingSet(*catalog_, selection).size(), all - held_out);
  }
  EXPECT_FALSE(held_out_for_validation(catalog_->samples({}).front().sample, 0.0));
  EXPECT_TRUE(held_out_for_validation(catalog_->samples({}).front().sample, 1.0));
}

TEST_F(TrainingSetTest, ASequenceListSelectsExactlyItsSequences) {
  // Frames 0 and 1 of drive a, frame 2 of drive b.
  std::vector<catalog::CatalogSample> rows = catalog_->samples();
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    data::StereoSample sample = rows[i].sample;
    sample.sequence = i < 2 ? "drive-a" : "drive-b";
    catalog_->upsert_sample(catalog_->datasets().at(0).id, sample, rows[i].fingerprint);
  }
  const auto identities_of = [&](const std::vector<std::size_t>& indices) {
    std::set<std::uint64_t> identities;
    for (const std::size_t i : indices)
      identities.insert(data::frame_identity(rows[i].root, rows[i].sample));
    return identities;
  };
  TrainingSelection only_a{std::nullopt, std::nullopt, {"fog"}, false, {"drive-a"}, {}, 0.0, {}};
  const TrainingSet a(*catalog_, only_a);
  EXPECT_EQ(a.size(), 2u);
  EXPECT_EQ(a.frame_identities(), identities_of({0, 1}));
  TrainingSelection not_a{std::nullopt, std::nullopt, {}, false, {}, {"drive-a"}, 0.0, {}};
  const TrainingSet b(*catalog_, not_a);
  EXPECT_EQ(b.frame_identities(), identities_of({2}));
  TrainingSelection none{std::nullopt, std::nullopt, {}, false, {"drive-c"}, {}, 0.0, {}};
  try {
    TrainingSet(*catalog_, none);
    FAIL() << "a selection of no sequence the catalog has was accepted";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("sequences selected"), std::string::npos)
        << error.what();
  }
}

// The released steps add Virtual KITTI 2 twice to every epoch, its pairs read as they are: each
// mixed sample appears `repeat` times with a crop of its own and its pair as the adverse input.
TEST_F(TrainingSetTest, AMixedDatasetJoinsEveryEpochRepeatedWithItsOwnPairAsTheAdverseInput) {
  const fs::path vkitti2 = folder_ / "vkitti2";
  for (const std::string variation : {"Scene01/clone", "Scene01/fog"})
    for (int frame = 0; frame < 2; ++frame) {
      const std::string name = "0000" + std::to_string(frame);
      const std::string rgb = variation + "/frames/rgb/";
      testing::write_pair(vkitti2, rgb + "Camera_0/rgb_" + name + ".jpg",
                          rgb + "Camera_1/rgb_" + name + ".jpg", 160, 64);
      const fs::path depth =
          vkitti2 / variation / "frames/depth/Camera_0" / ("depth_" + name + ".png");
      data::write_image(depth, cv::Mat1w(64, 160, std::uint16_t(2000)));
    }
  TrainingSelection selection{std::nullopt, std::nullopt, {"fog", "night"}, false, {}, {}, 0.0, {}};
  selection.mixed_datasets = {{"vkitti2", 2}};
  try {
    TrainingSet(*catalog_, selection);
    FAIL() << "a mix of a dataset the catalog does not hold was accepted";
  } catch (const core::FileError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("no vkitti2 samples"), std::string::npos) << message;
    EXPECT_NE(message.find("rose-synth index"), std::string::npos) << message;
    EXPECT_NE(message.find("mix.vkitti2=0"), std::string::npos) << message;
  }

  catalog::index_dataset(*catalog_, *data::make_dataset_adapter("vkitti2"), vkitti2);
  // Without a mix the Virtual KITTI 2 samples, which have no renditions, are not drawn.
  EXPECT_EQ(
      TrainingSet(*catalog_, {std::nullopt, std::nullopt, {"fog", "night"}, false, {}, {}, 0.0, {}})
          .size(),
      3u);
  selection.needs_ground_truth = true;
  const TrainingSet set(*catalog_, selection);
  // Every variation, clone and fog, twice; the selection of every dataset does not take the
  // mixed one a third time.
  ASSERT_EQ(set.size(), 3u + 2u * 4u);
  EXPECT_EQ(set.mixed_examples().at("vkitti2"), 8u);
  ExampleOptions plain = options();
  plain.augmentation.occlusion_probability = 0.0;
  plain.augmentation.color.enabled = false;
  std::set<std::string> weathers;
  for (std::size_t index = 3; index < set.size(); ++index) {
    const TrainingExample example = set.load(index, 0, 7, plain);
    EXPECT_TRUE(torch::equal(example.adverse_left, example.clear_left)) << index;
    EXPECT_TRUE(torch::equal(example.plain_adverse_right, example.plain_clear_right)) << index;
    EXPECT_TRUE(example.disparity.defined());
    weathers.insert(example.weather);
  }
  EXPECT_EQ(weathers, (std::set<std::string>{"clear", "foggy"}));
  // A later catalog of the recipe adds no mix (the first gives it) and still leaves it out.
  TrainingSelection later = selection;
  later.adds_mixed_datasets = false;
  EXPECT_EQ(TrainingSet(*catalog_, later).size(), 3u);
  // The validation holdout applies to the mixed samples too.
  TrainingSelection holdout = selection;
  holdout.validation_holdout = 0.5;
  std::size_t mixed_kept = 0, main_kept = 0;
  for (const catalog::CatalogSample& row : catalog_->samples({}))
    (row.sample.dataset == "vkitti2" ? mixed_kept : main_kept) +=
        !held_out_for_validation(row.sample, 0.5);
  if (main_kept > 0 && mixed_kept > 0) {
    EXPECT_EQ(TrainingSet(*catalog_, holdout).mixed_examples().at("vkitti2"), 2 * mixed_kept);
  }
  // A sample's second repeat draws its own crop: over the four samples, some crop differs.
  bool some_crop_differs = false;
  for (std::size_t index = 3; index < 7; ++index)
    some_crop_differs |= !torch::equal(set.load(index, 0, 7, plain).clear_left,
                                       set.load(index + 4, 0, 7, plain).clear_left);
  EXPECT_TRUE(some_crop_differs);
}

}  // namespace
}  // namespace rose::train
