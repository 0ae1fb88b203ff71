#pragma once

// A convolutional GRU cell whose gates also take precomputed context terms (cz, cr, cq): RAFT-
// Stereo runs the context through its gate convolutions once, before the iterations.

#include <torch/torch.h>

#include <vector>

namespace rose::model {

class ConvGruImpl : public torch::nn::Module {
 public:
  ConvGruImpl(int hidden_dim, int input_dim, int kernel_size = 3);
  // h' = (1 - z) h + z q with z = sigmoid(convz([h, x]) + cz), r = sigmoid(convr([h, x]) + cr),
  // q = tanh(convq([r h, x]) + cq), where x is the concatenation of `inputs`.
  torch::Tensor forward(const torch::Tensor& h, const torch::Tensor& cz, const torch::Tensor& cr,
                        const torch::Tensor& cq, const std::vector<torch::Tensor>& inputs);

 private:
  torch::nn::Conv2d convz_{nullptr}, convr_{nullptr}, convq_{nullptr};
};
TORCH_MODULE(ConvGru);

}  // namespace rose::model
