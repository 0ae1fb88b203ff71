#pragma once

// AdamW's per-parameter state (step, first and second moments) by parameter name, so that a
// checkpoint holds it next to the weights and a resumed run continues bit for bit.

#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

#include "rose/model/state_dict.h"

namespace rose::train {

using NamedParameters = std::vector<std::pair<std::string, torch::Tensor>>;

// Every parameter of `module` that is trained (requires_grad), by state-dict name.
NamedParameters trainable_parameters(torch::nn::Module& module);

// "<name>|step", "<name>|exp_avg", "<name>|exp_avg_sq" for each parameter the optimiser has state
// for.
model::StateDict adamw_state(torch::optim::AdamW& optimizer, const NamedParameters& parameters);

// Puts the saved state back. Throws core::MismatchError naming `source` when a parameter's state
// is missing or mis-shaped (a checkpoint of another network).
void restore_adamw_state(torch::optim::AdamW& optimizer, const NamedParameters& parameters,
                         const model::StateDict& state, const std::filesystem::path& source);

}  // namespace rose::train
