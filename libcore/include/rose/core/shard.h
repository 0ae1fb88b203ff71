#pragma once

// One share of a batch job split over N processes (--shard i/N), each on its own copy of the
// catalog. Which items a shard takes follows from a hash of each item's identity (what it is,
// never a catalog's row id or a list position), so catalogs indexed separately split the same
// work the same way, and the N shards together take every item exactly once.

#include <cstdint>
#include <optional>
#include <string>

namespace rose::core {

struct Shard {
  int index = 0;  // i
  int count = 1;  // N

  // Throws UsageError unless 0 <= index < count.
  void require_valid() const;
  // Whether the item with this identity hash is this shard's.
  bool takes(std::uint64_t identity) const;
  // "i/N", as the option is written and runs record it.
  std::string text() const;
  // "i/N" as a Shard (0 <= i < N, N at most 999999); nullopt for any other text.
  static std::optional<Shard> from_text(const std::string& text);
};

}  // namespace rose::core
