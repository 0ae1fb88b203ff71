#include "rose/core/hashing.h"

#include <openssl/evp.h>
#include <xxhash.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include "rose/core/error.h"

namespace rose::core {

namespace {

// Hands the file to `consume` in chunks.
void stream_file(const std::filesystem::path& path,
                 const std::function<void(const char*, std::size_t)>& consume) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open for hashing");
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    consume(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw FileError(path, "read error while hashing");
}

}  // namespace

std::uint64_t hash_bytes(std::string_view bytes) { return XXH3_64bits(bytes.data(), bytes.size()); }

struct StreamingHash::State {
  std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> xxh3{XXH3_createState(),
                                                                &XXH3_freeState};
};

StreamingHash::StreamingHash() : state_(std::make_unique<State>()) {
  if (!state_->xxh3) throw std::bad_alloc();
  XXH3_64bits_reset(state_->xxh3.get());
}

StreamingHash::~StreamingHash() = default;

void StreamingHash::update(const void* bytes, std::size_t size) {
  XXH3_64bits_update(state_->xxh3.get(), bytes, size);
}

std::uint64_t StreamingHash::digest() const { return XXH3_64bits_digest(state_->xxh3.get()); }

std::uint64_t hash_file(const std::filesystem::path& path) {
  StreamingHash hash;
  stream_file(path, [&](const char* bytes, std::size_t size) { hash.update(bytes, size); });
  return hash.digest();
}

std::string hash_to_hex(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string sha256_of_file(const std::filesystem::path& path) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                  &EVP_MD_CTX_free);
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1)
    throw FileError(path, "cannot start a SHA-256 digest");
  stream_file(path, [&](const char* bytes, std::size_t size) {
    EVP_DigestUpdate(context.get(), bytes, size);
  });
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context.get(), digest, &length) != 1)
    throw FileError(path, "cannot finish its SHA-256 digest");
  std::string hex;
  char pair[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(pair, sizeof pair, "%02x", digest[i]);
    hex += pair;
  }
  return hex;
}

}  // namespace rose::core
