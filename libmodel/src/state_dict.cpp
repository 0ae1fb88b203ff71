#include "rose/model/state_dict.h"

#include <sstream>

#include "rose/core/error.h"

namespace rose::model {

namespace {

std::string shape_text(const torch::Tensor& tensor) {
  std::ostringstream text;
  text << tensor.sizes();
  return text.str();
}

}  // namespace

StateDict state_dict_of(torch::nn::Module& module) {
  StateDict tensors;
  for (const auto& item : module.named_parameters(true)) tensors[item.key()] = item.value();
  for (const auto& item : module.named_buffers(true)) tensors[item.key()] = item.value();
  return tensors;
}

std::string StateDictMismatch::describe() const {
  std::ostringstream text;
  const auto list = [&](const char* title, const std::vector<std::string>& names) {
    if (names.empty()) return;
    text << names.size() << ' ' << title << ":\n";
    for (const std::string& name : names) text << "  " << name << '\n';
  };
  list("missing keys (in the network, not in the file)", missing);
  list("unexpected keys (in the file, not in the network)", unexpected);
  list("keys with another shape", mis_shaped);
  return text.str();
}

StateDict strip_common_prefix(const StateDict& weights, const std::string& prefix) {
  for (const auto& [name, tensor] : weights)
    if (name.rfind(prefix, 0) != 0) return weights;
  StateDict stripped;
  for (const auto& [name, tensor] : weights) stripped[name.substr(prefix.size())] = tensor;
  return stripped;
}

StateDictMismatch compare_state_dict(torch::nn::Module& module, const StateDict& weights) {
  const StateDict own = state_dict_of(module);
  StateDictMismatch mismatch;
  for (const auto& [name, tensor] : own) {
    const auto found = weights.find(name);
    if (found == weights.end())
      mismatch.missing.push_back(name);
    else if (found->second.sizes() != tensor.sizes())
      mismatch.mis_shaped.push_back(name + ": file " + shape_text(found->second) + " vs network " +
                                    shape_text(tensor));
  }
  for (const auto& [name, tensor] : weights)
    if (!own.count(name)) mismatch.unexpected.push_back(name);
  return mismatch;
}

void load_state_dict(torch::nn::Module& module, const StateDict& weights,
                     const std::string& source) {
  const StateDictMismatch mismatch = compare_state_dict(module, weights);
  if (!mismatch.empty())
    throw core::MismatchError(source,
                              "the weights do not fit the network:\n" + mismatch.describe());
  torch::NoGradGuard no_grad;
  for (auto& [name, target] : state_dict_of(module)) target.copy_(weights.at(name));
}

}  // namespace rose::model
