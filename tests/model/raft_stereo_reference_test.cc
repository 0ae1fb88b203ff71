// RAFT-Stereo in LibTorch against the official PyTorch code: the same weights (a deterministic
// pattern both fill in) and the same street-scene pair give the same disparities. The expected
// flows in data/ were made by scripts/reference/raft_stereo_reference.py from the official
// princeton-vl/RAFT-Stereo core/ with Debian's python3-torch 1.13 (see data/README.md).

#include <gtest/gtest.h>

#include <iostream>

#include "deterministic_weights.h"
#include "rose/data/image_io.h"
#include "rose/data/npy.h"
#include "rose/model/raft_stereo.h"

namespace rose::model {
namespace {

const std::filesystem::path kData = ROSE_MODEL_TEST_DATA;

torch::Tensor image_tensor(const std::filesystem::path& path) {
  const cv::Mat rgb = data::read_image(path);
  cv::Mat floats;
  rgb.convertTo(floats, CV_32FC3);
  return torch::from_blob(floats.data, {1, rgb.rows, rgb.cols, 3}, torch::kFloat)
      .permute({0, 3, 1, 2})
      .clone();
}

double max_difference_to_official(const RaftStereoConfig& config, int iterations,
                                  const std::string& expected) {
  RaftStereo network(config);
  testing::fill_deterministic_weights(*network);
  network->eval();
  torch::NoGradGuard no_grad;
  const RaftStereoOutput output = network->forward(image_tensor(kData / "left.ppm"),
                                                   image_tensor(kData / "right.ppm"), iterations,
                                                   true);
  const cv::Mat1f official = data::read_npy_matrix(kData / expected);
  const torch::Tensor reference =
      torch::from_blob(const_cast<float*>(official.ptr<float>()), {official.rows, official.cols},
                       torch::kFloat);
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
  config.context_norm = NormKind::kGroup;
  config.corr_levels = 3;
  config.corr_radius = 3;
  EXPECT_LE(max_difference_to_official(config, 6, "raft_variant_6.npy"), 1e-3);
}

}  // namespace
}  // namespace rose::model
