// Exports for the official Python code: the released RoSe layout is the released network's state
// dict entry for entry (602 for ViT-B), the RAFT-Stereo layout the official one's, both read by
// python3-torch's torch.load; what the target code cannot hold is refused by module name.

#include "rose/model/checkpoint_export.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "reference_fixture.h"
#include "rose/core/error.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/rose_network.h"
#include "rose/model/weights_file.h"
#include "test_support.h"

namespace rose::model {
namespace {

namespace fs = std::filesystem;

Checkpoint checkpoint_of(const std::string& network_name, const nlohmann::json& config,
                         torch::nn::Module& network) {
  Checkpoint checkpoint;
  checkpoint.network = network_name;
  checkpoint.config = config;
  checkpoint.weights = state_dict_of(network);
  checkpoint.training = {{"step", 7}};
  return checkpoint;
}

RoseConfig small_rose_config(RoseVariant variant) {
  return rose_config_from_json(
      {{"vfm",
        {{"encoder", "custom"},
         {"embed_dim", 16},
         {"depth", 4},
         {"num_heads", 2},
         {"position_grid", 3},
         {"taps", {0, 1, 2, 3}},
         {"dpt_channels", {8, 8, 8, 8}},
         {"features", 8}}},
       {"raft", {{"n_gru_layers", 2}, {"corr_levels", 2}, {"corr_radius", 2}}},
       {"variant", rose_variant_name(variant)}});
}

// The checkpoint of a small network of the released variant, its weights drawn from `seed`.
Checkpoint small_released_rose_checkpoint(std::uint64_t seed) {
  torch::manual_seed(seed);
  const RoseConfig config = small_rose_config(RoseVariant::kReleased);
  RoseNetwork network(config);
  return checkpoint_of("rose", to_json(config), *network);
}

// "name<TAB>d0,d1,..." per entry, sorted by name, as the reference fixture lists them.
std::string layout_of(const StateDict& weights) {
  std::string text;
  for (const auto& [name, tensor] : weights) {
    text += name + "\t";
    for (int64_t i = 0; i < tensor.dim(); ++i)
      text += (i ? "," : "") + std::to_string(tensor.size(i));
    text += "\n";
  }
  return text;
}

// What python3-torch's torch.load finds in `path`, in the fixture's listing.
testing::CommandResult python_layout(const fs::path& path, const std::string& under) {
  const std::string script =
      "import sys, torch\n"
      "d = torch.load(sys.argv[1], map_location='cpu')\n"
      "d = d[sys.argv[2]] if sys.argv[2] else d\n"
      "for k in sorted(d): print(k + '\\t' + ','.join(str(s) for s in d[k].shape))\n";
  testing::write_text(path.string() + ".py", script);
  return testing::run_command("/usr/bin/python3 " + path.string() + ".py " + path.string() + " '" +
                              under + "'");
}

TEST(CheckpointExport, ReleasedLayoutOfViTBIsTheReleasedCheckpointsEntryForEntry) {
  RoseConfig config;
  config.variant = RoseVariant::kReleased;
  config.raft.context_norm = NormKind::kBatch;
  RoseNetwork network(config);
  const StateDict exported = exported_state_dict(checkpoint_of("rose", to_json(config), *network),
                                                 ExportLayout::kReleasedRose);
  std::ifstream keys(testing::kModelData / "rose_released_keys.txt");
  std::stringstream released;
  released << keys.rdbuf();
  EXPECT_EQ(exported.size(), 602u);
  EXPECT_EQ(layout_of(exported), released.str());
}

TEST(CheckpointExport, BothLayoutsRoundTripThroughPythonTorch) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  testing::TemporaryFolder folder;
  torch::manual_seed(3);
  const RoseConfig config = small_rose_config(RoseVariant::kReleased);
  RoseNetwork rose(config);
  const Checkpoint rose_checkpoint = checkpoint_of("rose", to_json(config), *rose);
  const ExportSummary summary = write_export(rose_checkpoint, ExportLayout::kReleasedRose,
                                             folder / "rose.pth", folder / "rose.ckpt");
  const StateDict expected = exported_state_dict(rose_checkpoint, ExportLayout::kReleasedRose);
  EXPECT_EQ(summary.entries, expected.size());
  EXPECT_EQ(summary.placeholders, 46u);
  auto loaded = python_layout(folder / "rose.pth", "model");
  ASSERT_EQ(loaded.exit_code, 0) << loaded.err;
  EXPECT_EQ(loaded.out, layout_of(expected));

  // Read back here: the same tensors, and the network and configuration from the description.
  const WeightsFile file = read_weights_file(folder / "rose.pth");
  ASSERT_EQ(file.weights.size(), expected.size());
  for (const auto& [name, tensor] : expected)
    EXPECT_TRUE(torch::equal(file.weights.at(name), tensor)) << name;
  ASSERT_TRUE(file.network && file.config);
  EXPECT_EQ(*file.network, "rose");
  EXPECT_EQ(*file.config, rose_checkpoint.config);
  const nlohmann::json description =
      nlohmann::json::parse(testing::read_bytes(folder / "rose.json"));
  EXPECT_EQ(description["checkpoint"]["step"], 7);
  EXPECT_EQ(description["layout"], "released");

  RaftStereoConfig raft_config;
  RaftStereo raft(raft_config);
  const Checkpoint raft_checkpoint = checkpoint_of("raft-stereo", to_json(raft_config), *raft);
  write_export(raft_checkpoint, ExportLayout::kRaftStereo, folder / "raft.pth", folder / "r.ckpt");
  loaded = python_layout(folder / "raft.pth", "");
  ASSERT_EQ(loaded.exit_code, 0) << loaded.err;
  StateDict official;
  for (const auto& [name, tensor] : raft_checkpoint.weights) official["module." + name] = tensor;
  EXPECT_EQ(official.size(), 337u);  // the official network's entries
  EXPECT_EQ(loaded.out, layout_of(official));
}

TEST(CheckpointExport, WhatTheTargetCodeCannotHoldIsRefusedByModule) {
  torch::manual_seed(3);
  const RoseConfig paper = small_rose_config(RoseVariant::kPaper);
  RoseNetwork network(paper);
  Checkpoint checkpoint = checkpoint_of("rose", to_json(paper), *network);
  checkpoint.training["modules"] = {{"enhance_block", {{"source", "trained"}, {"step", "self"}}}};
  const auto refused = [&](ExportLayout layout, const std::string& words) {
    try {
      exported_state_dict(checkpoint, layout);
      ADD_FAILURE() << "not refused: " << words;
    } catch (const core::UsageError& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  };
  refused(ExportLayout::kReleasedRose, "enhance_block.fgm_block");
  refused(ExportLayout::kRaftStereo,
          "holds a raft-stereo network, and the checkpoint holds a rose");
  // A pre-training of the paper's network never ran AFEM, so its filter holds nothing to lose.
  checkpoint.training["modules"]["enhance_block"]["source"] = "initial";
  EXPECT_EQ(exported_state_dict(checkpoint, ExportLayout::kReleasedRose).size(),
            checkpoint.weights.size() + 46);
}

TEST(CheckpointExport, ADescriptionOfOtherWeightsIsRefusedAndOtherJsonIgnored) {
  testing::TemporaryFolder folder;
  torch::manual_seed(4);
  const RoseConfig config = small_rose_config(RoseVariant::kReleased);
  RoseNetwork network(config);
  const Checkpoint checkpoint = checkpoint_of("rose", to_json(config), *network);
  write_export(checkpoint, ExportLayout::kReleasedRose, folder / "a.pth", folder / "a.ckpt");
  EXPECT_THROW(write_export(checkpoint, ExportLayout::kReleasedRose, folder / "a.json", "a.ckpt"),
               core::UsageError);
  // Nothing lands on the checkpoint, nor on another program's JSON of the description's name.
  save_checkpoint(folder / "c.ckpt", checkpoint);
  const std::string before = testing::read_bytes(folder / "c.ckpt");
  EXPECT_THROW(
      write_export(checkpoint, ExportLayout::kReleasedRose, folder / "c.ckpt", folder / "c.ckpt"),
      core::UsageError);
  EXPECT_EQ(testing::read_bytes(folder / "c.ckpt"), before);
  testing::write_text(folder / "d.json", "{\"name\": \"a user's settings\"}");
  EXPECT_THROW(
      write_export(checkpoint, ExportLayout::kReleasedRose, folder / "d.pth", folder / "c.ckpt"),
      core::UsageError);
  EXPECT_EQ(testing::read_bytes(folder / "d.json"), "{\"name\": \"a user's settings\"}");
  EXPECT_FALSE(fs::exists(folder / "d.pth"));
  // Another export's weights under this name: they carry their own description inside the
  // archive, which is what is read (the file beside it describes a.pth's old weights).
  torch::manual_seed(5);
  RoseNetwork other(config);
  Checkpoint other_checkpoint = checkpoint_of("rose", to_json(config), *other);
  other_checkpoint.training["step"] = 9;
  write_export(other_checkpoint, ExportLayout::kReleasedRose, folder / "b.pth", folder / "b.ckpt");
  fs::copy_file(folder / "b.pth", folder / "a.pth", fs::copy_options::overwrite_existing);
  EXPECT_EQ(weights_hash(read_weights_file(folder / "a.pth").weights),
            weights_hash(read_weights_file(folder / "b.pth").weights));
  if (!testing::python_torch_available()) return;
  // A state dict torch.save wrote (no description inside) beside an export's description of other
  // weights: refused, naming the description; beside another program's JSON: a plain state dict.
  testing::write_text(folder / "plain.py",
                      "import sys, torch\n"
                      "torch.save({'model': {'w': torch.zeros(2)}}, sys.argv[1])\n");
  ASSERT_EQ(testing::run_command("/usr/bin/python3 " + (folder / "plain.py").string() + " " +
                                 (folder / "p.pth").string())
                .exit_code,
            0);
  fs::copy_file(folder / "b.json", folder / "p.json");
  try {
    read_weights_file(folder / "p.pth");
    ADD_FAILURE() << "a description of other weights was read";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder / "p.json");
    EXPECT_NE(std::string(error.what()).find("describes other weights"), std::string::npos);
  }
  testing::write_text(folder / "p.json", "{\"name\": \"some other tool's file\"}");
  const WeightsFile plain = read_weights_file(folder / "p.pth");
  EXPECT_FALSE(plain.network.has_value());
  EXPECT_FALSE(plain.config.has_value());
}

// What the network trained on travels inside the export: emptying "seen" in the JSON beside it
// changes nothing, emptying it inside the archive is refused by its hash, and torch.load reads
// the archive with the record in it.
TEST(CheckpointExport, TheRecordOfTrainingFramesTravelsInsideTheFile) {
  testing::TemporaryFolder folder;
  Checkpoint checkpoint = small_released_rose_checkpoint(6);
  checkpoint.training["seen"] = {{"runs", {"r (pretrain, 2 samples)"}},
                                 {"frames", {"0000000000000001", "00000000000000a2"}}};
  write_export(checkpoint, ExportLayout::kReleasedRose, folder / "a.pth", folder / "a.ckpt");
  EXPECT_EQ(read_weights_file(folder / "a.pth").exposure.frames.size(), 2u);
  nlohmann::json beside = nlohmann::json::parse(testing::read_bytes(folder / "a.json"));
  beside["seen"]["frames"] = nlohmann::json::array();
  testing::write_text(folder / "a.json", beside.dump());
  EXPECT_EQ(read_weights_file(folder / "a.pth").exposure.frames.size(), 2u);
  fs::remove(folder / "a.json");
  EXPECT_EQ(read_weights_file(folder / "a.pth").exposure.frames.size(), 2u);
  if (!testing::python_torch_available()) return;
  // Rewritten with Python's zipfile, its record emptied: refused, naming the record.
  testing::write_text(folder / "edit.py",
                      "import sys, json, zipfile, torch\n"
                      "src, dst = sys.argv[1], sys.argv[2]\n"
                      "with zipfile.ZipFile(src) as a, zipfile.ZipFile(dst, 'w') as b:\n"
                      "    for info in a.infolist():\n"
                      "        data = a.read(info.filename)\n"
                      "        if info.filename.endswith('/rose.json'):\n"
                      "            d = json.loads(data); d['seen']['frames'] = []\n"
                      "            data = json.dumps(d).encode()\n"
                      "        b.writestr(info, data)\n"
                      "print(len(torch.load(src, map_location='cpu')['model']))\n");
  const auto edited =
      testing::run_command("/usr/bin/python3 " + (folder / "edit.py").string() + " " +
                           (folder / "a.pth").string() + " " + (folder / "e.pth").string());
  ASSERT_EQ(edited.exit_code, 0) << edited.err;
  EXPECT_EQ(std::stoul(edited.out),
            exported_state_dict(checkpoint, ExportLayout::kReleasedRose).size());
  try {
    read_weights_file(folder / "e.pth");
    ADD_FAILURE() << "an emptied record was believed";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("rose.json"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("does not match its recorded hash"), std::string::npos)
        << error.what();
  }
}

// A header edited to describe another network than its weights (a larger foundation model over
// small weights) is refused before anything is written: its export could never load.
TEST(CheckpointExport, WeightsThatDoNotFitTheirConfigurationAreNotExported) {
  testing::TemporaryFolder folder;
  Checkpoint checkpoint = small_released_rose_checkpoint(7);
  checkpoint.config["vfm"]["embed_dim"] = 32;
  try {
    write_export(checkpoint, ExportLayout::kReleasedRose, folder / "a.pth", folder / "a.ckpt");
    ADD_FAILURE() << "exported";
  } catch (const core::MismatchError& error) {
    EXPECT_EQ(error.path(), folder / "a.ckpt");
    EXPECT_NE(std::string(error.what()).find("do not fit the network its configuration describes"),
              std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(fs::exists(folder / "a.pth"));
  EXPECT_FALSE(fs::exists(folder / "a.json"));
}

}  // namespace
}  // namespace rose::model
