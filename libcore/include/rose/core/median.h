#pragma once

// The median the tools report (consistency scores, latencies): of an even count, the mean of the
// two middle values; of none, nothing. NaNs are the caller's to leave out.

#include <optional>
#include <vector>

namespace rose::core {

std::optional<double> median(std::vector<double> values);

}  // namespace rose::core
