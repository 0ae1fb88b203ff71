#pragma once

// Content hashes: XXH3 (64 bit) for checksums recorded in the catalog, SHA-256 for files users
// download (weights), the digest their publishers give.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace rose::data {

std::uint64_t hash_bytes(std::string_view bytes);
// Streams the file; throws FileError if it cannot be read.
std::uint64_t hash_file(const std::filesystem::path& path);
// 16 lowercase hex digits.
std::string hash_to_hex(std::uint64_t hash);

// 64 lowercase hex digits, as sha256sum prints them. Streams the file; throws FileError if it
// cannot be read.
std::string sha256_of_file(const std::filesystem::path& path);

}  // namespace rose::data
