#include "rose/data/tensor_container.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <set>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/core/json_text.h"
#include "rose/core/regular_file.h"

namespace rose::data {

namespace fs = std::filesystem;

namespace {

constexpr char kContainerMagic[8] = {'R', 'O', 'S', 'E', 'C', 'K', 'P', 'T'};
constexpr char kEndMagic[8] = {'R', 'O', 'S', 'E', '-', 'E', 'N', 'D'};
constexpr std::uint32_t kVersion = 1;
constexpr std::uint64_t kPrefixBytes = 24;   // magic, version, reserved, header size
constexpr std::uint64_t kTrailerBytes = 16;  // hash, end magic
constexpr std::uint64_t kAlignment = 64;

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the container is little-endian");

std::uint64_t padding_for(std::uint64_t size) {
  return (kAlignment - size % kAlignment) % kAlignment;
}

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

// Writes and hashes; every failure names the file and the system's reason (a full disk).
class HashingWriter {
 public:
  HashingWriter(const fs::path& destination, const fs::path& temporary)
      : destination_(destination), file_(std::fopen(temporary.c_str(), "wb"), &std::fclose) {
    if (!file_) fail("cannot create the temporary file");
  }

  void write(const void* bytes, std::size_t size) {
    if (size == 0) return;
    if (std::fwrite(bytes, 1, size, file_.get()) != size) fail("cannot write");
    hash_.update(bytes, size);
  }
  void pad(std::uint64_t count) {
    static const char zeros[kAlignment] = {};
    write(zeros, count);
  }
  void finish() {
    const std::uint64_t digest = hash_.digest();
    if (std::fwrite(&digest, 1, 8, file_.get()) != 8 ||
        std::fwrite(kEndMagic, 1, 8, file_.get()) != 8)
      fail("cannot write");
    if (std::fflush(file_.get()) != 0) fail("cannot write");
    std::FILE* file = file_.release();
    if (std::fclose(file) != 0) fail("cannot write");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw core::FileError(destination_, what + ": " + std::strerror(errno));
  }

  const fs::path& destination_;
  File file_;
  core::StreamingHash hash_;
};

// Reads from the start to the end, hashing everything it reads.
class HashingReader {
 public:
  HashingReader(const fs::path& path, std::uint64_t size)
      : path_(path), size_(size), file_(std::fopen(path.c_str(), "rb"), &std::fclose) {
    if (!file_)
      throw core::UnreadableError(path, std::string("cannot open: ") + std::strerror(errno));
  }

  void read(void* into, std::uint64_t count, const std::string& what) {
    if (count > size_ - position_)
      throw core::FileError(path_, "cut short: " + what + " runs past the end of the file");
    if (count > 0 && std::fread(into, 1, count, file_.get()) != count)
      throw core::UnreadableError(path_, "read error in " + what);
    hash_.update(into, count);
    position_ += count;
  }
  void skip(std::uint64_t count, const std::string& what) {
    char buffer[kAlignment];
    if (count > sizeof buffer) throw core::FileError(path_, "corrupt padding after " + what);
    read(buffer, count, what);
  }
  std::uint64_t digest() const { return hash_.digest(); }

 private:
  const fs::path& path_;
  std::uint64_t size_;
  std::uint64_t position_ = 0;
  File file_;
  core::StreamingHash hash_;
};

nlohmann::json describe(const ContainedTensor& tensor) {
  return {{"group", tensor.group},
          {"name", tensor.name},
          {"dtype", tensor.dtype},
          {"shape", tensor.shape}};
}

// A table entry, checked whole: its fields, its dtype, its dimensions and its size in bytes.
ContainedTensor described_tensor(const fs::path& path, const nlohmann::json& entry,
                                 std::size_t index) {
  const std::string where = "tensor " + std::to_string(index) + " of the header";
  if (!entry.is_object() || !entry.contains("group") || !entry["group"].is_string() ||
      !entry.contains("name") || !entry["name"].is_string() || !entry.contains("dtype") ||
      !entry["dtype"].is_string() || !entry.contains("shape") || !entry["shape"].is_array())
    throw core::FileError(path, where + " lacks a group, name, dtype or shape");
  ContainedTensor tensor;
  tensor.group = entry["group"].get<std::string>();
  tensor.name = entry["name"].get<std::string>();
  tensor.dtype = entry["dtype"].get<std::string>();
  const std::size_t element = contained_element_size(tensor.dtype);
  if (element == 0)
    throw core::FileError(path, where + " has the unknown dtype '" + tensor.dtype + "'");
  if (entry["shape"].size() > kMaxContainedDimensions)
    throw core::FileError(
        path, where + " has more than " + std::to_string(kMaxContainedDimensions) + " dimensions");
  std::uint64_t bytes = element;
  for (const nlohmann::json& extent : entry["shape"]) {
    if (!extent.is_number_integer() || extent.get<std::int64_t>() < 0)
      throw core::FileError(path, where + " has an extent that is not a non-negative integer");
    const auto value = extent.get<std::int64_t>();
    tensor.shape.push_back(value);
    if (__builtin_mul_overflow(bytes, static_cast<std::uint64_t>(value), &bytes))
      throw core::FileError(path, where + " declares more bytes than a file can hold");
  }
  tensor.bytes = bytes;
  return tensor;
}

}  // namespace

std::size_t contained_element_size(const std::string& dtype) {
  static const std::map<std::string, std::size_t> sizes = {
      {"float32", 4}, {"float16", 2}, {"bfloat16", 2}, {"float64", 8}, {"int64", 8},
      {"int32", 4},   {"int16", 2},   {"int8", 1},     {"uint8", 1},   {"bool", 1}};
  const auto it = sizes.find(dtype);
  return it == sizes.end() ? 0 : it->second;
}

void write_tensor_container(const fs::path& path, const nlohmann::json& content,
                            const std::vector<TensorToWrite>& tensors) {
  nlohmann::json table = nlohmann::json::array();
  std::vector<std::uint64_t> sizes;
  for (const TensorToWrite& tensor : tensors) {
    ContainedTensor described = tensor.description;
    std::uint64_t bytes = contained_element_size(described.dtype);
    if (bytes == 0) throw core::FileError(path, "cannot store the dtype '" + described.dtype + "'");
    for (const std::int64_t extent : described.shape) bytes *= static_cast<std::uint64_t>(extent);
    sizes.push_back(bytes);
    table.push_back(describe(described));
  }
  const std::string header = nlohmann::json{{"content", content}, {"tensors", table}}.dump();
  core::write_atomically(path, [&](const fs::path& temporary) {
    HashingWriter writer(path, temporary);
    const std::uint32_t version = kVersion, reserved = 0;
    const std::uint64_t header_size = header.size();
    writer.write(kContainerMagic, 8);
    writer.write(&version, 4);
    writer.write(&reserved, 4);
    writer.write(&header_size, 8);
    writer.write(header.data(), header.size());
    writer.pad(padding_for(kPrefixBytes + header.size()));
    for (std::size_t i = 0; i < tensors.size(); ++i) {
      writer.write(tensors[i].data, sizes[i]);
      writer.pad(padding_for(sizes[i]));
    }
    writer.finish();
  });
}

bool is_tensor_container(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  File file(std::fopen(path.c_str(), "rb"), &std::fclose);
  char magic[8] = {};
  return file && std::fread(magic, 1, 8, file.get()) == 8 &&
         std::memcmp(magic, kContainerMagic, 8) == 0;
}

namespace {

// What the header declares, checked: its sizes, the limits, and the file's size exactly what it
// declares. The reader is left after the header's own bytes.
struct CheckedHeader {
  nlohmann::json content;
  std::vector<ContainedTensor> tensors;
  std::uint64_t header_size = 0;
};

CheckedHeader read_checked_header(const fs::path& path, HashingReader& reader, std::uint64_t size) {
  char magic[8];
  std::uint32_t version = 0, reserved = 0;
  std::uint64_t header_size = 0;
  reader.read(magic, 8, "the file's signature");
  if (std::memcmp(magic, kContainerMagic, 8) != 0)
    throw core::FileError(path, "not a rose checkpoint file");
  reader.read(&version, 4, "the format version");
  reader.read(&reserved, 4, "the format version");
  if (version > kVersion)
    throw core::FileError(path, "format version " + std::to_string(version) +
                                    " is newer than this toolkit reads; update the toolkit");
  reader.read(&header_size, 8, "the header size");
  if (header_size > kMaxContainerHeaderBytes)
    throw core::FileError(path, "its header declares " + std::to_string(header_size) +
                                    " bytes, more than the limit of " +
                                    std::to_string(kMaxContainerHeaderBytes));
  if (header_size > size - kPrefixBytes)
    throw core::FileError(path, "cut short: the header runs past the end of the file");
  std::string text(header_size, '\0');
  reader.read(text.data(), header_size, "the header");
  const nlohmann::json header = core::parse_json(text, path, "its header");
  if (!header.is_object() || !header.contains("tensors") || !header["tensors"].is_array() ||
      !header.contains("content"))
    throw core::FileError(path, "its header lacks the content or the tensor table");
  const nlohmann::json& table = header["tensors"];
  if (table.size() > kMaxContainedTensors)
    throw core::FileError(
        path, "its header lists more than " + std::to_string(kMaxContainedTensors) + " tensors");

  // Every size is checked against the file's before anything is allocated.
  std::vector<ContainedTensor> tensors;
  std::set<std::pair<std::string, std::string>> names;
  std::uint64_t expected = kPrefixBytes + header_size + padding_for(kPrefixBytes + header_size);
  for (std::size_t i = 0; i < table.size(); ++i) {
    tensors.push_back(described_tensor(path, table[i], i));
    const ContainedTensor& tensor = tensors.back();
    if (!names.insert({tensor.group, tensor.name}).second)
      throw core::FileError(
          path, "its header lists the tensor " + tensor.group + "/" + tensor.name + " twice");
    // Each sum checked: a shape of [2^63 - 1, 2] bytes plus its padding wraps to almost nothing.
    std::uint64_t padded = 0;
    if (__builtin_add_overflow(tensor.bytes, padding_for(tensor.bytes), &padded) ||
        __builtin_add_overflow(expected, padded, &expected) || expected > size)
      throw core::FileError(
          path, "cut short: the tensor " + tensor.name + " runs past the end of the file");
  }
  expected += kTrailerBytes;
  if (expected != size)
    throw core::FileError(path, size < expected
                                    ? "cut short: the file ends before its last bytes"
                                    : "the file is longer than its header declares (" +
                                          std::to_string(size - expected) + " bytes more)");
  return {std::move(header["content"]), std::move(tensors), header_size};
}

}  // namespace

nlohmann::json read_tensor_container_content(const fs::path& path) {
  const std::uint64_t size = core::regular_file_size(path);
  HashingReader reader(path, size);
  return read_checked_header(path, reader, size).content;
}

nlohmann::json read_tensor_container(
    const fs::path& path, const std::function<void*(const ContainedTensor&)>& destination) {
  const std::uint64_t size = core::regular_file_size(path);
  HashingReader reader(path, size);
  CheckedHeader checked = read_checked_header(path, reader, size);
  reader.skip(padding_for(kPrefixBytes + checked.header_size), "the header");
  for (const ContainedTensor& tensor : checked.tensors) {
    void* into = destination(tensor);
    reader.read(into, tensor.bytes, "the tensor " + tensor.name);
    reader.skip(padding_for(tensor.bytes), "the tensor " + tensor.name);
  }
  const std::uint64_t computed = reader.digest();
  std::uint64_t recorded = 0;
  char end[8];
  reader.read(&recorded, 8, "the hash");
  reader.read(end, 8, "the hash");
  if (std::memcmp(end, kEndMagic, 8) != 0)
    throw core::FileError(path, "cut short or damaged: no end mark");
  if (computed != recorded)
    throw core::FileError(path, "its content does not match its hash " +
                                    core::hash_to_hex(recorded) + " (a damaged or altered file)");
  return std::move(checked.content);
}

}  // namespace rose::data
