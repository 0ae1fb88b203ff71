// Weight files as users have them: PyTorch archives (a DataParallel state dict, a training
// checkpoint, the refused legacy format) and the toolkit's own checkpoints, read as data: archives
// that carry code, or declare more than they hold, are refused.

#include "rose/model/weights_file.h"

#include <gtest/gtest.h>

#include <functional>

#include "rose/core/error.h"
#include "rose/data/tensor_container.h"
#include "rose/model/checkpoint.h"
#include "rose/model/legacy_checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "test_support.h"

namespace rose::model {
namespace {

namespace fs = std::filesystem;

const std::filesystem::path kData = ROSE_MODEL_TEST_DATA;

void expect_tiny_tensors(const StateDict& weights, const std::string& prefix) {
  ASSERT_TRUE(weights.count(prefix + "0.weight"));
  EXPECT_TRUE(torch::equal(weights.at(prefix + "0.weight"),
                           torch::arange(6, torch::kFloat).view({3, 2, 1, 1}) + 10));
  EXPECT_TRUE(
      torch::equal(weights.at(prefix + "1.running_var"), torch::arange(3, torch::kFloat) + 50));
  EXPECT_EQ(weights.at(prefix + "1.num_batches_tracked").scalar_type(), torch::kLong);
  EXPECT_EQ(weights.at(prefix + "half").scalar_type(), torch::kFloat);  // float16 -> float32
  EXPECT_TRUE(
      torch::equal(weights.at(prefix + "half"), torch::arange(6, torch::kFloat).view({2, 3}) / 4));
  EXPECT_TRUE(
      torch::equal(weights.at(prefix + "view"), torch::arange(12, torch::kFloat).view({3, 4}).t()));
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
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("torch.save(torch.load("), std::string::npos)
        << error.what();
  }
  testing::TemporaryFolder folder;
  testing::write_text(folder / "junk.pth", "PK\x03\x04 not really a zip");
  EXPECT_THROW(read_weights_file(folder / "junk.pth"), core::FileError);
  EXPECT_THROW(read_weights_file(folder / "absent.pth"), core::FileError);
}

// A small RAFT-Stereo network's checkpoint with this training record.
Checkpoint small_raft_checkpoint(const nlohmann::json& training) {
  RaftStereoConfig config;
  config.hidden_dims = {32, 32, 32};
  config.corr_levels = 2;
  RaftStereo network(config);
  Checkpoint checkpoint;
  checkpoint.network = "raft-stereo";
  checkpoint.config = to_json(config);
  checkpoint.weights = state_dict_of(*network);
  checkpoint.training = training;
  return checkpoint;
}

TEST(Checkpoint, RoundTripWithConfigAndHashCheck) {
  testing::TemporaryFolder folder;
  const Checkpoint saved = small_raft_checkpoint({{"step", 12}});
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
  EXPECT_THROW(load_checkpoint(folder / "b.ckpt"), core::FileError);
}

void expect_refused(const std::filesystem::path& path, const std::string& words,
                    const std::function<void()>& read) {
  try {
    read();
    ADD_FAILURE() << path << " was read";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}

// The header as someone who knows the format rewrites it: every tensor kept, the content edited.
void rewrite_checkpoint_header(const std::filesystem::path& path,
                               const std::function<void(nlohmann::json&)>& edit) {
  std::vector<std::pair<data::ContainedTensor, std::vector<char>>> held;
  nlohmann::json content = data::read_tensor_container(path, [&](const data::ContainedTensor& t) {
    held.emplace_back(t, std::vector<char>(t.bytes));
    return static_cast<void*>(held.back().second.data());
  });
  edit(content);
  std::vector<data::TensorToWrite> tensors;
  for (const auto& [description, bytes] : held) tensors.push_back({description, bytes.data()});
  data::write_tensor_container(path, content, tensors);
}

// The record of the frames a network trained on (the leakage guard's) is covered by a hash in
// the header: emptied or removed by hand, the checkpoint is refused, not believed.
TEST(Checkpoint, ARecordOfTheFramesEmptiedByHandIsRefused) {
  testing::TemporaryFolder folder;
  const Checkpoint saved =
      small_raft_checkpoint({{"step", 3},
                             {"seen",
                              {{"runs", {"r (pretrain, 2 samples)"}},
                               {"frames", {"0000000000000001", "00000000000000a2"}}}}});
  save_checkpoint(folder / "a.ckpt", saved);
  EXPECT_EQ(read_weights_file(folder / "a.ckpt").exposure.frames.size(), 2u);
  const std::function<void(nlohmann::json&)> edits[] = {
      [](nlohmann::json& content) {
        content["training"]["seen"]["frames"] = nlohmann::json::array();
      },
      [](nlohmann::json& content) { content["training"].erase("seen"); },
      [](nlohmann::json& content) { content.erase("seen_hash"); },
      [](nlohmann::json& content) {  // the version set back to one before the hash: still checked
        content["version"] = 2;
        content["training"]["seen"]["frames"] = nlohmann::json::array();
      }};
  for (const auto& edit : edits) {
    fs::copy_file(folder / "a.ckpt", folder / "b.ckpt", fs::copy_options::overwrite_existing);
    rewrite_checkpoint_header(folder / "b.ckpt", edit);
    expect_refused(folder / "b.ckpt", "its record of the frames it trained on does not match",
                   [&] { load_checkpoint(folder / "b.ckpt"); });
  }
  // Another edit of the header (the step) leaves the record as it was: read.
  fs::copy_file(folder / "a.ckpt", folder / "b.ckpt", fs::copy_options::overwrite_existing);
  rewrite_checkpoint_header(folder / "b.ckpt",
                            [](nlohmann::json& c) { c["training"]["step"] = 4; });
  EXPECT_EQ(load_checkpoint(folder / "b.ckpt").training["step"], 4);
}

TEST(Checkpoint, AnEarlierFormatIsRefusedWithTheCommandAndConvertedAsData) {
  const std::filesystem::path v1 = kData / "tiny_v1.ckpt";
  EXPECT_FALSE(is_toolkit_checkpoint(v1));
  EXPECT_TRUE(is_legacy_checkpoint(v1));
  for (const auto& read : std::vector<std::function<void()>>{[&] { load_checkpoint(v1); },
                                                             [&] { read_weights_file(v1); },
                                                             [&] { read_torch_state_dict(v1); }})
    expect_refused(v1, "rose-train upgrade-checkpoint " + v1.string(), read);
  const Checkpoint old = read_legacy_checkpoint(v1);
  EXPECT_EQ(old.network, "raft-stereo");
  EXPECT_EQ(old.config["corr_levels"], 2);
  EXPECT_EQ(old.training["step"], 12);
  ASSERT_EQ(old.weights.size(), 3u);
  EXPECT_TRUE(torch::equal(old.weights.at("cnet.conv1.weight"),
                           torch::arange(6, torch::kFloat).view({3, 2, 1, 1}) + 10));
  EXPECT_EQ(old.weights.at("cnet.norm1.num_batches_tracked").item<std::int64_t>(), 7);
  EXPECT_TRUE(
      torch::equal(old.optimizer.at("cnet.conv1.weight.exp_avg"), torch::full({3, 2, 1, 1}, 0.25)));
  // Written again, it reads as the current format with the same weights.
  testing::TemporaryFolder folder;
  save_checkpoint(folder / "v2.ckpt", old);
  EXPECT_TRUE(is_toolkit_checkpoint(folder / "v2.ckpt"));
  EXPECT_EQ(weights_hash(load_checkpoint(folder / "v2.ckpt").weights), weights_hash(old.weights));
}

TEST(WeightsFile, ACodeCarryingArchiveIsRefusedAndRunsNothing) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  testing::TemporaryFolder folder;
  const std::filesystem::path armed = folder / "armed.ckpt", marker = folder / "marker";
  ASSERT_TRUE(testing::write_code_running_archive(armed, marker));
  // It is armed: PyTorch's own loader runs its code.
  ASSERT_EQ(testing::run_command("/usr/bin/python3 -c \"import torch; torch.jit.load('" +
                                 armed.string() + "')\"")
                .exit_code,
            0);
  ASSERT_TRUE(std::filesystem::exists(marker));
  std::filesystem::remove(marker);
  EXPECT_FALSE(is_legacy_checkpoint(armed));  // its state is not a dict of attributes
  expect_refused(armed, "a TorchScript archive, which is a program",
                 [&] { read_weights_file(armed); });
  expect_refused(armed, "not a rose checkpoint file", [&] { load_checkpoint(armed); });
  expect_refused(armed, "unsupported state", [&] { read_legacy_checkpoint(armed); });
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST(WeightsFile, ArchivesThatDeclareMoreThanTheyHoldAreRefused) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  testing::TemporaryFolder folder;
  // A zip bomb: 64 MB of zeros deflated to a few kB; and a tensor of 10^8 elements resting on
  // a storage of one (a zero stride), 553 bytes on disk.
  const std::string script =
      "import sys, zipfile, torch\n"
      "folder = sys.argv[1]\n"
      "torch.save({'w': torch.zeros(1)}, folder + '/bomb.pth')\n"
      "with zipfile.ZipFile(folder + '/bomb.pth', 'a', zipfile.ZIP_DEFLATED) as z:\n"
      "    z.writestr('bomb/data/9', bytes(64 << 20))\n"
      "torch.save({'w': torch.zeros(1).expand(10 ** 8)}, folder + '/stride.pth')\n";
  testing::write_text(folder / "craft.py", script);
  const auto made = testing::run_command("/usr/bin/python3 " + (folder / "craft.py").string() +
                                         " " + folder.path().string());
  ASSERT_EQ(made.exit_code, 0) << made.err;
  ASSERT_LT(std::filesystem::file_size(folder / "bomb.pth"), 1u << 20);
  expect_refused(folder / "bomb.pth", "is compressed",
                 [&] { read_torch_state_dict(folder / "bomb.pth"); });
  ASSERT_LT(std::filesystem::file_size(folder / "stride.pth"), 4096u);
  expect_refused(folder / "stride.pth", "does not fit in its storage record",
                 [&] { read_torch_state_dict(folder / "stride.pth"); });
  testing::write_bytes(folder / "random.pth", std::string("\x13\x37 random bytes"));
  expect_refused(folder / "random.pth", "neither a rose checkpoint nor a PyTorch archive",
                 [&] { read_weights_file(folder / "random.pth"); });
  expect_refused("/dev/zero", "not a regular file", [&] { read_weights_file("/dev/zero"); });
}

TEST(RaftStereoConfig, FromOfficialArgumentNames) {
  const RaftStereoConfig config = raft_stereo_config_from_json({{"n_gru_layers", "2"},
                                                                {"shared_backbone", "true"},
                                                                {"corr_implementation", "alt"},
                                                                {"hidden_dims", 64}});
  EXPECT_EQ(config.n_gru_layers, 2);
  EXPECT_TRUE(config.shared_backbone);
  EXPECT_EQ(config.correlation, CorrelationKind::kOnTheFly);
  EXPECT_EQ(config.hidden_dims[2], 64);
  EXPECT_THROW(raft_stereo_config_from_json({{"n_gru_layer", 2}}), std::invalid_argument);
  EXPECT_THROW(raft_stereo_config_from_json({{"n_gru_layers", 5}}), std::invalid_argument);
  try {  // the key and the value named, as every settings reader names them
    raft_stereo_config_from_json({{"n_gru_layers", "x"}});
    ADD_FAILURE() << "n_gru_layers x was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "RAFT-Stereo config: n_gru_layers: 'x' is not a whole number");
  }
}

}  // namespace
}  // namespace rose::model
