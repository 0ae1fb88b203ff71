#pragma once

// The toolkit's file of named tensors and a JSON description: the format of its checkpoints
// (rose/model/checkpoint.h). It is data only: reading one runs nothing, and a reader allocates
// nothing the file does not hold, since every declared size is checked against the file's own
// size before a byte is allocated.
//
// Layout (little-endian):
//   "ROSECKPT", u32 version, u32 0, u64 header size, the header (JSON), zeros to a multiple of 64;
//   each tensor's bytes in the header's order, each padded with zeros to a multiple of 64;
//   u64 XXH3 of every byte before it, "ROSE-END".
// The header is {"content": <the writer's JSON>, "tensors": [{"group", "name", "dtype",
// "shape"}, ...]}. The hash covers the whole file, header included.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rose::data {

struct ContainedTensor {
  std::string group;  // e.g. "weights", "optimizer"; a name is unique within its group
  std::string name;
  std::string dtype;  // "float32", "float16", "bfloat16", "float64", "int64", "int32", "int16",
                      // "int8", "uint8", "bool"
  std::vector<std::int64_t> shape;
  std::uint64_t bytes = 0;  // the elements times the dtype's size
};

// Bytes per element of `dtype`, 0 when the container does not hold that type.
std::size_t contained_element_size(const std::string& dtype);

struct TensorToWrite {
  ContainedTensor description;  // `bytes` is filled in by the writer
  const void* data = nullptr;   // contiguous, description.bytes long
};

// Limits a reader holds a file to; each refusal names the file and the limit. A RoSe ViT-L
// checkpoint with its optimizer state holds about 3,300 tensors and a header of 300 KB: a
// million empty tensors would cost minutes and gigabytes before their refusal. The header's JSON
// nests at most core::kMaxJsonDepth deep (core/json_text.h), as every JSON the toolkit reads.
inline constexpr std::uint64_t kMaxContainerHeaderBytes = 16ull << 20;
inline constexpr std::size_t kMaxContainedTensors = 100'000;
inline constexpr std::size_t kMaxContainedDimensions = 8;

// Writes the file atomically (temporary file, flushed, renamed). Throws FileError naming `path`
// when a write fails, a full disk included; the temporary is removed and an older file at `path`
// stays as it was.
void write_tensor_container(const std::filesystem::path& path, const nlohmann::json& content,
                            const std::vector<TensorToWrite>& tensors);

// Whether `path` starts as a tensor container does (it may still be damaged).
bool is_tensor_container(const std::filesystem::path& path);

// Reads the header, checks it (sizes, limits above, the file's size exactly what the header
// declares) and then, in the header's order, reads each tensor's bytes into
// `destination(tensor)`, a buffer of tensor.bytes the caller provides; finally checks the hash.
// Returns the writer's content. Throws FileError naming `path` and the problem; a file that is
// not a regular file (a FIFO, /dev/zero) is refused before it is read.
nlohmann::json read_tensor_container(
    const std::filesystem::path& path,
    const std::function<void*(const ContainedTensor&)>& destination);

// The writer's content alone, from the header, checked as read_tensor_container checks it (the
// file's size included) but without reading the tensors or the hash: for choosing among files
// (the checkpoint a run resumes from) before the one chosen is read whole, and checked whole.
nlohmann::json read_tensor_container_content(const std::filesystem::path& path);

}  // namespace rose::data
