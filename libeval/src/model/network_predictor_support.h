#pragma once

// What the predictors of libmodel's networks share: the padding the official evaluations use,
// the crop back, and reading a weights file meant for one network.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <torch/torch.h>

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

// The weights of `path` for the network `network` ("raft-stereo", "rose"): a toolkit checkpoint
// of another network is a UsageError naming the predictor to use.
model::WeightsFile read_weights_for(const std::filesystem::path& path, const std::string& network);

}  // namespace rose::eval
