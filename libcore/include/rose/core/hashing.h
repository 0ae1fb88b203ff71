#pragma once

// Content hashes: XXH3 (64 bit) for checksums recorded in the catalog, SHA-256 for files users
// download (weights), the digest their publishers give.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace rose::core {

std::uint64_t hash_bytes(std::string_view bytes);

// XXH3 (64 bit) of bytes given piece by piece: equal to hash_bytes of their concatenation.
class StreamingHash {
 public:
  StreamingHash();
  ~StreamingHash();
  StreamingHash(const StreamingHash&) = delete;
  StreamingHash& operator=(const StreamingHash&) = delete;

  void update(const void* bytes, std::size_t size);
  std::uint64_t digest() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Streams the file; throws FileError if it cannot be read.
std::uint64_t hash_file(const std::filesystem::path& path);
// 16 lowercase hex digits.
std::string hash_to_hex(std::uint64_t hash);

// 64 lowercase hex digits, as sha256sum prints them. Streams the file; throws FileError if it
// cannot be read.
std::string sha256_of_file(const std::filesystem::path& path);

}  // namespace rose::core
