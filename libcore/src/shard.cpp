#include "rose/core/shard.h"

#include "rose/core/error.h"

namespace rose::core {

void Shard::require_valid() const {
  if (count < 1 || index < 0 || index >= count)
    throw UsageError("--shard must be i/N with 0 <= i < N");
}

bool Shard::takes(std::uint64_t identity) const {
  if (count <= 1) return true;
  return identity % static_cast<std::uint64_t>(count) == static_cast<std::uint64_t>(index);
}

std::string Shard::text() const { return std::to_string(index) + "/" + std::to_string(count); }

}  // namespace rose::core
