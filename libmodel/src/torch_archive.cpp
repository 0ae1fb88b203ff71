#include "torch_archive.h"

#include <caffe2/serialize/inline_container.h>

#include <fstream>
#include <map>

#include "rose/core/error.h"
#include "rose/core/regular_file.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kZip32Unknown = 0xFFFFFFFFu;
constexpr std::size_t kMaxEntries = 1'000'000;
constexpr std::uint64_t kEndRecordBytes = 22;

std::uint64_t little_endian(const std::string& bytes, std::size_t at, int count) {
  std::uint64_t value = 0;
  for (int i = count - 1; i >= 0; --i)
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}

std::string read_at(const fs::path& path, std::uint64_t offset, std::uint64_t count) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(count, '\0');
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(in.gcount()) != count)
    throw core::FileError(path, "cut short: its zip directory runs past the end of the file");
  return bytes;
}

// The records nothing here reads, which torch.jit.save compresses: TorchScript code, its debug
// tables and extra files. Every other record (the pickle, the tensor storages, and whatever the
// stream reader opens by itself: version, .data/version, byteorder, ...) is checked.
bool is_code_record(const std::string& name) {
  const std::size_t slash = name.find('/');
  const std::string inside = slash == std::string::npos ? name : name.substr(slash + 1);
  const auto ends_with = [&](const std::string& suffix) {
    return inside.size() >= suffix.size() &&
           inside.compare(inside.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return inside.rfind("code/", 0) == 0 || inside.rfind(".data/ts_code/", 0) == 0 ||
         inside.rfind("extra/", 0) == 0 || ends_with(".debug_pkl");
}

// Tensors a state dict may hold: a ViT-L RoSe has about 1,100, with its optimizer state 3,300.
constexpr std::size_t kMaxTensors = 100'000;
// What the tensors may add up to against the file: float16 storages double in float32, and a
// few tied weights name one storage twice. Views that each read a whole storage again (1,024
// names of one 10 MB storage) are refused.
constexpr std::uint64_t kMaxTensorBytesPerFileByte = 4;

// The zip directory, checked against the file: see the header.
void check_zip_directory(const fs::path& path, std::uint64_t size) {
  const std::uint64_t tail_size = std::min<std::uint64_t>(size, kEndRecordBytes + 0xFFFF);
  const std::string tail = read_at(path, size - tail_size, tail_size);
  std::size_t end = std::string::npos;
  for (std::size_t at = tail.size() >= kEndRecordBytes ? tail.size() - kEndRecordBytes + 1 : 0;
       at-- > 0;)
    if (tail.compare(at, 4, "PK\x05\x06") == 0) {
      end = at;
      break;
    }
  if (end == std::string::npos) throw core::FileError(path, "not a zip archive (no zip directory)");
  std::uint64_t entries = little_endian(tail, end + 10, 2);
  std::uint64_t directory_size = little_endian(tail, end + 12, 4);
  std::uint64_t directory_offset = little_endian(tail, end + 16, 4);
  if (entries == 0xFFFF || directory_size == kZip32Unknown || directory_offset == kZip32Unknown) {
    if (end < 20 || tail.compare(end - 20, 4, "PK\x06\x07") != 0)
      throw core::FileError(path, "corrupt zip archive (no zip64 directory locator)");
    const std::uint64_t record_offset = little_endian(tail, end - 20 + 8, 8);
    if (record_offset > size || size - record_offset < 56)
      throw core::FileError(path,
                            "corrupt zip archive (its zip64 directory lies outside the file)");
    const std::string record = read_at(path, record_offset, 56);
    if (record.compare(0, 4, "PK\x06\x06") != 0)
      throw core::FileError(path, "corrupt zip archive (no zip64 directory record)");
    entries = little_endian(record, 32, 8);
    directory_size = little_endian(record, 40, 8);
    directory_offset = little_endian(record, 48, 8);
  }
  if (directory_offset > size || directory_size > size - directory_offset)
    throw core::FileError(path, "corrupt zip archive (its directory lies outside the file)");
  if (entries > kMaxEntries)
    throw core::FileError(path, "its zip directory lists more than " + std::to_string(kMaxEntries) +
                                    " entries (the limit)");
  const std::string directory = read_at(path, directory_offset, directory_size);
  std::uint64_t total = 0;
  std::size_t at = 0;
  for (std::uint64_t entry = 0; entry < entries; ++entry) {
    if (directory.size() - at < 46 || directory.compare(at, 4, "PK\x01\x02") != 0)
      throw core::FileError(path, "corrupt zip archive (a directory entry is cut short)");
    const std::uint64_t method = little_endian(directory, at + 10, 2);
    std::uint64_t compressed = little_endian(directory, at + 20, 4);
    std::uint64_t stored = little_endian(directory, at + 24, 4);
    const std::size_t name_size = little_endian(directory, at + 28, 2);
    const std::size_t extra_size = little_endian(directory, at + 30, 2);
    const std::size_t comment_size = little_endian(directory, at + 32, 2);
    std::uint64_t local = little_endian(directory, at + 42, 4);
    if (directory.size() - at - 46 < name_size + extra_size + comment_size)
      throw core::FileError(path, "corrupt zip archive (a directory entry is cut short)");
    const std::string name = directory.substr(at + 46, name_size);
    // zip64 sizes: in the extra field, in this order, for the fields marked unknown.
    for (std::size_t field = at + 46 + name_size; field + 4 <= at + 46 + name_size + extra_size;) {
      const std::uint64_t id = little_endian(directory, field, 2);
      const std::size_t length = little_endian(directory, field + 2, 2);
      std::size_t value = field + 4;
      const std::size_t limit = std::min(value + length, at + 46 + name_size + extra_size);
      if (id == 1) {
        for (std::uint64_t* target : {&stored, &compressed, &local})
          if (*target == kZip32Unknown && value + 8 <= limit) {
            *target = little_endian(directory, value, 8);
            value += 8;
          }
      }
      field += 4 + length;
    }
    if (is_code_record(name)) {
      // Code and debug records (compressed by torch.jit.save) are never read here.
      at += 46 + name_size + extra_size + comment_size;
      continue;
    }
    if (method != 0)
      throw core::FileError(path,
                            "its zip entry " + name +
                                " is compressed; torch.save stores "
                                "its data uncompressed (a compressed record may be a zip bomb)");
    if (compressed != stored || local > size || stored > size - local)
      throw core::FileError(path, "its zip entry " + name + " declares " + std::to_string(stored) +
                                      " bytes, more than the file holds");
    if (__builtin_add_overflow(total, stored, &total) || total > size)
      throw core::FileError(path, "its zip entries declare more bytes than the file holds");
    at += 46 + name_size + extra_size + comment_size;
  }
}

torch::Dtype storage_dtype(const fs::path& path, const std::string& storage_type) {
  static const std::vector<std::pair<std::string, torch::Dtype>> types = {
      {"FloatStorage", torch::kFloat},   {"HalfStorage", torch::kHalf},
      {"DoubleStorage", torch::kDouble}, {"BFloat16Storage", torch::kBFloat16},
      {"LongStorage", torch::kLong},     {"IntStorage", torch::kInt},
      {"ShortStorage", torch::kShort},   {"CharStorage", torch::kChar},
      {"ByteStorage", torch::kByte},     {"BoolStorage", torch::kBool}};
  for (const auto& [name, dtype] : types)
    if (name == storage_type) return dtype;
  throw core::FileError(path, "unsupported tensor storage type " + storage_type);
}

}  // namespace

bool starts_with_zip(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

TorchArchive::TorchArchive(const fs::path& path) : path_(path) {
  const std::uint64_t size = core::regular_file_size(path, "weights");
  file_size_ = size;
  check_zip_directory(path, size);
  try {
    reader_ = std::make_unique<caffe2::serialize::PyTorchStreamReader>(path.string());
  } catch (const c10::Error& error) {
    throw core::FileError(
        path, std::string("not a readable PyTorch archive: ") + error.what_without_backtrace());
  }
}

TorchArchive::~TorchArchive() = default;

bool TorchArchive::has_record(const std::string& name) const { return reader_->hasRecord(name); }

std::string TorchArchive::record(const std::string& name) const {
  if (!reader_->hasRecord(name)) throw core::FileError(path_, "the archive has no record " + name);
  try {
    const auto [bytes, size] = reader_->getRecord(name);
    return std::string(static_cast<const char*>(bytes.get()), size);
  } catch (const c10::Error& error) {
    throw core::FileError(path_,
                          "cannot read its record " + name + ": " + error.what_without_backtrace());
  }
}

bool TorchArchive::carries_code() const {
  for (const std::string& name : reader_->getAllRecords())
    if (name == "constants.pkl" || name.rfind("code/", 0) == 0) return true;
  return false;
}

StateDict TorchArchive::tensors(const data::PickledTensorIndex& index) const {
  if (index.size() > kMaxTensors)
    throw core::FileError(path_, "it holds " + std::to_string(index.size()) +
                                     " tensors, more than " + std::to_string(kMaxTensors) +
                                     " (the limit of a state dict)");
  StateDict all;
  // Each storage record read once, however many tensors view it.
  std::map<std::string, std::tuple<at::DataPtr, std::size_t>> records;
  std::uint64_t produced = 0;
  for (const auto& [name, described] : index) {
    const std::string record_name = "data/" + described.storage_key;
    if (!reader_->hasRecord(record_name))
      throw core::FileError(path_, "tensor " + name + " refers to a missing record " + record_name);
    const torch::Dtype dtype = storage_dtype(path_, described.storage_type);
    const int64_t element = static_cast<int64_t>(c10::elementSize(dtype));
    // The view must lie inside its storage (the largest reachable index) and hold no more
    // elements than it.
    auto record = records.find(record_name);
    if (record == records.end()) {
      try {
        record = records.emplace(record_name, reader_->getRecord(record_name)).first;
      } catch (const c10::Error& error) {
        throw core::FileError(
            path_, "cannot read its record " + record_name + ": " + error.what_without_backtrace());
      }
    }
    const at::DataPtr& bytes = std::get<0>(record->second);
    const std::size_t size = std::get<1>(record->second);
    const int64_t elements = static_cast<int64_t>(size) / element;
    int64_t last = described.storage_offset;
    int64_t count = 1;
    bool fits = described.sizes.size() == described.strides.size() && last >= 0;
    for (std::size_t d = 0; fits && d < described.sizes.size(); ++d) {
      int64_t reach = 0;
      if (described.sizes[d] < 0 || described.strides[d] < 0 ||
          __builtin_mul_overflow(std::max<int64_t>(described.sizes[d] - 1, 0), described.strides[d],
                                 &reach) ||
          __builtin_add_overflow(last, reach, &last) ||
          __builtin_mul_overflow(count, described.sizes[d], &count))
        fits = false;
    }
    if (!fits || (count > 0 && (last >= elements || count > elements)))
      throw core::FileError(
          path_, "tensor " + name + " does not fit in its storage record " + record_name);
    const std::uint64_t output_element = std::max<int64_t>(element, 4);  // floats become float32
    if (__builtin_add_overflow(produced, static_cast<std::uint64_t>(count) * output_element,
                               &produced) ||
        produced > kMaxTensorBytesPerFileByte * file_size_ + (1u << 20))
      throw core::FileError(path_, "its tensors view more than " +
                                       std::to_string(kMaxTensorBytesPerFileByte) +
                                       " times the bytes the file holds (tensor " + name +
                                       " reads a storage again): refused before it is copied");
    // A view of the record, copied alone: the storage is not copied per tensor.
    const torch::Tensor storage = torch::from_blob(bytes.get(), {elements}, dtype);
    torch::Tensor tensor =
        storage.as_strided(described.sizes, described.strides, described.storage_offset).clone();
    if (tensor.is_floating_point() && dtype != torch::kFloat) tensor = tensor.to(torch::kFloat);
    all[name] = tensor;
  }
  return all;
}

}  // namespace rose::model
