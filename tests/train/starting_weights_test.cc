// The weights a training run starts from, told by their content: a toolkit checkpoint, a released
// RoSe network (backbone.*), RAFT-Stereo's (update_block.*), and anything else refused by name;
// loaded strictly as a whole network, or with AFEM added to a start without it.

#include "rose/train/starting_weights.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/model/checkpoint.h"
#include "rose/model/module_provenance.h"
#include "rose/train/training_recipe.h"
#include "test_support.h"

namespace rose::train {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

model::RoseConfig small_network(bool enhancement = true) {
  const TrainingRecipe recipe = load_training_recipe(
      data::default_manifest_folder() / "train" / "sample-pretrain.yaml", {"catalog=c.db"});
  model::RoseConfig config = *recipe.network;
  config.enhancement = enhancement;
  return config;
}

// A toolkit checkpoint of `config` with weights drawn from `seed`.
fs::path write_checkpoint(const fs::path& file, const model::RoseConfig& config, int seed) {
  torch::manual_seed(seed);
  model::RoseNetwork network(config);
  model::Checkpoint checkpoint;
  checkpoint.network = "rose";
  checkpoint.config = model::to_json(config);
  checkpoint.weights = model::state_dict_of(*network);
  checkpoint.training = {{"step", 3}, {"modules", model::initial_provenance(*network)}};
  model::save_checkpoint(file, checkpoint);
  return file;
}

TEST(StartingWeights, AToolkitCheckpointIsToldByItsHeader) {
  testing::TemporaryFolder folder;
  const fs::path file = write_checkpoint(folder / "start.ckpt", small_network(), 1);
  const StartingWeights start = read_starting_weights(file, "init");
  EXPECT_EQ(start.kind, StartKind::kToolkitCheckpoint);
  EXPECT_TRUE(start.whole_network());
  EXPECT_EQ(start.config, model::to_json(small_network()));
  EXPECT_TRUE(start.modules.is_object());
  EXPECT_FALSE(start.has_foundation());  // its backbone's weights are initial
}

TEST(StartingWeights, WeightsOfNeitherNetworkAreRefusedByName) {
  testing::TemporaryFolder folder;
  testing::write_text(folder / "garbage.ckpt", "not weights");
  EXPECT_THROW(read_starting_weights(folder / "garbage.ckpt", "init"), core::FileError);
  model::Checkpoint unknown;
  unknown.network = "raft-stereo";
  unknown.config = model::to_json(model::RaftStereoConfig{});
  unknown.weights["some.weight"] = torch::zeros({2});
  model::save_checkpoint(folder / "raft.ckpt", unknown);
  EXPECT_EQ(read_starting_weights(folder / "raft.ckpt", "teacher").kind, StartKind::kRaftStereo);
  EXPECT_FALSE(read_starting_weights(folder / "raft.ckpt", "teacher").whole_network());
}

TEST(StartingWeights, AddingAfemIsTheOnlyDifferenceARecipeMayMake) {
  const json with = model::to_json(small_network(true));
  const json without = model::to_json(small_network(false));
  EXPECT_TRUE(adds_enhancement(with, without));
  EXPECT_FALSE(adds_enhancement(without, with));  // taking AFEM away is another network
  EXPECT_FALSE(adds_enhancement(with, with));
  json other = without;
  other["variant"] = "released";
  EXPECT_FALSE(adds_enhancement(with, other));  // AFEM and something else
  EXPECT_FALSE(adds_enhancement(with, json()));
}

TEST(StartingWeights, AStartIsLoadedWholeAndAfemAddedToOneWithoutIt) {
  testing::TemporaryFolder folder;
  const fs::path same = write_checkpoint(folder / "same.ckpt", small_network(), 2);
  torch::manual_seed(9);
  model::RoseNetwork network(small_network());
  const json provenance = load_starting_weights(*network, read_starting_weights(same, "init"));
  const model::Checkpoint written = model::load_checkpoint(same);
  EXPECT_EQ(model::weights_hash(model::state_dict_of(*network)),
            model::weights_hash(written.weights));
  EXPECT_EQ(provenance["fnet"]["source"], "initial");  // as the start recorded it

  const fs::path pretrained = write_checkpoint(folder / "no-afem.ckpt", small_network(false), 3);
  model::RoseNetwork with_afem(small_network(true));
  const json added = load_starting_weights(*with_afem, read_starting_weights(pretrained, "init"));
  EXPECT_EQ(added["enhance_block"]["source"], "initial");
  const model::StateDict loaded = model::state_dict_of(*with_afem);
  for (const auto& [name, tensor] : model::load_checkpoint(pretrained).weights)
    EXPECT_TRUE(torch::equal(loaded.at(name), tensor)) << name;

  // A start of another shape is a mismatch naming the file, and nothing is copied.
  model::RoseConfig wider = small_network();
  wider.raft.hidden_dims = {64, 64, 64};
  model::RoseNetwork other(wider);
  try {
    load_starting_weights(*other, read_starting_weights(same, "init"));
    FAIL() << "weights of another shape were loaded";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), same);
  }
}

}  // namespace
}  // namespace rose::train
