// raft-stereo:FILE end to end: a toolkit checkpoint and a PyTorch file as torch.save writes it
// (made here with python3-torch when it is installed), scored by rose-bench on the built-in sample.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rose/data/error.h"
#include "rose/eval/predictor.h"
#include "rose/model/checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/weights_file.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::run_command;

model::RaftStereoConfig small_config() {
  model::RaftStereoConfig config;
  config.hidden_dims = {32, 32, 32};
  config.corr_levels = 2;
  config.corr_radius = 2;
  return config;
}

fs::path write_small_checkpoint(const fs::path& path) {
  torch::manual_seed(3);
  model::RaftStereo network(small_config());
  model::Checkpoint checkpoint;
  checkpoint.network = "raft-stereo";
  checkpoint.config = model::to_json(small_config());
  checkpoint.weights = model::state_dict_of(*network);
  model::save_checkpoint(path, checkpoint);
  return path;
}

TEST(RaftStereoPredictor, PredictsEveryPixelOfAnOddSizedPair) {
  testing::TemporaryFolder folder;
  const fs::path file = write_small_checkpoint(folder / "small.ckpt");
  const auto predictor = eval::make_predictor("raft-stereo:" + file.string(),
                                              {{{"iters", "2"}}, std::nullopt, "cpu"});
  EXPECT_EQ(predictor->id(), "raft-stereo");
  eval::PredictionInput input;
  input.left = testing::make_rgb_image(70, 45, 1);
  input.right = testing::make_rgb_image(70, 45, 2);
  input.size = input.left.size();
  const eval::Prediction prediction = predictor->predict(input);
  EXPECT_EQ(prediction.disparity.size(), cv::Size(70, 45));
  EXPECT_EQ(cv::countNonZero(prediction.disparity == prediction.disparity), 70 * 45);  // no NaN
  // Network options are for .pth files; a checkpoint carries its own.
  EXPECT_THROW(eval::make_predictor("raft-stereo:" + file.string(),
                                    {{{"n_gru_layers", "2"}}, std::nullopt, "cpu"}),
               data::UsageError);
  EXPECT_THROW(eval::make_predictor("raft-stereo:" + file.string(),
                                    {{{"iterations", "2"}}, std::nullopt, "cpu"}),
               data::UsageError);
}

TEST(RaftStereoPredictor, RoseBenchScoresTheSampleWithACheckpointAndATorchFile) {
  testing::TemporaryFolder folder;
  const std::string synth = ROSE_SYNTH_EXECUTABLE, bench = ROSE_BENCH_EXECUTABLE;
  const std::string db = (folder / "c.db").string();
  ASSERT_EQ(run_command(synth + " sample --out " + (folder / "s").string() +
                        " --frames 2 --size 96x64").exit_code, 0);
  ASSERT_EQ(run_command(synth + " index --quiet --db " + db + " --dataset kitti2015 --root " +
                        (folder / "s").string()).exit_code, 0);
  const fs::path checkpoint = write_small_checkpoint(folder / "small.ckpt");
  auto result = run_command(bench + " run --quiet --db " + db + " --name ckpt --predictor " +
                            "raft-stereo:" + checkpoint.string() + " --param iters=2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("scored 2 pairs"), std::string::npos) << result.out;

  // The same weights as torch.save writes them, with DataParallel's prefix, when python3-torch is
  // here to write them (scripts/setup installs it).
  if (run_command("/usr/bin/python3 -c 'import torch'").exit_code != 0)
    GTEST_SKIP() << "python3-torch is not installed: the .pth half of this test did not run";
  {
    model::RaftStereo network(small_config());
    model::load_state_dict(*network, model::read_weights_file(checkpoint).weights, "ckpt");
    // Tensors to a raw file plus a manifest the script reads: names, shapes, offsets.
    std::ofstream manifest(folder / "tensors.txt");
    std::ofstream raw(folder / "tensors.bin", std::ios::binary);
    for (const auto& [name, tensor] : model::state_dict_of(*network)) {
      const torch::Tensor values = tensor.to(torch::kFloat).contiguous();
      manifest << name << ' ' << (tensor.scalar_type() == torch::kLong ? "long" : "float");
      for (const auto extent : tensor.sizes()) manifest << ' ' << extent;
      manifest << '\n';
      raw.write(static_cast<const char*>(values.data_ptr()),
                static_cast<std::streamsize>(values.numel() * sizeof(float)));
    }
  }
  const std::string script =
      "import collections, numpy as np, torch, sys\n"
      "folder = sys.argv[1]\n"
      "raw = np.fromfile(folder + '/tensors.bin', dtype=np.float32)\n"
      "state, at = collections.OrderedDict(), 0\n"
      "for line in open(folder + '/tensors.txt'):\n"
      "    name, kind, *shape = line.split()\n"
      "    shape = [int(s) for s in shape]\n"
      "    n = int(np.prod(shape)) if shape else 1\n"
      "    t = torch.from_numpy(raw[at:at + n].copy()).view(shape)\n"
      "    state['module.' + name] = t.long() if kind == 'long' else t\n"
      "    at += n\n"
      "torch.save(state, folder + '/small.pth')\n";
  testing::write_text(folder / "save.py", script);
  result = run_command("/usr/bin/python3 " + (folder / "save.py").string() + " " +
                       folder.path().string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = run_command(bench + " run --quiet --db " + db + " --name pth --predictor raft-stereo:" +
                       (folder / "small.pth").string() +
                       " --param iters=2 --param hidden_dims=32 --param corr_levels=2"
                       " --param corr_radius=2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Both files hold the same weights: the same error counts, pair by pair.
  SQLite::Database database(db, SQLite::OPEN_READONLY);
  const auto error_sum = [&](const std::string& name) {
    SQLite::Statement query(database,
                            "SELECT sum(c.abs_error_sum), count(*) FROM benchmark_counts c "
                            "JOIN benchmark_items i ON i.id = c.item_id "
                            "JOIN benchmarks b ON b.id = i.benchmark_id WHERE b.name = ?");
    query.bind(1, name);
    query.executeStep();
    EXPECT_GT(query.getColumn(1).getInt(), 0);
    return query.getColumn(0).getDouble();
  };
  EXPECT_NEAR(error_sum("pth"), error_sum("ckpt"), 1e-6 * error_sum("ckpt"));
  // A file made for another configuration: every mismatch named, nothing scored.
  result = run_command(bench + " run --quiet --db " + db + " --name wrong --predictor raft-stereo:" +
                       (folder / "small.pth").string() + " --param iters=2");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("keys with another shape"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace rose
