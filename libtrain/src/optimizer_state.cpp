#include "rose/train/optimizer_state.h"

#include "rose/core/error.h"

namespace rose::train {

namespace {

// LibTorch's optimisers key their state by the parameter's TensorImpl address.
std::string state_key(const torch::Tensor& parameter) {
  return c10::guts::to_string(parameter.unsafeGetTensorImpl());
}

}  // namespace

NamedParameters trainable_parameters(torch::nn::Module& module) {
  NamedParameters parameters;
  for (const auto& item : module.named_parameters(/*recurse=*/true))
    if (item.value().requires_grad()) parameters.emplace_back(item.key(), item.value());
  return parameters;
}

model::StateDict adamw_state(torch::optim::AdamW& optimizer, const NamedParameters& parameters) {
  model::StateDict saved;
  auto& states = optimizer.state();
  for (const auto& [name, parameter] : parameters) {
    const auto found = states.find(state_key(parameter));
    if (found == states.end()) continue;  // no update yet
    const auto& state = static_cast<const torch::optim::AdamWParamState&>(*found->second);
    saved[name + "|step"] = torch::tensor(state.step(), torch::kLong);
    saved[name + "|exp_avg"] = state.exp_avg().clone();
    saved[name + "|exp_avg_sq"] = state.exp_avg_sq().clone();
  }
  return saved;
}

void restore_adamw_state(torch::optim::AdamW& optimizer, const NamedParameters& parameters,
                         const model::StateDict& state, const std::filesystem::path& source) {
  if (state.empty()) return;
  std::string problems;
  auto& states = optimizer.state();
  for (const auto& [name, parameter] : parameters) {
    const auto step = state.find(name + "|step");
    const auto average = state.find(name + "|exp_avg");
    const auto squares = state.find(name + "|exp_avg_sq");
    if (step == state.end() || average == state.end() || squares == state.end()) {
      problems += "\n  no optimiser state for " + name;
      continue;
    }
    if (average->second.sizes() != parameter.sizes() ||
        squares->second.sizes() != parameter.sizes()) {
      problems += "\n  optimiser state of " + name + " has another shape";
      continue;
    }
    auto restored = std::make_unique<torch::optim::AdamWParamState>();
    restored->step(step->second.item<int64_t>());
    restored->exp_avg(average->second.to(parameter.options()).clone());
    restored->exp_avg_sq(squares->second.to(parameter.options()).clone());
    states[state_key(parameter)] = std::move(restored);
  }
  if (!problems.empty())
    throw core::MismatchError(source, "the optimiser state does not fit the network:" + problems);
}

}  // namespace rose::train
