#include "rose/catalog/error_counts.h"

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

}  // namespace rose::catalog
