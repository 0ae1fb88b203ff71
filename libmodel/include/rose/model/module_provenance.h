#pragma once

// Where the weights of each top-level module of a network came from, as a checkpoint records it
// (training["modules"]): {"<module>": {"source": "initial" | "trained" | "loaded", "step": ...,
// "run": ..., "file": ...}}. A module whose weights are initial (nothing trained or loaded them)
// is not run where it is optional: RoSe's AFEM after a pre-training that never used it.

#include <torch/torch.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace rose::model {

// Every top-level module of `network` with initial weights.
nlohmann::json initial_provenance(torch::nn::Module& network);

// The provenance of a network whose weights come from `file`: that file's own record where it has
// one (modules it lists as initial stay so), otherwise every module loaded from the file.
nlohmann::json loaded_provenance(torch::nn::Module& network, const nlohmann::json& recorded,
                                 const std::string& file);

// Marks `module` trained in `step` of the run `run`.
void mark_trained(nlohmann::json& provenance, const std::string& module, const std::string& step,
                  const std::string& run);

// The record in a checkpoint's training JSON; for a checkpoint written before records existed,
// what its recipe implies (a pre-training of the paper's variant never ran AFEM: enhance_block
// initial); nothing when neither says.
std::optional<nlohmann::json> recorded_provenance(const nlohmann::json& training,
                                                  const nlohmann::json& config);

// Whether the record says `module`'s weights are initial (false when it does not list it).
bool has_initial_weights(const nlohmann::json& provenance, const std::string& module);

// The top-level modules of RoSe's forward, in registration order: every one but AFEM
// (enhance_block) when `enhance` is false.
std::vector<std::string> modules_run(torch::nn::Module& network, bool enhance);

// One line for logs: "cnet trained (pretrain, sample-pretrain), enhance_block initial, ...".
std::string describe_provenance(const nlohmann::json& provenance);

}  // namespace rose::model
