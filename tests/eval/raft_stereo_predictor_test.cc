// raft-stereo:FILE end to end: a toolkit checkpoint and a PyTorch file as torch.save writes it
// (made here with python3-torch when it is installed), scored by rose-bench on the built-in sample.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include "rose/data/error.h"
#include "rose/eval/predictor.h"
#include "rose/model/checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/weights_file.h"
#include "test_support.h"
#include "torch_save_with_python.h"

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
  if (!testing::python_torch_available())
    GTEST_SKIP() << "python3-torch is not installed: the .pth half of this test did not run";
  testing::torch_save_with_python(model::read_weights_file(checkpoint).weights,
                                  folder / "small.pth", "module.");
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
