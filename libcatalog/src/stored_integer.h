#pragma once

// SQLite integers are signed 64-bit; hashes and seeds are unsigned. They are stored bit for bit.

#include <cstdint>
#include <cstring>

namespace rose::catalog {

inline std::int64_t to_stored_integer(std::uint64_t value) {
  std::int64_t stored;
  std::memcpy(&stored, &value, sizeof stored);
  return stored;
}

inline std::uint64_t from_stored_integer(std::int64_t stored) {
  std::uint64_t value;
  std::memcpy(&value, &stored, sizeof value);
  return value;
}

}  // namespace rose::catalog
