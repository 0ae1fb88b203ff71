#include "rose/model/conv_gru.h"

namespace rose::model {

namespace nn = torch::nn;

ConvGruImpl::ConvGruImpl(int hidden_dim, int input_dim, int kernel_size) {
  const auto gate = [&] {
    return nn::Conv2d(nn::Conv2dOptions(hidden_dim + input_dim, hidden_dim, kernel_size)
                          .padding(kernel_size / 2));
  };
  convz_ = register_module("convz", gate());
  convr_ = register_module("convr", gate());
  convq_ = register_module("convq", gate());
}

torch::Tensor ConvGruImpl::forward(const torch::Tensor& h, const torch::Tensor& cz,
                                   const torch::Tensor& cr, const torch::Tensor& cq,
                                   const std::vector<torch::Tensor>& inputs) {
  const torch::Tensor x = torch::cat(inputs, 1);
  const torch::Tensor hx = torch::cat({h, x}, 1);
  const torch::Tensor z = torch::sigmoid(convz_->forward(hx) + cz);
  const torch::Tensor r = torch::sigmoid(convr_->forward(hx) + cr);
  const torch::Tensor q = torch::tanh(convq_->forward(torch::cat({r * h, x}, 1)) + cq);
  return (1 - z) * h + z * q;
}

}  // namespace rose::model
