#include "rose/train/starting_weights.h"

#include "rose/core/error.h"
#include "rose/model/foundation_model.h"
#include "rose/model/module_provenance.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/weights_file.h"

namespace rose::train {

namespace fs = std::filesystem;

namespace {

bool has_prefix(const model::StateDict& weights, const std::string& prefix) {
  const auto first = weights.lower_bound(prefix);
  return first != weights.end() && first->first.rfind(prefix, 0) == 0;
}

// The tensors of `weights` under `prefix`, named without it.
model::StateDict under(const model::StateDict& weights, const std::string& prefix) {
  model::StateDict part;
  for (auto it = weights.lower_bound(prefix);
       it != weights.end() && it->first.rfind(prefix, 0) == 0; ++it)
    part[it->first.substr(prefix.size())] = it->second;
  return part;
}

}  // namespace

std::string start_kind_name(StartKind kind) {
  switch (kind) {
    case StartKind::kToolkitCheckpoint:
      return "toolkit checkpoint";
    case StartKind::kReleasedRose:
      return "released RoSe checkpoint";
    case StartKind::kRaftStereo:
      return "RAFT-Stereo weights";
  }
  return "weights";
}

bool StartingWeights::has_foundation() const {
  return whole_network() && has_prefix(weights, "backbone.") &&
         !(modules && model::has_initial_weights(*modules, "backbone"));
}

StartingWeights read_starting_weights(const fs::path& path, const std::string& role) {
  model::WeightsFile file = model::read_weights_file(path);
  StartingWeights start;
  start.path = path;
  start.weights = model::strip_common_prefix(file.weights, "module.");
  if (file.network) {
    if (*file.network != "raft-stereo" && *file.network != "rose")
      throw core::FileError(path, "the " + role + " checkpoint holds a " + *file.network +
                                      " network, neither rose nor raft-stereo");
    try {
      if (*file.network == "raft-stereo") {
        start.kind = StartKind::kRaftStereo;
        if (file.config) start.raft_network = model::raft_stereo_config_from_json(*file.config);
      } else {
        start.kind = StartKind::kToolkitCheckpoint;
        if (file.config) start.network = model::rose_config_from_json(*file.config);
        start.modules = std::move(file.modules);
        start.exposure = file.exposure;
      }
    } catch (const std::invalid_argument& error) {
      throw core::FileError(path, std::string("its network: ") + error.what());
    }
  } else if (has_prefix(start.weights, "backbone.")) {
    start.kind = StartKind::kReleasedRose;
    start.weights = model::without_unused_dpt_weights(start.weights, "backbone.model.depth_head.");
    model::RoseConfig released;
    released.variant = model::RoseVariant::kReleased;
    start.network = model::rose_config_of_weights(start.weights, released);
  } else if (has_prefix(start.weights, "update_block.")) {
    start.kind = StartKind::kRaftStereo;
  } else {
    throw core::FileError(path, "the " + role +
                                    " weights are neither a RoSe network (no "
                                    "backbone.*) nor RAFT-Stereo's (no update_block.*)");
  }
  return start;
}

DisparityLabeller load_teacher(const StartingWeights& teacher, const model::RoseConfig& config,
                               int iterations, const torch::Device& device) {
  const std::string file = teacher.path.string();
  if (teacher.kind == StartKind::kRaftStereo) {
    model::RaftStereo network(teacher.raft_network.value_or(model::RaftStereoConfig{}));
    model::load_state_dict(*network, teacher.weights, file);
    network->to(device);
    network->eval();
    for (auto& parameter : network->parameters()) parameter.set_requires_grad(false);
    return raft_stereo_labeller(network, iterations);
  }
  model::RoseNetwork network(config);
  load_starting_weights(*network, teacher);
  network->to(device);
  network->eval();
  for (auto& parameter : network->parameters()) parameter.set_requires_grad(false);
  return rose_labeller(network, iterations, config.enhances_clear_views());
}

bool adds_enhancement(const model::RoseConfig& recipe_network,
                      const model::RoseConfig& start_network) {
  if (!recipe_network.enhancement || start_network.enhancement) return false;
  model::RoseConfig with_enhancement = start_network;
  with_enhancement.enhancement = true;
  return model::to_json(with_enhancement) == model::to_json(recipe_network);
}

model::ModuleProvenance load_starting_weights(model::RoseNetworkImpl& network,
                                              const StartingWeights& start) {
  const std::string file = start.path.string();
  if (start.whole_network()) {
    const model::ModuleProvenance* recorded = start.modules ? &*start.modules : nullptr;
    if (!start.network || !adds_enhancement(network.config(), *start.network)) {
      model::load_state_dict(network, start.weights, file);
      return model::loaded_provenance(network, recorded, file);
    }
    // A start without AFEM (the released pre-training) under a network with it: every other
    // module is the start's, checked as strictly, and AFEM begins from its initial weights, as
    // the released step 1 builds it.
    model::StateDict weights = start.weights;
    for (const auto& item : network.named_parameters())
      if (item.key().rfind("enhance_block.", 0) == 0) weights[item.key()] = item.value();
    for (const auto& item : network.named_buffers())
      if (item.key().rfind("enhance_block.", 0) == 0) weights[item.key()] = item.value();
    model::load_state_dict(network, weights, file);
    model::ModuleProvenance provenance = model::loaded_provenance(network, recorded, file);
    provenance["enhance_block"] = model::ModuleSource{};
    return provenance;
  }
  model::ModuleProvenance provenance = model::initial_provenance(network);
  std::string fitted, unfitted;
  for (const auto& child : network.named_children()) {
    const model::StateDict part = under(start.weights, child.key() + ".");
    if (!part.empty() && model::compare_state_dict(*child.value(), part).empty()) {
      model::load_state_dict(*child.value(), part, file);
      provenance[child.key()] = model::loaded_source(file);
      fitted += (fitted.empty() ? "" : ", ") + child.key();
    } else if (!part.empty()) {
      unfitted += (unfitted.empty() ? "" : ", ") + child.key();
    }
  }
  if (fitted.empty())
    throw core::MismatchError(
        start.path, "no module of these " + start_kind_name(start.kind) + " fits the network" +
                        (unfitted.empty() ? std::string() : " (" + unfitted + " differ in shape)"));
  return provenance;
}

}  // namespace rose::train
