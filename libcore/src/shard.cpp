#include "rose/core/shard.h"

#include "rose/core/error.h"
#include "rose/core/setting_text.h"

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

std::optional<Shard> Shard::from_text(const std::string& text) {
  constexpr int kMostShards = 999999;
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  const std::optional<int> index = whole_number<int>(text.substr(0, slash));
  const std::optional<int> count = whole_number<int>(text.substr(slash + 1));
  if (!index || !count || *index < 0 || *count < 1 || *count > kMostShards || *index >= *count)
    return std::nullopt;
  return Shard{*index, *count};
}

}  // namespace rose::core
