#include "model/rose_predictor.h"

#include "model/network_predictor_support.h"
#include "parameter_reader.h"
#include "rose/core/error.h"
#include "rose/core/limits.h"
#include "rose/eval/rose_network_predictor.h"
#include "rose/model/checkpoint.h"
#include "rose/model/module_provenance.h"
#include "rose/model/rose_network.h"
#include "rose/torchscript/compute_device.h"
#include "rose/torchscript/torchscript_file.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

std::string describe(const model::RoseConfig& config) {
  std::string features;
  switch (config.feature_extractor) {
    case model::FeatureExtractor::kFpnAndVfm:
      features = config.vfm.encoder + " foundation model";
      break;
    case model::FeatureExtractor::kFpn:
      features = "RAFT-Stereo's encoders, no foundation model";
      break;
    case model::FeatureExtractor::kVfm:
      features = config.vfm.encoder + " foundation features alone";
      break;
  }
  return features + ", " + model::norm_kind_name(config.raft.context_norm) + "-norm context, " +
         std::to_string(config.raft.n_gru_layers) + " GRU levels, " +
         (config.enhancement ? "AFEM" : "no AFEM") + ", variant " +
         model::rose_variant_name(config.variant);
}

// The released code's test-mode forward: ImageNet-normalised inputs, the last disparity.
NetworkPredictor::Forward test_forward(std::shared_ptr<model::RoseNetworkImpl> network,
                                       int iterations, bool enhance) {
  return [network, iterations, enhance](const torch::Tensor& left, const torch::Tensor& right) {
    return network
        ->forward(model::imagenet_normalized(left), model::imagenet_normalized(right), iterations,
                  true, enhance)
        .disparity()[0][0];
  };
}

}  // namespace

std::unique_ptr<Predictor> make_rose_network_predictor(
    std::shared_ptr<model::RoseNetworkImpl> network, int iterations, bool enhance) {
  const std::string version =
      "in-training " + model::to_json(network->config()).dump() + (enhance ? "" : " without AFEM");
  const torch::Device device = network->parameters().front().device();  // where it trains
  return std::make_unique<NetworkPredictor>("rose", version, std::string(),
                                            test_forward(std::move(network), iterations, enhance),
                                            data::TrainingExposure{}, 32, device);
}

std::unique_ptr<Predictor> make_rose_predictor(const fs::path& path,
                                               const PredictorOptions& options, std::ostream* log) {
  ParameterReader read("rose", options.parameters);
  const NetworkParameters parameters = read.read(rose_parameter_options());
  parameters.validate();
  const int iterations = parameters.iterations, threads = parameters.threads;
  const int padding = parameters.padding;
  const std::string& variant = parameters.variant;
  // The other keys configure the network of a released file (rose_config_options() and the
  // tables beside it).
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto& [key, value] : options.parameters)
    if (!rose_parameter_options().find(key)) overrides[key] = read.text(key, "");
  read.reject_unused();
  const torch::Device device = torchscript::compute_device(options.device, "rose");
  torchscript::set_torch_threads(threads);  // 0: every core, not LibTorch's physical-core guess

  const model::WeightsFile file = read_weights_for(path, "rose");
  if (file.config && !overrides.empty())
    throw core::UsageError("rose: " + path.string() +
                           " carries its configuration; network options are for released files");
  std::size_t left_out = 0;
  const model::StateDict weights =
      model::without_unused_dpt_weights(file.weights, "backbone.model.depth_head.", &left_out);
  model::RoseConfig config;
  try {
    if (file.config) {
      config = model::rose_config_from_json(*file.config);
    } else {
      config.variant = model::RoseVariant::kReleased;
      config =
          model::rose_config_from_json(overrides, model::rose_config_of_weights(weights, config));
    }
    if (!variant.empty()) config.variant = model::rose_variant_from_name(variant);
  } catch (const std::invalid_argument& error) {
    if (file.config)  // the file's own header: checked before a network of its size is built
      throw core::FileError(path, std::string("its network configuration: ") + error.what());
    throw core::UsageError(std::string("rose: ") + error.what());
  }
  model::RoseNetwork network(config);
  model::load_state_dict(*network, weights, path.string());
  network->to(device);
  network->eval();
  // A checkpoint whose AFEM nothing trained (a pre-training of the paper's network) predicts as
  // the network it was trained as: without AFEM.
  const bool enhance = config.enhancement && !(file.modules && model::has_initial_weights(
                                                                   *file.modules, "enhance_block"));
  if (log) {
    *log << "rose: " << path.string() << ": "
         << (file.config ? "toolkit checkpoint" : "released checkpoint") << ", "
         << describe(config);
    if (config.enhancement && !enhance) *log << "; AFEM not run (its weights are initial)";
    std::string ran;
    for (const std::string& name : model::modules_run(*network, enhance))
      ran += (ran.empty() ? "" : ", ") + name;
    *log << "; modules run: " << ran;
    if (file.modules) *log << "; weights: " << model::describe_provenance(*file.modules);
    if (left_out > 0)
      *log << "; " << left_out << " Depth Anything decoder weights RoSe does not use left out";
    *log << "\n";
  }
  // The report shows the version: what ran, and where the foundation model's weights came from.
  const std::string hash = model::weights_hash(weights);
  std::string version = network_version(path, hash, iterations, model::to_json(config), padding) +
                        (config.enhancement && !enhance ? " without AFEM" : "");
  if (file.modules && file.modules->count("backbone"))
    version +=
        " foundation: " + model::describe_provenance({{"backbone", file.modules->at("backbone")}});
  return std::make_unique<NetworkPredictor>("rose", version, hash,
                                            test_forward(network.ptr(), iterations, enhance),
                                            file.exposure, padding, device);
}

}  // namespace rose::eval
