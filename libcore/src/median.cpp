#include "rose/core/median.h"

#include <algorithm>
#include <cstddef>

namespace rose::core {

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  const auto upper = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), upper, values.end());
  if (values.size() % 2) return *upper;
  // After nth_element everything before `upper` is no larger: the lower middle is their maximum.
  return 0.5 * (*std::max_element(values.begin(), upper) + *upper);
}

}  // namespace rose::core
