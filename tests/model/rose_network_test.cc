// The RoSe network's pieces against direct formulas, its configuration checks and its weights.

#include "rose/model/rose_network.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rose/core/error.h"
#include "rose/model/fourier_amplitude_filter.h"
#include "rose/model/selective_kernel_conv.h"
#include "rose/model/state_dict.h"
#include "rose/model/vision_transformer.h"
#include "test_support.h"
#include "torch_save_with_python.h"

namespace rose::model {
namespace {

RoseConfig tiny_config() {
  RoseConfig config;
  config.vfm = foundation_model_config_from_json({{"encoder", "custom"},
                                                  {"embed_dim", 16},
                                                  {"depth", 4},
                                                  {"num_heads", 2},
                                                  {"position_grid", 3},
                                                  {"taps", {0, 1, 2, 3}},
                                                  {"dpt_channels", 8},
                                                  {"features", 8}});
  config.raft.n_gru_layers = 2;
  config.raft.corr_levels = 2;
  config.raft.corr_radius = 2;
  return config;
}

// PyTorch's bicubic resampling (cubic convolution, A = -0.75, edges clamped, half-pixel centres)
// when a scale factor s is given: source = (destination + 0.5) / s - 0.5.
double cubic_weight(double distance) {
  constexpr double a = -0.75;
  const double x = std::abs(distance);
  if (x <= 1) return ((a + 2) * x - (a + 3)) * x * x + 1;
  if (x < 2) return ((a * x - 5 * a) * x + 8 * a) * x - 4 * a;
  return 0;
}

double bicubic_at(const torch::Tensor& grid, double y, double x) {
  const int64_t size = grid.size(0);
  const auto clamp = [&](int64_t i) {
    return std::min<int64_t>(std::max<int64_t>(i, 0), size - 1);
  };
  const int64_t y0 = static_cast<int64_t>(std::floor(y)), x0 = static_cast<int64_t>(std::floor(x));
  double value = 0;
  for (int64_t dy = -1; dy <= 2; ++dy)
    for (int64_t dx = -1; dx <= 2; ++dx)
      value += cubic_weight(y - static_cast<double>(y0 + dy)) *
               cubic_weight(x - static_cast<double>(x0 + dx)) *
               grid[clamp(y0 + dy)][clamp(x0 + dx)].item<double>();
  return value;
}

TEST(VisionTransformer, PositionEmbeddingIsResizedByTheOfficialScaleFactors) {
  FoundationModelConfig config = tiny_config().vfm;
  config.position_grid = 4;
  VisionTransformer vit(config);
  torch::NoGradGuard no_grad;
  vit->named_parameters()["pos_embed"].copy_(torch::randn({1, 17, 16}));
  const torch::Tensor table = vit->named_parameters()["pos_embed"];
  const int64_t rows = 3, cols = 7;
  const torch::Tensor resized = vit->position_embedding(rows, cols);
  ASSERT_EQ(resized.sizes(), torch::IntArrayRef({1, 1 + rows * cols, 16}));
  EXPECT_TRUE(torch::equal(resized[0][0], table[0][0]));  // the class token's entry is kept
  double worst = 0;
  for (int64_t channel : {0, 5, 15}) {
    const torch::Tensor grid = table[0].slice(0, 1).select(1, channel).reshape({4, 4});
    for (int64_t y = 0; y < rows; ++y)
      for (int64_t x = 0; x < cols; ++x) {
        const double source_y = (static_cast<double>(y) + 0.5) * 4.0 / (rows + 0.1) - 0.5;
        const double source_x = (static_cast<double>(x) + 0.5) * 4.0 / (cols + 0.1) - 0.5;
        const double expected = bicubic_at(grid, source_y, source_x);
        worst = std::max(worst,
                         std::abs(resized[0][1 + y * cols + x][channel].item<double>() - expected));
      }
  }
  EXPECT_LT(worst, 1e-5);
  // The grid's own size needs no resize.
  EXPECT_TRUE(torch::equal(vit->position_embedding(4, 4), table));
}

TEST(FourierAmplitudeFilter, AnIdentityAmplitudeFilterReturnsItsInput) {
  FourierAmplitudeFilter paper(6, true);
  torch::NoGradGuard no_grad;
  paper->named_parameters()["conv_layer.weight"].copy_(torch::eye(6).view({6, 6, 1, 1}));
  const torch::Tensor x = torch::randn({2, 6, 8, 12});
  EXPECT_LT((paper->forward(x) - x).abs().max().item<double>(), 1e-5);
  // Scaling the amplitude scales the features: the phase is kept.
  paper->named_parameters()["conv_layer.weight"].copy_(2 * torch::eye(6).view({6, 6, 1, 1}));
  EXPECT_LT((paper->forward(x) - 2 * x).abs().max().item<double>(), 1e-4);
  FourierAmplitudeFilter released(6, false);
  EXPECT_TRUE(torch::equal(released->forward(x), x));
}

TEST(SelectiveKernelConv, BranchWeightsSumToOneAndKeepTheShape) {
  BranchSelector selector(4, 2);
  torch::NoGradGuard no_grad;
  const auto [first, second] = selector->forward(torch::randn({2, 4, 8, 16}));
  ASSERT_EQ(first.sizes(), torch::IntArrayRef({2, 4, 8, 16}));
  EXPECT_LT((first + second - 1).abs().max().item<double>(), 1e-6);
  // Constant over each of the 4x4 cells.
  EXPECT_TRUE(torch::equal(first.slice(2, 0, 1).slice(3, 0, 1).expand({2, 4, 2, 4}),
                           first.slice(2, 0, 2).slice(3, 0, 4)));
}

TEST(RoseNetwork, ReleasedNamesAndShapes) {
  RoseNetwork network;  // the paper's configuration: ViT-B, AFEM
  const StateDict weights = state_dict_of(*network);
  for (const char* name :
       {"backbone.model.pretrained.pos_embed", "backbone.model.pretrained.blocks.11.ls2.gamma",
        "backbone.model.depth_head.resize_layers.3.weight",
        "backbone.model.depth_head.scratch.layer4_rn.weight", "cnet.vfm_04.0.weight",
        "cnet.outputs16.1.weight", "fnet.final_output.3.bias", "fnet.layer_2.0.downsample.0.weight",
        "enhance_block.dnc_block_combined.SEMBlock.maxpool_conv.0.selector.att_conv2.bias",
        "enhance_block.dnc_block_combined.channel_attention.excitation.2.weight",
        "enhance_block.fgm_block.conv_layer.weight", "enhance_block.conv_layer.3.weight",
        "update_block.mask.2.weight", "context_zqr_convs.2.bias"})
    EXPECT_TRUE(weights.count(name)) << name;
  EXPECT_EQ(weights.at("backbone.model.pretrained.pos_embed").sizes(),
            torch::IntArrayRef({1, 1370, 768}));
  EXPECT_EQ(weights.at("cnet.vfm_08.0.weight").sizes(), torch::IntArrayRef({128, 256, 3, 3}));
  EXPECT_EQ(weights.at("fnet.final_output.0.weight").sizes(), torch::IntArrayRef({256, 256, 3, 3}));
  for (const auto& parameter : network->backbone()->parameters())
    EXPECT_FALSE(parameter.requires_grad());
}

TEST(RoseNetwork, ShapesAndGradientsOfASmallNetwork) {
  RoseNetwork network(tiny_config());
  const torch::Tensor left = torch::randn({2, 3, 64, 96});
  const torch::Tensor right = torch::randn({2, 3, 64, 96});
  const RoseOutput train = network->forward(left, right, 3, false);
  ASSERT_EQ(train.flows.size(), 3u);
  EXPECT_EQ(train.flows.back().sizes(), torch::IntArrayRef({2, 1, 64, 96}));
  EXPECT_EQ(train.left_features.sizes(), torch::IntArrayRef({2, 256, 16, 24}));
  train.flows.back().abs().mean().backward();
  const auto parameters = network->named_parameters();
  EXPECT_TRUE(parameters["cnet.vfm_04.0.weight"].grad().defined());
  EXPECT_TRUE(parameters["enhance_block.conv_layer.3.weight"].grad().defined());
  EXPECT_FALSE(parameters["backbone.model.pretrained.cls_token"].grad().defined());
  const RoseOutput test = network->forward(left, right, 3, true, false);
  EXPECT_EQ(test.flows.size(), 1u);
  // Sizes the network cannot take are a clear error, not a shape failure inside.
  EXPECT_THROW(network->forward(torch::randn({1, 3, 60, 96}), torch::randn({1, 3, 60, 96})),
               c10::Error);
}

// The ablation's feature extractors: "fpn" is RAFT-Stereo's own encoders under RAFT-Stereo's
// names (its official cnet and fnet fit them) with no foundation model; "vfm" keeps only the
// foundation-feature parts of cnet and fnet. Each trains, and the configuration reads back from
// its weights; the paper's configuration records no extractor, as checkpoints before it did not.
TEST(RoseNetwork, TheAblationsFeatureExtractorsBuildTrainAndAreToldByTheirWeights) {
  EXPECT_FALSE(to_json(tiny_config()).contains("feature_extractor"));
  EXPECT_THROW(rose_config_from_json({{"feature_extractor", "cnn"}}), std::invalid_argument);
  const torch::Tensor left = torch::randn({1, 3, 64, 96}), right = torch::randn({1, 3, 64, 96});
  for (const std::string name : {"fpn", "vfm", "fpn+vfm"}) {
    SCOPED_TRACE(name);
    const RoseConfig config = rose_config_from_json({{"feature_extractor", name}}, tiny_config());
    EXPECT_EQ(feature_extractor_name(config.feature_extractor), name);
    RoseNetwork network(config);
    const StateDict weights = state_dict_of(*network);
    const bool has_backbone = weights.count("backbone.model.pretrained.cls_token") > 0;
    EXPECT_EQ(has_backbone, name != "fpn");
    EXPECT_EQ(network->backbone().is_empty(), name == "fpn");
    EXPECT_EQ(weights.count("fnet.conv2.weight") > 0, name == "fpn");  // RAFT-Stereo's
    const auto any_under = [&](const std::string& prefix) {
      const auto first = weights.lower_bound(prefix);
      return first != weights.end() && first->first.rfind(prefix, 0) == 0;
    };
    EXPECT_EQ(any_under("cnet.outputs32."), name == "fpn");  // RAFT-Stereo's heads: 1/4 is "08"
    EXPECT_EQ(any_under("cnet.outputs04."), name != "fpn");
    EXPECT_EQ(weights.count("fnet.conv1.weight") > 0, name != "vfm");  // the CNN stem
    EXPECT_EQ(weights.count("cnet.layer4.0.conv1.weight") > 0, name != "vfm");
    EXPECT_EQ(weights.count("cnet.vfm_04.0.weight") > 0, name != "fpn");

    const RoseOutput output = network->forward(left, right, 2, false);
    EXPECT_EQ(output.flows.back().sizes(), torch::IntArrayRef({1, 1, 64, 96}));
    EXPECT_EQ(output.left_features.sizes(), torch::IntArrayRef({1, 256, 16, 24}));
    output.flows.back().abs().mean().backward();
    const std::string first_trained =
        name == "vfm" ? "fnet.final_output.0.weight" : "fnet.conv1.weight";
    EXPECT_TRUE(network->named_parameters()[first_trained].grad().defined());
    const auto features = network->matching_features(left, right);
    EXPECT_EQ(features.first.sizes(), torch::IntArrayRef({1, 256, 16, 24}));

    const RoseConfig told = rose_config_of_weights(weights, tiny_config());
    EXPECT_EQ(told.feature_extractor, config.feature_extractor);
    EXPECT_EQ(to_json(rose_config_from_json(to_json(config))), to_json(config));
  }
}

TEST(RoseNetwork, WeightsRoundTripAndMismatchesAreReportedInFull) {
  torch::manual_seed(3);
  RoseNetwork source(tiny_config());
  RoseNetwork copy(tiny_config());
  load_state_dict(*copy, state_dict_of(*source), "memory");
  source->eval();
  copy->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor left = torch::randn({1, 3, 64, 64}), right = torch::randn({1, 3, 64, 64});
  EXPECT_TRUE(torch::equal(source->forward(left, right, 2, true).disparity(),
                           copy->forward(left, right, 2, true).disparity()));
  StateDict broken = state_dict_of(*source);
  broken.erase("cnet.vfm_16.0.bias");
  broken["fnet.final_output.3.weight"] = torch::zeros({3, 3});
  try {
    load_state_dict(*copy, broken, "broken.pth");
    FAIL() << "a broken state dict loaded";
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("broken.pth"), std::string::npos) << message;
    EXPECT_NE(message.find("cnet.vfm_16.0.bias"), std::string::npos) << message;
    EXPECT_NE(message.find("fnet.final_output.3.weight"), std::string::npos) << message;
  }
}

// A Depth Anything V2 file as its authors save it: the encoder, the whole DPT head (whose decoder
// RoSe does not build), a "module." prefix here.
TEST(FoundationModel, LoadsADepthAnythingFileWithItsUnusedDecoder) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  testing::TemporaryFolder folder;
  torch::manual_seed(7);
  DepthAnythingEncoder source(tiny_config().vfm);
  StateDict weights = state_dict_of(*source);
  weights["depth_head.scratch.refinenet4.resConfUnit1.conv1.weight"] = torch::zeros({8, 8, 3, 3});
  weights["depth_head.scratch.output_conv2.0.bias"] = torch::zeros({4});
  testing::torch_save_with_python(weights, folder / "depth_anything_v2_tiny.pth", "module.");
  DepthAnythingEncoder loaded(tiny_config().vfm);
  load_depth_anything_weights(loaded, folder / "depth_anything_v2_tiny.pth");
  torch::NoGradGuard no_grad;
  const torch::Tensor images = torch::randn({1, 3, 56, 84});
  const auto expected = source->forward(images), actual = loaded->forward(images);
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(torch::equal(expected[i], actual[i]));
  // A file for another size of model names what does not fit.
  FoundationModelConfig larger = tiny_config().vfm;
  larger.embed_dim = 32;
  DepthAnythingEncoder other(larger);
  EXPECT_THROW(load_depth_anything_weights(other, folder / "depth_anything_v2_tiny.pth"),
               core::MismatchError);
}

TEST(RoseConfig, ValidatesAndReadsFlatKeys) {
  const RoseConfig config = rose_config_from_json(
      {{"encoder", "vits"}, {"n_gru_layers", "2"}, {"variant", "released"}, {"enhancement", "0"}});
  EXPECT_EQ(config.vfm.embed_dim, 384);
  EXPECT_EQ(config.vfm.features, 64);
  EXPECT_EQ(config.raft.n_gru_layers, 2);
  EXPECT_EQ(config.variant, RoseVariant::kReleased);
  EXPECT_FALSE(config.enhancement);
  EXPECT_EQ(rose_config_from_json(to_json(config)).vfm.embed_dim, 384);  // round trip
  EXPECT_EQ(RoseConfig{}.raft.context_norm, NormKind::kInstance);
  for (const nlohmann::json& bad :
       {nlohmann::json{{"n_downsample", 3}}, nlohmann::json{{"shared_backbone", true}},
        nlohmann::json{{"variant", "best"}}, nlohmann::json{{"taps", "2,5,8,12"}},
        nlohmann::json{{"embed_dim", 100}}, nlohmann::json{{"encoder", "vitg"}},
        nlohmann::json{{"iters", 3}}})
    EXPECT_THROW(rose_config_from_json(bad), std::invalid_argument) << bad.dump();
  EXPECT_EQ(rose_config_from_json({{"num_heads", 6}}).vfm.encoder, "custom");
}

}  // namespace
}  // namespace rose::model
