// raft-stereo:FILE end to end: a toolkit checkpoint and a PyTorch file as torch.save writes it
// (made here with python3-torch when it is installed), scored by rose-bench on the built-in sample.

#include <gtest/gtest.h>

#include "predictor_test_support.h"
#include "rose/core/error.h"
#include "rose/eval/predictor_registry.h"
#include "rose/model/checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/weights_file.h"
#include "test_support.h"
#include "torch_save_with_python.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::run_command;

model::RaftStereoConfig small_raft_config() {
  model::RaftStereoConfig config;
  config.hidden_dims = {32, 32, 32};
  config.corr_levels = 2;
  config.corr_radius = 2;
  return config;
}

fs::path write_small_raft_checkpoint(const fs::path& path) {
  torch::manual_seed(3);
  model::RaftStereo network(small_raft_config());
  return testing::write_network_checkpoint(path, "raft-stereo", model::to_json(small_raft_config()),
                                           *network);
}

TEST(RaftStereoPredictor, PredictsEveryPixelOfAnOddSizedPair) {
  testing::TemporaryFolder folder;
  const fs::path file = write_small_raft_checkpoint(folder / "small.ckpt");
  const auto predictor =
      eval::make_predictor("raft-stereo:" + file.string(), {{{"iters", "2"}}, std::nullopt, "cpu"});
  EXPECT_EQ(predictor->id(), "raft-stereo");
  testing::expect_every_pixel_predicted(*predictor, cv::Size(70, 45));
  // Network options are for .pth files; a checkpoint carries its own.
  EXPECT_THROW(eval::make_predictor("raft-stereo:" + file.string(),
                                    {{{"n_gru_layers", "2"}}, std::nullopt, "cpu"}),
               core::UsageError);
  EXPECT_THROW(eval::make_predictor("raft-stereo:" + file.string(),
                                    {{{"iterations", "2"}}, std::nullopt, "cpu"}),
               core::UsageError);
}

TEST(RaftStereoPredictor, RoseBenchScoresTheSampleWithACheckpointAndATorchFile) {
  testing::TemporaryFolder folder;
  const std::string bench = ROSE_BENCH_EXECUTABLE;
  const std::string db = testing::index_sample_catalog(folder.path());
  const fs::path checkpoint = write_small_raft_checkpoint(folder / "small.ckpt");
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
  result = run_command(bench + " run --quiet --db " + db +
                       " --name pth --predictor raft-stereo:" + (folder / "small.pth").string() +
                       " --param iters=2 --param hidden_dims=32 --param corr_levels=2"
                       " --param corr_radius=2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Both files hold the same weights: the same error counts, pair by pair.
  EXPECT_NEAR(testing::total_absolute_error(db, "pth"), testing::total_absolute_error(db, "ckpt"),
              1e-6 * testing::total_absolute_error(db, "ckpt"));
  // A file made for another configuration: every mismatch named, nothing scored.
  result = run_command(bench + " run --quiet --db " + db +
                       " --name wrong --predictor raft-stereo:" + (folder / "small.pth").string() +
                       " --param iters=2");
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("keys with another shape"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace rose
