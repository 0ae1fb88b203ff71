#pragma once

// RAFT-Stereo's context encoder (the official MultiBasicEncoder): the feature encoder's trunk,
// two more stride-2 residual layers, and per GRU level one head per output (hidden state and
// context) at 1/2^downsample (outputs08), twice (outputs16) and four times coarser (outputs32).

#include <torch/torch.h>

#include <array>
#include <vector>

#include "rose/model/feature_encoder.h"

namespace rose::model {

struct ContextFeatures {
  // levels[l][k]: output k (0 hidden state, 1 context) at GRU level l (0 finest).
  std::vector<std::vector<torch::Tensor>> levels;
  torch::Tensor trunk;  // the trunk's features of the whole batch (for a shared backbone)
};

// The heads of one GRU level (0 finest), one per entry of `output_dims` (hidden state, context):
// a residual block and a 3x3 convolution at levels 0 and 1, the convolution alone at level 2.
torch::nn::ModuleList make_context_heads(const std::vector<std::array<int, 3>>& output_dims,
                                         NormKind norm, int level);
std::vector<torch::Tensor> apply_context_heads(torch::nn::ModuleList& heads,
                                               const torch::Tensor& x);

class ContextEncoderImpl : public torch::nn::Module {
 public:
  // output_dims[k][l]: channels of output k at level l, in the official order (coarsest first).
  ContextEncoderImpl(const std::vector<std::array<int, 3>>& output_dims, NormKind norm,
                     int downsample);
  // `num_layers` GRU levels. With `dual_input` the batch holds both views: the heads see the first
  // half (the left views) and `trunk` keeps the whole batch.
  ContextFeatures forward(const torch::Tensor& x, int num_layers, bool dual_input = false);

 private:
  EncoderTrunk trunk_;
  torch::nn::Sequential layer4_{nullptr}, layer5_{nullptr};
  torch::nn::ModuleList outputs08_{nullptr}, outputs16_{nullptr}, outputs32_{nullptr};
};
TORCH_MODULE(ContextEncoder);

}  // namespace rose::model
