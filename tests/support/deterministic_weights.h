#pragma once

// The weight pattern that scripts/reference/raft_stereo_reference.py also writes into the official
// network, so that both run the same numbers without a weights file in the repository: each
// tensor from its state-dict name, sin(0.7071 i + phase(name)) scaled by its role.

#include <torch/torch.h>

namespace rose::testing {

void fill_deterministic_weights(torch::nn::Module& module);

}  // namespace rose::testing
