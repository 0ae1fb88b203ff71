#include "rose/catalog/error_counts.h"

#include <cmath>
#include <sstream>

namespace rose::catalog {

namespace {

constexpr const char* kRegionNames[kRegionCount] = {"all", "noc",    "occ",   "fg",
                                                    "bg",  "noc-fg", "noc-bg"};

}  // namespace

ErrorCounts& ErrorCounts::operator+=(const ErrorCounts& other) {
  valid += other.valid;
  abs_error_sum += other.abs_error_sum;
  for (std::size_t i = 0; i < over.size(); ++i) over[i] += other.over[i];
  d1 += other.d1;
  return *this;
}

const char* region_name(Region region) { return kRegionNames[static_cast<int>(region)]; }

std::optional<Region> region_from_name(const std::string& name) {
  for (int i = 0; i < kRegionCount; ++i)
    if (name == kRegionNames[i]) return static_cast<Region>(i);
  return std::nullopt;
}

const char* scope_name(Scope scope) { return scope == Scope::kFilled ? "filled" : "est"; }

std::string impossible_counts(const SampleScore& score) {
  const auto number = [](double value) {
    std::ostringstream text;
    text << value;  // "0.5", "3", "-1e+300"
    return text.str();
  };
  if (score.ground_truth_pixels < 0 || score.predicted_pixels < 0 ||
      score.predicted_pixels > score.ground_truth_pixels)
    return std::to_string(score.predicted_pixels) + " predicted of " +
           std::to_string(score.ground_truth_pixels) + " ground-truth pixels";
  constexpr std::size_t kThreePixels = 3;  // kErrorThresholds[3] = 3.0, D1's absolute threshold
  for (const Scope scope : {Scope::kFilled, Scope::kEst})
    for (int r = 0; r < kRegionCount; ++r) {
      const std::optional<ErrorCounts>& counts = score.at(scope, static_cast<Region>(r));
      if (!counts) continue;
      const std::string where =
          std::string(" (") + scope_name(scope) + " " + region_name(static_cast<Region>(r)) + ")";
      if (counts->valid < 0 ||
          (static_cast<Region>(r) == Region::kAll && counts->valid > score.ground_truth_pixels))
        return std::to_string(counts->valid) + " valid pixels of " +
               std::to_string(score.ground_truth_pixels) + " with ground truth" + where;
      if (!std::isfinite(counts->abs_error_sum) || counts->abs_error_sum < 0)
        return "a sum of errors of " + number(counts->abs_error_sum) + where;
      std::int64_t previous = counts->valid;
      for (std::size_t t = 0; t < counts->over.size(); ++t) {
        if (counts->over[t] < 0 || counts->over[t] > previous)
          return std::to_string(counts->over[t]) + " pixels over " + number(kErrorThresholds[t]) +
                 " px of " + std::to_string(previous) +
                 (t == 0 ? " valid" : " over the lower threshold") + where;
        previous = counts->over[t];
      }
      if (counts->d1 < 0 || counts->d1 > counts->over[kThreePixels])
        return std::to_string(counts->d1) + " D1 outliers of " +
               std::to_string(counts->over[kThreePixels]) + " pixels over 3 px" + where;
    }
  return "";
}

}  // namespace rose::catalog
