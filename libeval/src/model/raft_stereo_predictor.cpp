#include "model/raft_stereo_predictor.h"

#include <cmath>
#include <limits>

#include "predictor_parameters.h"
#include "rose/data/error.h"
#include "rose/data/hashing.h"
#include "rose/model/checkpoint.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/weights_file.h"
#include "rose/torchscript/torchscript_file.h"

namespace rose::eval {

namespace fs = std::filesystem;
namespace F = torch::nn::functional;

namespace {

constexpr int kPadMultiple = 32;
const char* const kConfigKeys[] = {"hidden_dims",   "n_gru_layers",        "corr_levels",
                                   "corr_radius",   "n_downsample",        "context_norm",
                                   "corr_implementation", "shared_backbone", "slow_fast_gru"};

class RaftStereoPredictor final : public Predictor {
 public:
  RaftStereoPredictor(fs::path path, model::RaftStereo network, int iterations,
                      std::string weights_hash)
      : path_(std::move(path)),
        network_(std::move(network)),
        iterations_(iterations),
        weights_hash_(std::move(weights_hash)) {}

  std::string id() const override { return "raft-stereo"; }
  std::string version() const override {
    return path_.filename().string() + " weights:" + weights_hash_ + " iters:" +
           std::to_string(iterations_) + " " + model::to_json(network_->config()).dump();
  }
  bool thread_safe() const override { return false; }

  Prediction predict(const PredictionInput& input) override {
    const int height = input.left.rows, width = input.left.cols;
    // The official InputPadder (divis_by 32): half of the padding before, the rest after.
    const int pad_height = (kPadMultiple - height % kPadMultiple) % kPadMultiple;
    const int pad_width = (kPadMultiple - width % kPadMultiple) % kPadMultiple;
    const std::vector<int64_t> padding{pad_width / 2, pad_width - pad_width / 2, pad_height / 2,
                                       pad_height - pad_height / 2};
    const auto pad = [&](const cv::Mat& image) {
      return F::pad(torchscript::images_to_tensor({image}),
                    F::PadFuncOptions(padding).mode(torch::kReplicate));
    };
    torch::NoGradGuard no_grad;
    const model::RaftStereoOutput output =
        network_->forward(pad(input.left), pad(input.right), iterations_, true);
    const torch::Tensor disparity = output.disparity()[0][0]
                                        .slice(0, padding[2], padding[2] + height)
                                        .slice(1, padding[0], padding[0] + width)
                                        .contiguous();
    Prediction prediction;
    prediction.disparity.create(height, width);
    const float* values = disparity.data_ptr<float>();
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x, ++values)
        prediction.disparity(y, x) =
            std::isfinite(*values) ? *values : std::numeric_limits<float>::quiet_NaN();
    return prediction;
  }

 private:
  fs::path path_;
  model::RaftStereo network_;
  int iterations_;
  std::string weights_hash_;
};

}  // namespace

std::unique_ptr<Predictor> make_raft_stereo_predictor(const fs::path& path,
                                                      const PredictorOptions& options) {
  ParameterReader read("raft-stereo", options.parameters);
  const int iterations = read.integer("iters", 32, 1, 1000);
  const int threads = read.integer("threads", 0, 0, 1024);
  nlohmann::json overrides = nlohmann::json::object();
  for (const char* key : kConfigKeys) {
    const std::string value = read.text(key, "");
    if (!value.empty()) overrides[key] = value;
  }
  read.reject_unused();
  if (options.device == "cuda")
    throw data::UsageError("raft-stereo: this build runs on the CPU only");
  if (threads > 0) torch::set_num_threads(threads);

  const model::WeightsFile weights = model::read_weights_file(path);
  if (weights.network && *weights.network != "raft-stereo")
    throw data::UsageError(path.string() + " holds a " + *weights.network +
                           " network; use the predictor of that name");
  if (weights.config && !overrides.empty())
    throw data::UsageError("raft-stereo: " + path.string() +
                           " carries its configuration; network options are for .pth files");
  model::RaftStereoConfig config;
  try {
    config = model::raft_stereo_config_from_json(weights.config ? *weights.config : overrides);
  } catch (const std::invalid_argument& error) {
    throw data::UsageError(std::string("raft-stereo: ") + error.what());
  }
  model::RaftStereo network(config);
  model::load_state_dict(*network, model::strip_common_prefix(weights.weights, "module."),
                         path.string());
  network->eval();
  return std::make_unique<RaftStereoPredictor>(path, std::move(network), iterations,
                                               model::weights_hash(weights.weights));
}

}  // namespace rose::eval
