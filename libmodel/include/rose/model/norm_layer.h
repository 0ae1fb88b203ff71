#pragma once

// The normalisation layers RAFT-Stereo's encoders choose between by name.

#include <torch/torch.h>

#include "rose/model/raft_stereo_config.h"

namespace rose::model {

// GroupNorm (channels / 8 groups, or `groups` when given), BatchNorm2d, InstanceNorm2d (no affine
// parameters, as PyTorch's default) or the identity.
torch::nn::AnyModule make_norm(NormKind kind, int channels, int groups = 0);

}  // namespace rose::model
