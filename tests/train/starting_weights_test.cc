// The weights a training run starts from, told by their content: a toolkit checkpoint, a released
// RoSe network (backbone.*), RAFT-Stereo's (update_block.*), and anything else refused by name;
// loaded strictly as a whole network, or with AFEM added to a start without it.

#include "rose/train/starting_weights.h"

#include <gtest/gtest.h>

#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/model/checkpoint.h"
#include "rose/model/module_provenance.h"
#include "rose/model/training_record.h"
#include "rose/train/training_recipe.h"
#include "test_support.h"
#include "torch_save_with_python.h"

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
  checkpoint.training = {{"step", 3},
                         {"modules", model::to_json(model::initial_provenance(*network))}};
  model::save_checkpoint(file, checkpoint);
  return file;
}

TEST(StartingWeights, AToolkitCheckpointIsToldByItsHeader) {
  testing::TemporaryFolder folder;
  const fs::path file = write_checkpoint(folder / "start.ckpt", small_network(), 1);
  const StartingWeights start = read_starting_weights(file, "init");
  EXPECT_EQ(start.kind, StartKind::kToolkitCheckpoint);
  EXPECT_TRUE(start.whole_network());
  ASSERT_TRUE(start.network);
  EXPECT_EQ(model::to_json(*start.network), model::to_json(small_network()));
  ASSERT_TRUE(start.modules);
  EXPECT_EQ(start.modules->size(),
            model::initial_provenance(*model::RoseNetwork(small_network())).size());
  EXPECT_FALSE(start.has_foundation());  // its backbone's weights are initial
}

TEST(StartingWeights, TheAuthorsFilesAreToldByTheirNamesAndOthersRefusedByName) {
  testing::TemporaryFolder folder;
  // As the released scripts and the official RAFT-Stereo code save them, through torch.save.
  torch::manual_seed(4);
  model::RoseNetwork released(small_network());
  testing::torch_save_with_python(model::state_dict_of(*released), folder / "released.pth",
                                  "module.", true);
  const StartingWeights rose = read_starting_weights(folder / "released.pth", "init");
  EXPECT_EQ(rose.kind, StartKind::kReleasedRose);
  EXPECT_EQ(rose.weights.count("module.fnet.conv1.weight"), 0u);  // DataParallel's prefix gone
  EXPECT_EQ(rose.weights.count("fnet.conv1.weight"), 1u);
  ASSERT_TRUE(rose.network);
  EXPECT_EQ(rose.network->variant, model::RoseVariant::kReleased);

  model::StateDict raft;
  raft["update_block.gru08.convz.weight"] = torch::zeros({2, 2, 3, 3});
  testing::torch_save_with_python(raft, folder / "raftstereo.pth");
  const StartingWeights part = read_starting_weights(folder / "raftstereo.pth", "init");
  EXPECT_EQ(part.kind, StartKind::kRaftStereo);
  EXPECT_FALSE(part.whole_network());

  model::StateDict neither;
  neither["classifier.weight"] = torch::zeros({2});
  testing::torch_save_with_python(neither, folder / "other.pth");
  try {
    read_starting_weights(folder / "other.pth", "teacher");
    FAIL() << "weights of neither network were taken";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder / "other.pth");
    EXPECT_NE(std::string(error.what()).find("teacher weights are neither a RoSe network"),
              std::string::npos)
        << error.what();
  }
  testing::write_text(folder / "garbage.ckpt", "not weights");
  try {
    read_starting_weights(folder / "garbage.ckpt", "init");
    FAIL() << "a file of no weights was taken";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder / "garbage.ckpt");
  }
}

TEST(StartingWeights, AddingAfemIsTheOnlyDifferenceARecipeMayMake) {
  const model::RoseConfig with = small_network(true);
  const model::RoseConfig without = small_network(false);
  EXPECT_TRUE(adds_enhancement(with, without));
  EXPECT_FALSE(adds_enhancement(without, with));  // taking AFEM away is another network
  EXPECT_FALSE(adds_enhancement(with, with));
  model::RoseConfig other = without;
  other.variant = model::RoseVariant::kReleased;
  EXPECT_FALSE(adds_enhancement(with, other));  // AFEM and something else
}

TEST(StartingWeights, AStartIsLoadedWholeAndAfemAddedToOneWithoutIt) {
  testing::TemporaryFolder folder;
  const fs::path same = write_checkpoint(folder / "same.ckpt", small_network(), 2);
  torch::manual_seed(9);
  model::RoseNetwork network(small_network());
  const model::ModuleProvenance provenance =
      load_starting_weights(*network, read_starting_weights(same, "init"));
  const model::Checkpoint written = model::load_checkpoint(same);
  EXPECT_EQ(model::weights_hash(model::state_dict_of(*network)),
            model::weights_hash(written.weights));
  EXPECT_EQ(provenance.at("fnet").kind,
            model::ModuleSource::Kind::kInitial);  // as the start recorded it

  const fs::path pretrained = write_checkpoint(folder / "no-afem.ckpt", small_network(false), 3);
  model::RoseNetwork with_afem(small_network(true));
  const model::ModuleProvenance added =
      load_starting_weights(*with_afem, read_starting_weights(pretrained, "init"));
  EXPECT_EQ(added.at("enhance_block").kind, model::ModuleSource::Kind::kInitial);
  const model::StateDict loaded = model::state_dict_of(*with_afem);
  for (const auto& [name, tensor] : model::load_checkpoint(pretrained).weights)
    EXPECT_TRUE(torch::equal(loaded.at(name), tensor)) << name;

  // A start of another shape is a mismatch naming the file, and nothing is copied.
  model::RoseConfig wider = small_network();
  wider.raft.hidden_dims = {64, 64, 64};
  model::RoseNetwork other(wider);
  const std::string before = model::weights_hash(model::state_dict_of(*other));
  try {
    load_starting_weights(*other, read_starting_weights(same, "init"));
    FAIL() << "weights of another shape were loaded";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), same);
  }
  EXPECT_EQ(model::weights_hash(model::state_dict_of(*other)), before);
}

}  // namespace
}  // namespace rose::train
