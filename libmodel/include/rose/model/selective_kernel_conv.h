#pragma once

// The selective-kernel convolution of RoSe's AFEM: the input through a batch-norm branch and an
// instance-norm branch (each LeakyReLU, then a 3x3 convolution), mixed per channel and per cell
// of a 4x4 grid by softmax weights computed from the branches' sum. Names follow the released
// code (conv1, conv2, BN, IN, selector.fc.0, selector.att_conv1/2).

#include <torch/torch.h>

#include <utility>

namespace rose::model {

// The branch weights: the sum pooled to 4x4, a bottleneck MLP (channels·16 / reduction), two
// linear maps and a softmax across the branches, spread back over the image (nearest).
class BranchSelectorImpl : public torch::nn::Module {
 public:
  BranchSelectorImpl(int channels, int reduction);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);

 private:
  static constexpr int kGrid = 4;
  torch::nn::Sequential fc_{nullptr};
  torch::nn::Linear att_conv1_{nullptr}, att_conv2_{nullptr};
};
TORCH_MODULE(BranchSelector);

class SelectiveKernelConvImpl : public torch::nn::Module {
 public:
  SelectiveKernelConvImpl(int in_channels, int out_channels, int reduction = 16);
  torch::Tensor forward(const torch::Tensor& x);

 private:
  torch::nn::Conv2d conv1_{nullptr}, conv2_{nullptr};
  BranchSelector selector_{nullptr};
  torch::nn::InstanceNorm2d instance_norm_{nullptr};
  torch::nn::BatchNorm2d batch_norm_{nullptr};
};
TORCH_MODULE(SelectiveKernelConv);

}  // namespace rose::model
