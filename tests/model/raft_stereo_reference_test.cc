// RAFT-Stereo in LibTorch against the official PyTorch code: the same weights (a deterministic
// pattern both fill in) and the same street-scene pair give the same disparities. The expected
// flows in data/ were made by scripts/reference/raft_stereo_reference.py from the official
// princeton-vl/RAFT-Stereo core/ with Debian's python3-torch 1.13 (see data/README.md).

#include <gtest/gtest.h>

#include <iostream>

#include "deterministic_weights.h"
#include "reference_fixture.h"
#include "rose/model/raft_stereo.h"

namespace rose::model {
namespace {

using testing::image_tensor;
using testing::kModelData;

double max_difference_to_official(const RaftStereoConfig& config, int iterations,
                                  const std::string& expected) {
  RaftStereo network(config);
  testing::fill_deterministic_weights(*network);
  network->eval();
  torch::NoGradGuard no_grad;
  const RaftStereoOutput output =
      network->forward(image_tensor(kModelData / "left.ppm"),
                       image_tensor(kModelData / "right.ppm"), iterations, true);
  const torch::Tensor reference = testing::npy_tensor(kModelData / expected);
  const torch::Tensor flow = output.flows.back()[0][0];
  EXPECT_EQ(flow.sizes(), reference.sizes());
  EXPECT_GT(reference.abs().max().item<double>(), 1.0);  // a non-trivial flow
  const double difference = (flow - reference).abs().max().item<double>();
  std::cout << expected << ": max |official - LibTorch| = " << difference << " px\n";
  return difference;
}

TEST(RaftStereoReference, DefaultConfigMatchesTheOfficialCode) {
  EXPECT_LE(max_difference_to_official({}, 8, "raft_default_8.npy"), 1e-3);
}

TEST(RaftStereoReference, OnTheFlyCorrelationMatchesTheOfficialAlt) {
  RaftStereoConfig config;
  config.correlation = CorrelationKind::kOnTheFly;
  EXPECT_LE(max_difference_to_official(config, 8, "raft_alt_8.npy"), 1e-3);
}

TEST(RaftStereoReference, SharedBackboneSlowFastTwoLevelsMatchesTheOfficialCode) {
  RaftStereoConfig config;
  config.hidden_dims = {64, 64, 64};
  config.n_gru_layers = 2;
  config.slow_fast_gru = true;
  config.shared_backbone = true;
  config.context_norm = NormKind::kBatch;
  config.corr_levels = 3;
  config.corr_radius = 3;
  // Slow-fast updates of two levels accumulate the CPU's float rounding: 6.1e-3 px on an AMD
  // EPYC with OpenBLAS against the fixture's machine (data/README.md: the official code itself
  // moves by up to 0.094 px between BLAS builds). A wrong update order is off by pixels.
  EXPECT_LE(max_difference_to_official(config, 6, "raft_variant_6.npy"), 2e-2);
}

}  // namespace
}  // namespace rose::model
