#include "rose/model/motion_encoder.h"

namespace rose::model {

namespace nn = torch::nn;

MotionEncoderImpl::MotionEncoderImpl(int correlation_planes) {
  convc1_ = register_module("convc1", nn::Conv2d(nn::Conv2dOptions(correlation_planes, 64, 1)));
  convc2_ = register_module("convc2", nn::Conv2d(nn::Conv2dOptions(64, 64, 3).padding(1)));
  convf1_ = register_module("convf1", nn::Conv2d(nn::Conv2dOptions(2, 64, 7).padding(3)));
  convf2_ = register_module("convf2", nn::Conv2d(nn::Conv2dOptions(64, 64, 3).padding(1)));
  conv_ = register_module("conv", nn::Conv2d(nn::Conv2dOptions(128, 126, 3).padding(1)));
}

torch::Tensor MotionEncoderImpl::forward(const torch::Tensor& flow,
                                         const torch::Tensor& correlation) {
  torch::Tensor cor = convc1_->forward(correlation).relu_();
  cor = convc2_->forward(cor).relu_();
  torch::Tensor flo = convf1_->forward(flow).relu_();
  flo = convf2_->forward(flo).relu_();
  const torch::Tensor out = conv_->forward(torch::cat({cor, flo}, 1)).relu_();
  return torch::cat({out, flow}, 1);
}

}  // namespace rose::model
