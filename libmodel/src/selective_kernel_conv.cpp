#include "rose/model/selective_kernel_conv.h"

namespace rose::model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

BranchSelectorImpl::BranchSelectorImpl(int channels, int reduction) {
  const int cells = channels * kGrid * kGrid;
  fc_ = register_module(
      "fc", nn::Sequential(nn::Linear(nn::LinearOptions(cells, cells / reduction).bias(false)),
                           nn::ReLU()));
  att_conv1_ = register_module("att_conv1", nn::Linear(cells / reduction, cells));
  att_conv2_ = register_module("att_conv2", nn::Linear(cells / reduction, cells));
}

std::pair<torch::Tensor, torch::Tensor> BranchSelectorImpl::forward(const torch::Tensor& x) {
  const int64_t batch = x.size(0), channels = x.size(1), height = x.size(2), width = x.size(3);
  const torch::Tensor pooled =
      fc_->forward(F::adaptive_avg_pool2d(x, F::AdaptiveAvgPool2dFuncOptions({kGrid, kGrid}))
                       .reshape({batch, -1}));
  const torch::Tensor weights = torch::softmax(
      torch::stack({att_conv1_->forward(pooled).view({batch, channels, kGrid, kGrid}),
                    att_conv2_->forward(pooled).view({batch, channels, kGrid, kGrid})}),
      0);
  // The released code spreads by scale factor, not by size; both give H x W when 4 divides them.
  const auto spread = [&](const torch::Tensor& cellwise) {
    return F::interpolate(cellwise,
                          F::InterpolateFuncOptions()
                              .scale_factor(std::vector<double>{static_cast<double>(height) / kGrid,
                                                                static_cast<double>(width) / kGrid})
                              .mode(torch::kNearest)
                              .recompute_scale_factor(false));
  };
  return {spread(weights[0]), spread(weights[1])};
}

SelectiveKernelConvImpl::SelectiveKernelConvImpl(int in_channels, int out_channels, int reduction) {
  const auto conv = [&] {
    return nn::Conv2d(nn::Conv2dOptions(in_channels, out_channels, 3).padding(1).bias(false));
  };
  conv1_ = register_module("conv1", conv());
  conv2_ = register_module("conv2", conv());
  selector_ = register_module("selector", BranchSelector(out_channels, reduction));
  instance_norm_ = register_module("IN", nn::InstanceNorm2d(in_channels));
  batch_norm_ = register_module("BN", nn::BatchNorm2d(in_channels));
}

torch::Tensor SelectiveKernelConvImpl::forward(const torch::Tensor& x) {
  const torch::Tensor batch_branch = conv1_->forward(F::leaky_relu(batch_norm_->forward(x)));
  const torch::Tensor instance_branch = conv2_->forward(F::leaky_relu(instance_norm_->forward(x)));
  const auto [batch_weight, instance_weight] = selector_->forward(batch_branch + instance_branch);
  return batch_branch * batch_weight + instance_branch * instance_weight;
}

}  // namespace rose::model
