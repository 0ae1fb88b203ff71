#include "model/raft_stereo_predictor.h"

#include "model/network_predictor_support.h"
#include "parameter_reader.h"
#include "rose/core/error.h"
#include "rose/core/limits.h"
#include "rose/model/checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "rose/torchscript/compute_device.h"
#include "rose/torchscript/torchscript_file.h"

namespace rose::eval {

namespace fs = std::filesystem;

std::unique_ptr<Predictor> make_raft_stereo_predictor(const fs::path& path,
                                                      const PredictorOptions& options) {
  ParameterReader read("raft-stereo", options.parameters);
  const NetworkParameters parameters = read.read(raft_stereo_parameter_options());
  parameters.validate();
  const int iterations = parameters.iterations, threads = parameters.threads;
  const int padding = parameters.padding;
  nlohmann::json overrides = nlohmann::json::object();
  for (const auto& option : model::raft_stereo_config_options().options()) {
    const std::string value = read.text(option.key, "");
    if (!value.empty()) overrides[option.key] = value;
  }
  read.reject_unused();
  const torch::Device device = torchscript::compute_device(options.device, "raft-stereo");
  torchscript::set_torch_threads(threads);  // 0: every core, not LibTorch's physical-core guess

  const model::WeightsFile weights = read_weights_for(path, "raft-stereo");
  if (weights.config && !overrides.empty())
    throw core::UsageError("raft-stereo: " + path.string() +
                           " carries its configuration; network options are for .pth files");
  model::RaftStereoConfig config;
  try {
    config = model::raft_stereo_config_from_json(weights.config ? *weights.config : overrides);
  } catch (const std::invalid_argument& error) {
    if (weights.config)  // the file's own header: checked before a network of its size is built
      throw core::FileError(path, std::string("its network configuration: ") + error.what());
    throw core::UsageError(std::string("raft-stereo: ") + error.what());
  }
  model::RaftStereo network(config);
  model::load_state_dict(*network, weights.weights, path.string());
  network->to(device);
  network->eval();
  const std::string hash = model::weights_hash(weights.weights);
  const std::string version =
      network_version(path, hash, iterations, model::to_json(config), padding);
  return std::make_unique<NetworkPredictor>(
      "raft-stereo", version, hash,
      [network, iterations](const torch::Tensor& left, const torch::Tensor& right) mutable {
        return network->forward(left, right, iterations, true).disparity()[0][0];
      },
      weights.exposure, padding, device);
}

}  // namespace rose::eval
