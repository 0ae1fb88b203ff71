// RAFT-Stereo in LibTorch: shapes, names and the numerical pieces, each against a direct formula.

#include "rose/model/raft_stereo.h"

#include <gtest/gtest.h>

#include "rose/model/correlation.h"
#include "rose/model/state_dict.h"

namespace rose::model {
namespace {

RaftStereoConfig small_config() {
  RaftStereoConfig config;
  config.hidden_dims = {32, 32, 32};
  config.corr_levels = 2;
  config.corr_radius = 2;
  return config;
}

TEST(RaftStereo, OfficialNamesAndShapes) {
  RaftStereo network;  // the official defaults
  const StateDict weights = state_dict_of(*network);
  for (const char* name :
       {"cnet.conv1.weight", "cnet.norm1.running_mean", "cnet.layer2.0.downsample.0.weight",
        "cnet.layer2.0.norm3.weight", "cnet.layer2.0.downsample.1.weight",
        "cnet.outputs08.1.0.conv1.weight", "cnet.outputs08.1.1.weight", "cnet.outputs32.0.bias",
        "fnet.layer3.1.conv2.weight", "fnet.conv2.weight", "context_zqr_convs.2.weight",
        "update_block.encoder.convc1.weight", "update_block.gru08.convz.weight",
        "update_block.gru32.convq.bias", "update_block.flow_head.conv2.weight",
        "update_block.mask.0.weight", "update_block.mask.2.bias"})
    EXPECT_TRUE(weights.count(name)) << name;
  EXPECT_EQ(weights.at("update_block.encoder.convc1.weight").sizes(),
            torch::IntArrayRef({64, 4 * 9, 1, 1}));
  EXPECT_EQ(weights.at("update_block.gru08.convz.weight").sizes(),
            torch::IntArrayRef({128, 128 + 128 + 128, 3, 3}));
  EXPECT_EQ(weights.at("update_block.mask.2.weight").sizes(), torch::IntArrayRef({144, 256, 1, 1}));
  EXPECT_FALSE(weights.count("fnet.norm1.running_mean"));  // instance norm: no statistics
}

TEST(RaftStereo, ForwardShapesAtAnOddPaddedSize) {
  torch::manual_seed(0);
  RaftStereo network(small_config());
  network->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor left = torch::rand({1, 3, 64, 96}) * 255;
  const torch::Tensor right = torch::rand({1, 3, 64, 96}) * 255;
  const RaftStereoOutput test = network->forward(left, right, 3, true);
  ASSERT_EQ(test.flows.size(), 1u);
  EXPECT_EQ(test.flows[0].sizes(), torch::IntArrayRef({1, 1, 64, 96}));
  EXPECT_EQ(test.low_resolution_flow.sizes(), torch::IntArrayRef({1, 2, 16, 24}));
  EXPECT_EQ(test.low_resolution_flow.select(1, 1).abs().max().item<float>(), 0.0f);
  const RaftStereoOutput train = network->forward(left, right, 3, false);
  ASSERT_EQ(train.flows.size(), 3u);
  EXPECT_TRUE(torch::allclose(train.flows.back(), test.flows[0]));
}

TEST(RaftStereo, VariantsBuildAndRun) {
  torch::NoGradGuard no_grad;
  for (const int levels : {1, 2, 3}) {
    for (const bool slow_fast : {false, true}) {
      RaftStereoConfig config = small_config();
      config.n_gru_layers = levels;
      config.slow_fast_gru = slow_fast;
      config.shared_backbone = levels == 2;
      RaftStereo network(config);
      network->eval();
      const auto output = network->forward(torch::rand({2, 3, 64, 64}) * 255,
                                           torch::rand({2, 3, 64, 64}) * 255, 2, true);
      EXPECT_EQ(output.disparity().sizes(), torch::IntArrayRef({2, 1, 64, 64}));
    }
  }
  RaftStereoConfig realtime = small_config();  // the official realtime model's options
  realtime.n_downsample = 3;
  realtime.n_gru_layers = 2;
  realtime.shared_backbone = true;
  realtime.slow_fast_gru = true;
  RaftStereo fast(realtime);
  fast->eval();
  const auto output =
      fast->forward(torch::rand({1, 3, 64, 96}) * 255, torch::rand({1, 3, 64, 96}) * 255, 2, true);
  EXPECT_EQ(output.disparity().sizes(), torch::IntArrayRef({1, 1, 64, 96}));
  EXPECT_EQ(output.low_resolution_flow.sizes(), torch::IntArrayRef({1, 2, 8, 12}));
  RaftStereoConfig bad = small_config();
  bad.n_gru_layers = 4;
  EXPECT_THROW(RaftStereo{bad}, std::invalid_argument);
}

// The released RoSe training forward softens the upsampling mask: at temperature 1 the mask's
// softmax as before, at a very high one every fine pixel the plain mean of its coarse 3x3
// neighbourhood (zeros outside).
TEST(ConvexUpsampling, TemperatureSoftensTheMaskTowardsTheNeighbourhoodMean) {
  torch::manual_seed(2);
  const torch::Tensor flow = torch::rand({1, 1, 3, 4});
  const torch::Tensor mask = torch::randn({1, 9 * 16, 3, 4}) * 3;
  EXPECT_TRUE(torch::equal(model::convex_upsample(flow, mask, 4, 1.0),
                           model::convex_upsample(flow, mask, 4)));
  const torch::Tensor soft = model::convex_upsample(flow, mask, 4, 1e9);
  namespace F = torch::nn::functional;
  const torch::Tensor mean = F::avg_pool2d(F::pad(4 * flow, F::PadFuncOptions({1, 1, 1, 1})),
                                           F::AvgPool2dFuncOptions(3).stride(1));
  const torch::Tensor expected = mean.repeat_interleave(4, 2).repeat_interleave(4, 3);
  EXPECT_TRUE(torch::allclose(soft, expected, 1e-5, 1e-5));
}

TEST(Correlation, LookupIsTheInterpolatedDotProductOverSqrtChannels) {
  torch::manual_seed(1);
  const torch::Tensor left = torch::randn({1, 8, 3, 10});
  const torch::Tensor right = torch::randn({1, 8, 3, 10});
  AllPairsCorrelation all(left, right, 2, 1);
  OnTheFlyCorrelation fly(left, right, 2, 1);
  torch::Tensor coords = torch::zeros({1, 2, 3, 10});
  coords.select(1, 0).fill_(4.25);
  for (int y = 0; y < 3; ++y) coords[0][1][y].fill_(y);
  const torch::Tensor a = all.lookup(coords);
  const torch::Tensor b = fly.lookup(coords);
  ASSERT_EQ(a.sizes(), torch::IntArrayRef({1, 6, 3, 10}));
  EXPECT_TRUE(torch::allclose(a, b, 1e-5, 1e-5));
  // Level 0, offset 0 at x = 4.25 of pixel (row 1, column 7): 0.75 <f, g(4)> + 0.25 <f, g(5)>.
  const auto dot = [&](int x) {
    return (left[0].select(1, 1).select(1, 7) * right[0].select(1, 1).select(1, x))
        .sum()
        .item<double>();
  };
  EXPECT_NEAR(a[0][1][1][7].item<double>(), (0.75 * dot(4) + 0.25 * dot(5)) / std::sqrt(8.0), 1e-5);
  // Level 1 averages pairs of columns: position 4.25 / 2 = 2.125 between pooled columns 2 and 3.
  const auto pooled = [&](int x) { return 0.5 * (dot(2 * x) + dot(2 * x + 1)); };
  EXPECT_NEAR(a[0][4][1][7].item<double>(),
              (0.875 * pooled(2) + 0.125 * pooled(3)) / std::sqrt(8.0), 1e-5);
  // Outside the row: zero.
  coords.select(1, 0).fill_(-5.0);
  EXPECT_EQ(all.lookup(coords).slice(1, 0, 3).abs().max().item<float>(), 0.0f);
}

TEST(StateDict, RoundTripAndEveryMismatchNamed) {
  torch::manual_seed(2);
  RaftStereo a(small_config());
  RaftStereo b(small_config());
  StateDict weights = state_dict_of(*a);
  StateDict prefixed;
  for (const auto& [name, tensor] : weights) prefixed["module." + name] = tensor.clone();
  load_state_dict(*b, strip_common_prefix(prefixed, "module."), "a.pth");
  for (const auto& [name, tensor] : state_dict_of(*b))
    EXPECT_TRUE(torch::equal(tensor, weights.at(name))) << name;

  weights.erase("fnet.conv2.weight");
  weights["fnet.extra.weight"] = torch::zeros({1});
  weights["update_block.mask.2.bias"] = torch::zeros({3});
  try {
    load_state_dict(*b, weights, "bad.pth");
    ADD_FAILURE() << "a mismatched file loaded";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("bad.pth"), std::string::npos);
    EXPECT_NE(message.find("fnet.conv2.weight"), std::string::npos) << message;
    EXPECT_NE(message.find("fnet.extra.weight"), std::string::npos) << message;
    EXPECT_NE(message.find("update_block.mask.2.bias: file [3]"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace rose::model
