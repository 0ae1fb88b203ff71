#pragma once

// RAFT's motion encoder: the correlation lookup and the current flow, each through two
// convolutions, fused to 126 channels and concatenated with the flow (128 in all).

#include <torch/torch.h>

namespace rose::model {

class MotionEncoderImpl : public torch::nn::Module {
 public:
  explicit MotionEncoderImpl(int correlation_planes);
  torch::Tensor forward(const torch::Tensor& flow, const torch::Tensor& correlation);

 private:
  torch::nn::Conv2d convc1_{nullptr}, convc2_{nullptr}, convf1_{nullptr}, convf2_{nullptr},
      conv_{nullptr};
};
TORCH_MODULE(MotionEncoder);

}  // namespace rose::model
