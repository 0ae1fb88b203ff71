// Weight files as users have them: PyTorch archives (a DataParallel state dict, a training
// checkpoint, the refused legacy format) and the toolkit's own checkpoints.

#include "rose/model/weights_file.h"

#include <gtest/gtest.h>

#include "rose/data/error.h"
#include "rose/model/checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "test_support.h"

namespace rose::model {
namespace {

const std::filesystem::path kData = ROSE_MODEL_TEST_DATA;

void expect_tiny_tensors(const StateDict& weights, const std::string& prefix) {
  ASSERT_TRUE(weights.count(prefix + "0.weight"));
  EXPECT_TRUE(torch::equal(weights.at(prefix + "0.weight"),
                           torch::arange(6, torch::kFloat).view({3, 2, 1, 1}) + 10));
  EXPECT_TRUE(torch::equal(weights.at(prefix + "1.running_var"), torch::arange(3, torch::kFloat) + 50));
  EXPECT_EQ(weights.at(prefix + "1.num_batches_tracked").scalar_type(), torch::kLong);
  EXPECT_EQ(weights.at(prefix + "half").scalar_type(), torch::kFloat);  // float16 -> float32
  EXPECT_TRUE(torch::equal(weights.at(prefix + "half"), torch::arange(6, torch::kFloat).view({2, 3}) / 4));
  EXPECT_TRUE(torch::equal(weights.at(prefix + "view"), torch::arange(12, torch::kFloat).view({3, 4}).t()));
}

TEST(WeightsFile, ReadsPyTorchArchivesAsReleased) {
  const StateDict parallel = read_torch_state_dict(kData / "tiny_dataparallel.pth");
  EXPECT_EQ(parallel.size(), 9u);
  expect_tiny_tensors(parallel, "module.");
  expect_tiny_tensors(strip_common_prefix(parallel, "module."), "");
  // A training checkpoint: the weights under "model", the optimizer's tensors left out.
  const StateDict checkpoint = read_torch_state_dict(kData / "tiny_checkpoint.pth");
  EXPECT_EQ(checkpoint.size(), 9u);
  expect_tiny_tensors(checkpoint, "");
}

TEST(WeightsFile, RefusesTheLegacyFormatAndJunkByName) {
  try {
    read_torch_state_dict(kData / "tiny_legacy.pth");
    ADD_FAILURE() << "the legacy format was read";
  } catch (const data::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("torch.save(torch.load("), std::string::npos)
        << error.what();
  }
  testing::TemporaryFolder folder;
  testing::write_text(folder / "junk.pth", "PK\x03\x04 not really a zip");
  EXPECT_THROW(read_weights_file(folder / "junk.pth"), data::FileError);
  EXPECT_THROW(read_weights_file(folder / "absent.pth"), data::FileError);
}

TEST(Checkpoint, RoundTripWithConfigAndHashCheck) {
  testing::TemporaryFolder folder;
  RaftStereoConfig config;
  config.hidden_dims = {32, 32, 32};
  config.corr_levels = 2;
  RaftStereo network(config);
  Checkpoint saved;
  saved.network = "raft-stereo";
  saved.config = to_json(config);
  saved.weights = state_dict_of(*network);
  saved.training = {{"step", 12}};
  save_checkpoint(folder / "a.ckpt", saved);
  const WeightsFile loaded = read_weights_file(folder / "a.ckpt");
  ASSERT_TRUE(loaded.network && loaded.config);
  EXPECT_EQ(*loaded.network, "raft-stereo");
  EXPECT_EQ(raft_stereo_config_from_json(*loaded.config).hidden_dims[0], 32);
  EXPECT_EQ(weights_hash(loaded.weights), weights_hash(saved.weights));
  EXPECT_EQ(load_checkpoint(folder / "a.ckpt").training["step"], 12);
  // A flipped byte in the middle of the file: refused, named.
  std::string bytes = testing::read_bytes(folder / "a.ckpt");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x55);
  testing::write_bytes(folder / "b.ckpt", bytes);
  EXPECT_THROW(load_checkpoint(folder / "b.ckpt"), data::FileError);
}

TEST(RaftStereoConfig, FromOfficialArgumentNames) {
  const RaftStereoConfig config = raft_stereo_config_from_json(
      {{"n_gru_layers", "2"}, {"shared_backbone", "true"}, {"corr_implementation", "alt"},
       {"hidden_dims", 64}});
  EXPECT_EQ(config.n_gru_layers, 2);
  EXPECT_TRUE(config.shared_backbone);
  EXPECT_EQ(config.correlation, CorrelationKind::kOnTheFly);
  EXPECT_EQ(config.hidden_dims[2], 64);
  EXPECT_THROW(raft_stereo_config_from_json({{"n_gru_layer", 2}}), std::invalid_argument);
  EXPECT_THROW(raft_stereo_config_from_json({{"n_gru_layers", "x"}}), std::invalid_argument);
  EXPECT_THROW(raft_stereo_config_from_json({{"n_gru_layers", 5}}), std::invalid_argument);
}

}  // namespace
}  // namespace rose::model
