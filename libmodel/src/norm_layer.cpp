#include "rose/model/norm_layer.h"

namespace rose::model {

torch::nn::AnyModule make_norm(NormKind kind, int channels, int groups) {
  switch (kind) {
    case NormKind::kGroup:
      return torch::nn::AnyModule(torch::nn::GroupNorm(
          torch::nn::GroupNormOptions(groups > 0 ? groups : channels / 8, channels)));
    case NormKind::kBatch:
      return torch::nn::AnyModule(torch::nn::BatchNorm2d(channels));
    case NormKind::kInstance:
      return torch::nn::AnyModule(torch::nn::InstanceNorm2d(channels));
    case NormKind::kNone:
      return torch::nn::AnyModule(torch::nn::Identity());
  }
  throw std::invalid_argument("unknown norm kind");
}

}  // namespace rose::model
