// The checkpoint's container: what is written reads back, and a damaged, cut, padded or crafted
// file is refused by name before anything it declares is allocated.

#include "rose/data/tensor_container.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstring>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::data {
namespace {

using nlohmann::json;

std::vector<TensorToWrite> two_tensors(const std::vector<float>& a,
                                       const std::vector<std::int64_t>& b) {
  TensorToWrite first{{"weights", "conv.weight", "float32", {2, 3}}, a.data()};
  TensorToWrite second{{"optimizer", "conv.weight", "int64", {static_cast<std::int64_t>(b.size())}},
                       b.data()};
  return {first, second};
}

// Reads `path` into buffers the test owns; `allocated` counts the bytes asked for.
json read_into(const std::filesystem::path& path, std::map<std::string, std::string>& buffers,
               std::uint64_t* allocated = nullptr) {
  return read_tensor_container(path, [&](const ContainedTensor& tensor) -> void* {
    if (allocated) *allocated += tensor.bytes;
    std::string& buffer = buffers[tensor.group + "/" + tensor.name];
    buffer.resize(tensor.bytes);
    return buffer.data();
  });
}

void expect_refused(const std::filesystem::path& path, const std::string& words) {
  std::map<std::string, std::string> buffers;
  try {
    read_into(path, buffers);
    ADD_FAILURE() << path << " was read";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
  }
}

// The header of a written file, replaced by `header` (the sizes and the hash left as they are).
std::string with_header(const std::string& file, const std::string& header) {
  std::uint64_t size = header.size();
  std::string bytes = file.substr(0, 16);
  bytes.append(reinterpret_cast<const char*>(&size), 8);
  return bytes + header + std::string(256, '\0') + file.substr(file.size() - 16);
}

TEST(TensorContainer, WhatIsWrittenReadsBack) {
  testing::TemporaryFolder folder;
  const std::vector<float> a = {1, 2, 3, 4, 5, 6.5f};
  const std::vector<std::int64_t> b = {7, -8, 9};
  write_tensor_container(folder / "a.ckpt", {{"network", "rose"}}, two_tensors(a, b));
  EXPECT_TRUE(is_tensor_container(folder / "a.ckpt"));
  std::map<std::string, std::string> buffers;
  const json content = read_into(folder / "a.ckpt", buffers);
  EXPECT_EQ(content, (json{{"network", "rose"}}));
  ASSERT_EQ(buffers.size(), 2u);
  EXPECT_EQ(std::memcmp(buffers["weights/conv.weight"].data(), a.data(), 24), 0);
  EXPECT_EQ(std::memcmp(buffers["optimizer/conv.weight"].data(), b.data(), 24), 0);
  // Every tensor starts on a 64-byte boundary; nothing stays behind in the folder.
  EXPECT_EQ(std::filesystem::file_size(folder / "a.ckpt") % 64, 16u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(TensorContainer, DamagedCutOrLongerFilesAreRefusedByName) {
  testing::TemporaryFolder folder;
  const std::vector<float> a(6, 1.0f);
  const std::vector<std::int64_t> b = {1, 2, 3};
  write_tensor_container(folder / "a.ckpt", json::object(), two_tensors(a, b));
  const std::string good = testing::read_bytes(folder / "a.ckpt");

  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x20;  // in the tensors: the header still reads
  testing::write_bytes(folder / "flipped.ckpt", flipped);
  expect_refused(folder / "flipped.ckpt", "does not match its hash");
  std::string header_flipped = good;
  header_flipped[40] ^= 0x01;  // in the header's text: the hash covers it too
  testing::write_bytes(folder / "header.ckpt", header_flipped);
  std::map<std::string, std::string> unused;
  EXPECT_THROW(read_into(folder / "header.ckpt", unused), core::FileError);
  for (std::size_t cut : {std::size_t{4}, std::size_t{30}, good.size() / 2, good.size() - 1}) {
    testing::write_bytes(folder / "cut.ckpt", good.substr(0, cut));
    expect_refused(folder / "cut.ckpt", "cut short");
  }
  testing::write_bytes(folder / "long.ckpt", good + "extra");
  expect_refused(folder / "long.ckpt", "longer than its header declares");
  testing::write_bytes(folder / "other.ckpt", "PK\x03\x04 a zip, not a checkpoint");
  expect_refused(folder / "other.ckpt", "not a rose checkpoint file");
  EXPECT_FALSE(is_tensor_container(folder / "other.ckpt"));
}

TEST(TensorContainer, DeclaredSizesAreCheckedBeforeAnythingIsAllocated) {
  testing::TemporaryFolder folder;
  const std::vector<float> a(6, 1.0f);
  const std::vector<std::int64_t> b = {1};
  write_tensor_container(folder / "a.ckpt", json::object(), two_tensors(a, b));
  const std::string good = testing::read_bytes(folder / "a.ckpt");
  const auto header = [](const std::string& dtype, const json& shape) {
    return json{
        {"content", json::object()},
        {"tensors", {{{"group", "weights"}, {"name", "w"}, {"dtype", dtype}, {"shape", shape}}}}}
        .dump();
  };
  const std::vector<std::pair<std::string, std::string>> crafted = {
      {header("float32", {1000000, 1000000}), "runs past the end of the file"},
      {header("float32", {4611686018427387904LL, 4}), "more bytes than a file can hold"},
      // 2^64 - 2 bytes: with its padding the sum wraps to almost nothing unless each add is
      // checked.
      {header("uint8", {9223372036854775807LL, 2}), "runs past the end of the file"},
      {header("float32", {-1}), "not a non-negative integer"},
      {header("float32", {1, 1, 1, 1, 1, 1, 1, 1, 1}), "more than 8 dimensions"},
      {header("complex128", {1}), "unknown dtype"},
      {json{{"content", 1},
            {"tensors",
             {{{"group", "weights"}, {"name", "w"}, {"dtype", "int8"}, {"shape", json::array()}},
              {{"group", "weights"}, {"name", "w"}, {"dtype", "int8"}, {"shape", json::array()}}}}}
           .dump(),
       "twice"},
      {std::string(100, '[') + std::string(100, ']'), "its header: JSON nested deeper than"},
      {"[1, 2]", "lacks the content or the tensor table"},
  };
  for (const auto& [text, words] : crafted) {
    testing::write_bytes(folder / "crafted.ckpt", with_header(good, text));
    std::map<std::string, std::string> buffers;
    std::uint64_t allocated = 0;
    try {
      read_into(folder / "crafted.ckpt", buffers, &allocated);
      ADD_FAILURE() << text << " was read";
    } catch (const core::FileError& error) {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << text << "\n"
                                                                          << error.what();
    }
    EXPECT_EQ(allocated, 0u) << text;
  }
  // A header size beyond the limit, and beyond the file.
  std::string huge = good;
  const std::uint64_t declared = kMaxContainerHeaderBytes + 1;
  std::memcpy(huge.data() + 16, &declared, 8);
  testing::write_bytes(folder / "huge.ckpt", huge);
  expect_refused(folder / "huge.ckpt", "more than the limit");
}

TEST(TensorContainer, OnlyRegularFilesAreRead) {
  testing::TemporaryFolder folder;
  expect_refused("/dev/zero", "not a regular file");
  expect_refused(folder.path(), "not a regular file");
  ASSERT_EQ(::mkfifo((folder / "pipe.ckpt").c_str(), 0600), 0);
  expect_refused(folder / "pipe.ckpt", "not a regular file");
  expect_refused(folder / "absent.ckpt", "file does not exist");
}

TEST(TensorContainer, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  testing::TemporaryFolder folder;
  const std::vector<float> small(6, 1.0f), large(1 << 20, 2.0f);
  const std::vector<std::int64_t> b = {1};
  write_tensor_container(folder / "a.ckpt", {{"n", 1}}, two_tensors(small, b));
  const std::string before = testing::read_bytes(folder / "a.ckpt");
  std::vector<TensorToWrite> big = two_tensors(large, b);
  big[0].description.shape = {1 << 20};
  {
    const testing::FileSizeLimit full(1 << 16);
    try {
      write_tensor_container(folder / "a.ckpt", {{"n", 2}}, big);
      ADD_FAILURE() << "a write beyond the file size limit succeeded";
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), folder / "a.ckpt");
      EXPECT_NE(std::string(error.what()).find("cannot write"), std::string::npos) << error.what();
    }
  }
  EXPECT_EQ(testing::read_bytes(folder / "a.ckpt"), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()),
                          std::filesystem::directory_iterator()),
            1);
  std::vector<TensorToWrite> unknown = two_tensors(small, b);
  unknown[0].description.dtype = "complex64";
  EXPECT_THROW(write_tensor_container(folder / "a.ckpt", {{"n", 3}}, unknown), core::FileError);
  EXPECT_EQ(testing::read_bytes(folder / "a.ckpt"), before);
}

}  // namespace
}  // namespace rose::data
