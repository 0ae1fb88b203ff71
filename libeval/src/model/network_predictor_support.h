#pragma once

// What the predictors of libmodel's networks share: the padding the official evaluations use,
// the crop back, and reading a weights file meant for one network.

#include <torch/torch.h>

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string>

#include "rose/eval/predictor.h"
#include "rose/eval/predictor_parameters.h"
#include "rose/model/weights_file.h"

namespace rose::eval {

// RAFT-Stereo's InputPadder (divis_by 32): replicate padding to a multiple of 32, half of it
// before and the rest after, on both axes.
class OfficialPadding {
 public:
  OfficialPadding(int height, int width, int multiple = 32);

  // An 8-bit RGB image -> [1, 3, H', W'] float values 0..255, padded.
  torch::Tensor pad(const cv::Mat& rgb) const;
  // A padded [H', W'] disparity -> the input's H x W; values that are not finite become NaN.
  cv::Mat1f crop(const torch::Tensor& padded_disparity) const;

 private:
  int height_, width_;
  std::vector<int64_t> padding_;  // left, right, top, bottom
};

// A predictor around one of libmodel's networks: pads the pair, runs `forward` on the padded
// [1, 3, H', W'] RGB 0..255 tensors (giving the [H', W'] disparity) without gradients, crops.
class NetworkPredictor final : public Predictor {
 public:
  using Forward =
      std::function<torch::Tensor(const torch::Tensor& left, const torch::Tensor& right)>;

  // `version` from network_version(); `weights_hash` empty for a network still training.
  // `padding`: the multiple the pair is padded to (the official 32, or an evaluation's 64).
  // `device`: where the network's weights are; the pair goes there and the disparity comes back.
  NetworkPredictor(std::string id, std::string version, std::string weights_hash, Forward forward,
                   data::TrainingExposure exposure = {}, int padding = 32,
                   torch::Device device = torch::kCPU)
      : id_(std::move(id)),
        version_(std::move(version)),
        weights_hash_(std::move(weights_hash)),
        forward_(std::move(forward)),
        exposure_(std::move(exposure)),
        padding_(padding),
        device_(device) {}

  std::string id() const override { return id_; }
  std::string version() const override { return version_; }
  std::string weights_hash() const override { return weights_hash_; }
  bool thread_safe() const override { return false; }
  std::string compute_device() const override { return device_.str(); }
  Prediction predict(const PredictionInput& input) override;
  const data::TrainingExposure& training_exposure() const override { return exposure_; }

 private:
  std::string id_, version_, weights_hash_;
  Forward forward_;
  data::TrainingExposure exposure_;
  int padding_;
  torch::Device device_;
};

// What changes a network's output: the file's name and weights, the iterations, the config, the
// padding (named when it is not the official 32).
std::string network_version(const std::filesystem::path& path, const std::string& weights_hash,
                            int iterations, const nlohmann::json& config, int padding = 32);

// The weights of `path` for the network `network` ("raft-stereo", "rose"): a toolkit checkpoint
// of another network is a UsageError naming the predictor to use.
model::WeightsFile read_weights_for(const std::filesystem::path& path, const std::string& network);

}  // namespace rose::eval
