// rose:FILE and `rose-bench predict` end to end: a toolkit checkpoint, and a checkpoint in the
// released training scripts' layout as torch.save writes it (made here with python3-torch),
// scored by rose-bench on the built-in sample.

#include <gtest/gtest.h>
#include <torch/cuda.h>

#include "predictor_test_support.h"
#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"
#include "rose/eval/predictor_registry.h"
#include "rose/model/checkpoint.h"
#include "rose/model/rose_network.h"
#include "rose/model/weights_file.h"
#include "test_support.h"
#include "torch_save_with_python.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::run_command;

// A small RoSe: a 4-block ViT of width 16 with a 3x3 position grid, 2 GRU levels.
const std::map<std::string, std::string> kSmallOptions{
    {"encoder", "custom"},  {"embed_dim", "16"},  {"depth", "4"},        {"num_heads", "2"},
    {"position_grid", "3"}, {"taps", "0,1,2,3"},  {"dpt_channels", "8"}, {"features", "8"},
    {"n_gru_layers", "2"},  {"corr_levels", "2"}, {"corr_radius", "2"},  {"variant", "released"}};

model::RoseConfig small_rose_config() {
  nlohmann::json json(kSmallOptions);
  return model::rose_config_from_json(json);
}

std::string small_parameters() {
  std::string text;
  for (const auto& [key, value] : kSmallOptions) text += " --param " + key + "=" + value;
  return text;
}

fs::path write_small_rose_checkpoint(const fs::path& path) {
  torch::manual_seed(5);
  model::RoseNetwork network(small_rose_config());
  return testing::write_network_checkpoint(path, "rose", model::to_json(small_rose_config()),
                                           *network);
}

TEST(RosePredictor, PredictsEveryPixelOfAnOddSizedPair) {
  testing::TemporaryFolder folder;
  const fs::path file = write_small_rose_checkpoint(folder / "small.ckpt");
  const auto predictor =
      eval::make_predictor("rose:" + file.string(), {{{"iters", "2"}}, std::nullopt, "cpu"});
  EXPECT_EQ(predictor->id(), "rose");
  testing::expect_every_pixel_predicted(*predictor, cv::Size(70, 45));
  // A checkpoint carries its configuration; only the variant may be chosen.
  EXPECT_THROW(
      eval::make_predictor("rose:" + file.string(), {{{"n_gru_layers", "3"}}, std::nullopt, "cpu"}),
      core::UsageError);
  EXPECT_THROW(
      eval::make_predictor("rose:" + file.string(), {{{"variant", "best"}}, std::nullopt, "cpu"}),
      core::UsageError);
  EXPECT_NO_THROW(
      eval::make_predictor("rose:" + file.string(), {{{"variant", "paper"}}, std::nullopt, "cpu"}));
  // An evaluation's padding (the released one pads to 64) is a multiple of the stride, 32.
  const auto padded = eval::make_predictor("rose:" + file.string(),
                                           {{{"iters", "2"}, {"pad", "64"}}, std::nullopt, "cpu"});
  testing::expect_every_pixel_predicted(*padded, cv::Size(70, 45));
  EXPECT_NE(padded->version().find("pad:64"), std::string::npos) << padded->version();
  EXPECT_EQ(predictor->version().find("pad:"), std::string::npos);
  EXPECT_THROW(
      eval::make_predictor("rose:" + file.string(), {{{"pad", "48"}}, std::nullopt, "cpu"}),
      core::UsageError);
  // A CUDA request where the build or the machine has none names which.
  if (!torch::cuda::is_available()) {
    try {
      eval::make_predictor("rose:" + file.string(), {{}, std::nullopt, "cuda"});
      ADD_FAILURE() << "a CUDA request ran on the CPU";
    } catch (const core::UsageError& error) {
      EXPECT_NE(std::string(error.what()).find("rose: device cuda: this"), std::string::npos)
          << error.what();
    }
  }
}

TEST(RosePredictor, PredictCommandWritesTheMapAndItsPicture) {
  testing::TemporaryFolder folder;
  const std::string bench = ROSE_BENCH_EXECUTABLE;
  const fs::path file = write_small_rose_checkpoint(folder / "small.ckpt");
  data::write_image(folder / "l.png", testing::make_rgb_image(83, 50, 1));
  data::write_image(folder / "r.png", testing::make_rgb_image(83, 50, 2));
  const std::string pair =
      " --left " + (folder / "l.png").string() + " --right " + (folder / "r.png").string();
  auto result = run_command(bench + " predict --predictor rose:" + file.string() + pair +
                            " --out " + (folder / "d.pfm").string() + " --color " +
                            (folder / "d.png").string() + " --param iters=2 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["width"], 83);
  EXPECT_EQ(json["density"], 1.0);
  EXPECT_GT(json["peak_memory_bytes"].get<double>(), 0);
  EXPECT_EQ(data::read_disparity(folder / "d.pfm").size(), cv::Size(83, 50));
  EXPECT_EQ(data::read_image(folder / "d.png").size(), cv::Size(83, 50));
  // The same from the SGBM baseline, as a 16-bit PNG.
  result = run_command(bench + " predict --predictor sgbm" + pair + " --out " +
                       (folder / "s.png").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("83x50 disparity from sgbm"), std::string::npos) << result.out;
  // Bad input: a pair of two sizes, an output format that is none.
  data::write_image(folder / "small.png", testing::make_rgb_image(40, 50, 2));
  result = run_command(bench + " predict --predictor sgbm --left " + (folder / "l.png").string() +
                       " --right " + (folder / "small.png").string() + " --out " +
                       (folder / "x.pfm").string());
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("small.png"), std::string::npos) << result.err;
  // An output that is an input: refused before anything is written, the image untouched.
  const auto before = testing::read_bytes(folder / "l.png");
  result = run_command(bench + " predict --predictor sgbm" + pair + " --out " +
                       (folder / "d.pfm").string() + " --color " + (folder / "l.png").string());
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(testing::read_bytes(folder / "l.png"), before);
  result = run_command(bench + " predict --predictor sgbm" + pair + " --out " +
                       (folder / "x.txt").string());
  EXPECT_EQ(result.exit_code, 2) << result.err;
}

TEST(RosePredictor, ReleasedLayoutScoresAsTheCheckpointDoesAndMismatchesExitFour) {
  if (!testing::python_torch_available())
    GTEST_SKIP() << "python3-torch is not installed: this test did not run";
  testing::TemporaryFolder folder;
  const std::string bench = ROSE_BENCH_EXECUTABLE;
  const std::string db = testing::index_sample_catalog(folder.path());
  const fs::path checkpoint = write_small_rose_checkpoint(folder / "small.ckpt");
  auto result = run_command(bench + " run --quiet --db " + db + " --name ckpt --predictor rose:" +
                            checkpoint.string() + " --param iters=2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("scored 2 pairs"), std::string::npos) << result.out;

  // The released scripts save {"model": state_dict, "optimizer", "step", "epoch"}; their
  // backbone carries the Depth Anything decoder RoSe never runs.
  model::StateDict released = model::read_weights_file(checkpoint).weights;
  released["backbone.model.depth_head.scratch.refinenet1.out_conv.weight"] =
      torch::zeros({8, 8, 1, 1});
  released["backbone.model.depth_head.scratch.output_conv1.bias"] = torch::zeros({4});
  testing::torch_save_with_python(released, folder / "released.pth", "", true);
  result = run_command(bench + " run --quiet --db " + db +
                       " --name released --predictor rose:" + (folder / "released.pth").string() +
                       " --param iters=2" + small_parameters());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("released checkpoint"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("2 Depth Anything decoder weights"), std::string::npos) << result.err;
  EXPECT_NEAR(testing::total_absolute_error(db, "released"),
              testing::total_absolute_error(db, "ckpt"),
              1e-6 * testing::total_absolute_error(db, "ckpt"));

  // Read as the full-size network: every mismatch named, exit 4, nothing written.
  result = run_command(bench + " predict --predictor rose:" + (folder / "released.pth").string() +
                       " --left " + (folder / "s/training/image_2/000000_10.png").string() +
                       " --right " + (folder / "s/training/image_3/000000_10.png").string() +
                       " --out " + (folder / "d.pfm").string());
  EXPECT_EQ(result.exit_code, 4) << result.err;
  EXPECT_NE(result.err.find("released.pth"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("backbone.model.pretrained.blocks.11.attn.qkv.weight"),
            std::string::npos);  // missing: the small file has 4 blocks
  EXPECT_NE(result.err.find("backbone.model.pretrained.pos_embed"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder / "d.pfm"));
}

}  // namespace
}  // namespace rose
