#include "deterministic_weights.h"

#include <cmath>
#include <string>

#include "rose/model/state_dict.h"

namespace rose::testing {

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void fill_deterministic_weights(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (auto& [name, tensor] : model::state_dict_of(module)) {
    if (ends_with(name, "num_batches_tracked")) continue;
    long byte_sum = 0;
    for (const unsigned char c : name) byte_sum += c;
    const double phase = static_cast<double>(byte_sum % 997) * 0.001;
    const int64_t count = tensor.numel();
    const double fan_in = tensor.dim() > 1 ? static_cast<double>(count / tensor.size(0)) : 1.0;
    std::vector<float> values(static_cast<std::size_t>(count));
    for (int64_t i = 0; i < count; ++i) {
      const double base = std::sin(0.7071 * static_cast<double>(i) + phase);
      double value;
      if (ends_with(name, "running_var"))
        value = 1.0 + 0.25 * (base + 1.0);
      else if (ends_with(name, "running_mean"))
        value = 0.1 * base;
      else if (ends_with(name, "bias"))
        value = 0.05 * base;
      else if (tensor.dim() == 1)
        value = 1.0 + 0.1 * base;
      else
        value = base * std::sqrt(6.0 / fan_in);
      values[static_cast<std::size_t>(i)] = static_cast<float>(value);
    }
    tensor.copy_(torch::from_blob(values.data(), tensor.sizes(), torch::kFloat));
  }
}

}  // namespace rose::testing
