// The RoSe network in LibTorch against the released RoSe code (cocowy1/RoSe-..., models/
// robust_raft.py with its Depth Anything V2 backbone): the same weights (the deterministic pattern
// both fill in) and the same street-scene pair give the same disparities. The expected outputs in
// data/ were made by scripts/reference/rose_reference.py with Debian's python3-torch 1.13 (see
// data/README.md).

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "deterministic_weights.h"
#include "reference_fixture.h"
#include "rose/model/foundation_model.h"
#include "rose/model/rose_network.h"

namespace rose::model {
namespace {

using testing::image_tensor;
using testing::kModelData;

// The reduced network of the fixture: a 4-block ViT (dim 32, 2 heads, 4x4 position grid), DPT
// channels 8/16/24/32 to 16 features, 2 GRU levels, 2 correlation levels of radius 2.
RoseConfig tiny_config(RoseVariant variant, NormKind context_norm) {
  RoseConfig config;
  config.vfm = foundation_model_config_from_json({{"encoder", "custom"},
                                                  {"embed_dim", 32},
                                                  {"depth", 4},
                                                  {"num_heads", 2},
                                                  {"position_grid", 4},
                                                  {"taps", {0, 1, 2, 3}},
                                                  {"dpt_channels", {8, 16, 24, 32}},
                                                  {"features", 16}});
  config.raft.n_gru_layers = 2;
  config.raft.corr_levels = 2;
  config.raft.corr_radius = 2;
  config.raft.context_norm = context_norm;
  config.variant = variant;
  return config;
}

struct Prediction {
  torch::Tensor disparity;    // [H, W]
  torch::Tensor vfm_quarter;  // left view's 1/4 foundation features [C, H/4, W/4]
};

Prediction predict(const RoseConfig& config, int iterations) {
  RoseNetwork network(config);
  testing::fill_deterministic_weights(*network);
  network->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor left = imagenet_normalized(image_tensor(kModelData / "left.ppm"));
  const torch::Tensor right = imagenet_normalized(image_tensor(kModelData / "right.ppm"));
  const RoseOutput output = network->forward(left, right, iterations, true);
  Prediction prediction;
  prediction.disparity = output.disparity()[0][0];
  prediction.vfm_quarter = network->backbone()->forward(left)[0][0];
  return prediction;
}

double max_difference(const torch::Tensor& mine, const std::string& expected) {
  const torch::Tensor reference = testing::npy_tensor(kModelData / expected);
  EXPECT_EQ(mine.sizes(), reference.sizes()) << expected;
  if (mine.sizes() != reference.sizes()) return 1e9;
  EXPECT_GT(reference.abs().max().item<double>(), 1e-3) << expected;  // not all zero
  const double difference = (mine - reference).abs().max().item<double>();
  std::cout << expected << ": max |released - LibTorch| = " << difference << "\n";
  return difference;
}

TEST(RoseNetworkReference, TinyReleasedVariantMatchesTheReleasedCode) {
  const Prediction prediction =
      predict(tiny_config(RoseVariant::kReleased, NormKind::kInstance), 3);
  EXPECT_LE(max_difference(prediction.disparity, "rose_tiny_released_3.npy"), 1e-3);
}

TEST(RoseNetworkReference, TinyPaperVariantMatchesTheReleasedCodeWithItsAmplitudeFilter) {
  const Prediction prediction = predict(tiny_config(RoseVariant::kPaper, NormKind::kBatch), 3);
  // The FFT amplitude filter's float rounding depends on the CPU's kernels: 1.005e-3 px on an
  // AMD EPYC with OpenBLAS against the fixture's machine. A wrong module is off by far more.
  EXPECT_LE(max_difference(prediction.disparity, "rose_tiny_paper_3.npy"), 5e-3);
}

TEST(RoseNetworkReference, FullSizeReleasedNetworkMatchesTheReleasedCode) {
  RoseConfig config;  // ViT-B, hidden 128 x 3, 4 levels of radius 4
  config.variant = RoseVariant::kReleased;
  config.raft.context_norm = NormKind::kBatch;
  const Prediction prediction = predict(config, 4);
  EXPECT_LE(max_difference(prediction.vfm_quarter, "rose_vitb_released_vfm_quarter.npy"), 1e-4);
  EXPECT_LE(max_difference(prediction.disparity, "rose_vitb_released_4.npy"), 1e-3);
}

// Every entry of a checkpoint the released scripts save (batch-norm context encoder, AFEM, ViT-B)
// is a parameter or buffer of the same shape here, but the Depth Anything decoder parts RoSe
// never runs; and the network has nothing the checkpoint lacks.
TEST(RoseNetworkReference, ReleasedStateDictLayoutLoadsByName) {
  std::ifstream keys(kModelData / "rose_released_keys.txt");
  StateDict released;
  for (std::string line; std::getline(keys, line);) {
    const auto tab = line.find('\t');
    std::vector<int64_t> shape;
    std::stringstream dims(line.substr(tab + 1));
    for (std::string dim; std::getline(dims, dim, ',');) shape.push_back(std::stoll(dim));
    released[line.substr(0, tab)] = torch::zeros(shape);
  }
  ASSERT_EQ(released.size(), 602u);
  std::size_t left_out = 0;
  const StateDict used =
      without_unused_dpt_weights(released, "backbone.model.depth_head.", &left_out);
  EXPECT_EQ(left_out, 46u);
  const RoseConfig config = rose_config_of_weights(used, RoseConfig{});
  EXPECT_EQ(config.raft.context_norm, NormKind::kBatch);
  EXPECT_TRUE(config.enhancement);
  EXPECT_EQ(config.vfm.encoder, "vitb");
  RoseNetwork network(config);
  const StateDictMismatch mismatch = compare_state_dict(*network, used);
  EXPECT_TRUE(mismatch.empty()) << mismatch.describe();
}

}  // namespace
}  // namespace rose::model
