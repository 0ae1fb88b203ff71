#include "rose/model/weights_file.h"

#include <caffe2/serialize/inline_container.h>

#include <fstream>

#include "rose/data/error.h"
#include "rose/data/pickled_tensors.h"
#include "rose/model/checkpoint.h"
#include "rose/model/module_provenance.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

torch::Dtype storage_dtype(const fs::path& path, const std::string& storage_type) {
  if (storage_type == "FloatStorage") return torch::kFloat;
  if (storage_type == "HalfStorage") return torch::kHalf;
  if (storage_type == "DoubleStorage") return torch::kDouble;
  if (storage_type == "BFloat16Storage") return torch::kBFloat16;
  if (storage_type == "LongStorage") return torch::kLong;
  if (storage_type == "IntStorage") return torch::kInt;
  if (storage_type == "ShortStorage") return torch::kShort;
  if (storage_type == "CharStorage") return torch::kChar;
  if (storage_type == "ByteStorage") return torch::kByte;
  if (storage_type == "BoolStorage") return torch::kBool;
  throw data::FileError(path, "unsupported tensor storage type " + storage_type);
}

bool starts_with_zip(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

// The tensors under the key that holds the weights of a training checkpoint, or all of them.
StateDict weights_of(const StateDict& all) {
  for (const char* key : {"model.", "state_dict.", "net."}) {
    StateDict under;
    const std::string prefix = key;
    for (const auto& [name, tensor] : all)
      if (name.rfind(prefix, 0) == 0) under[name.substr(prefix.size())] = tensor;
    if (!under.empty()) return under;
  }
  return all;
}

}  // namespace

StateDict read_torch_state_dict(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw data::FileError(path, "no such weights file");
  if (!starts_with_zip(path))
    throw data::FileError(
        path, "not a zip archive: PyTorch's legacy format (torch < 1.6) is not read; re-save it "
              "once with: python3 -c \"import torch; torch.save(torch.load('" +
                  path.string() + "', map_location='cpu'), '" + path.string() + ".zip')\"");
  StateDict all;
  try {
    caffe2::serialize::PyTorchStreamReader reader(path.string());
    const auto [pickle_data, pickle_size] = reader.getRecord("data.pkl");
    const std::string pickle(static_cast<const char*>(pickle_data.get()), pickle_size);
    for (const auto& [name, described] : data::parse_pickled_tensors(path, pickle)) {
      const std::string record = "data/" + described.storage_key;
      if (!reader.hasRecord(record))
        throw data::FileError(path, "tensor " + name + " refers to a missing record " + record);
      const torch::Dtype dtype = storage_dtype(path, described.storage_type);
      auto [storage_data, storage_size] = reader.getRecord(record);
      const int64_t element = static_cast<int64_t>(c10::elementSize(dtype));
      const int64_t elements = static_cast<int64_t>(storage_size) / element;
      // The view must lie inside its storage: the largest reachable index.
      int64_t last = described.storage_offset;
      bool empty = false;
      bool fits = described.sizes.size() == described.strides.size() && last >= 0;
      for (std::size_t d = 0; fits && d < described.sizes.size(); ++d) {
        int64_t reach = 0;
        empty = empty || described.sizes[d] == 0;
        if (described.sizes[d] < 0 || described.strides[d] < 0 ||
            __builtin_mul_overflow(std::max<int64_t>(described.sizes[d] - 1, 0),
                                   described.strides[d], &reach) ||
            __builtin_add_overflow(last, reach, &last))
          fits = false;
      }
      if (!fits || (!empty && last >= elements))
        throw data::FileError(path, "tensor " + name + " does not fit in its storage record " +
                                        record);
      torch::Tensor storage = torch::from_blob(storage_data.get(), {elements}, dtype).clone();
      torch::Tensor tensor =
          storage.as_strided(described.sizes, described.strides, described.storage_offset).clone();
      if (tensor.is_floating_point() && dtype != torch::kFloat) tensor = tensor.to(torch::kFloat);
      all[name] = tensor;
    }
  } catch (const c10::Error& error) {
    throw data::FileError(path, std::string("not a readable PyTorch archive: ") +
                                    error.what_without_backtrace());
  } catch (const std::bad_alloc&) {
    throw data::FileError(path, "an archive record declares more data than can be held");
  }
  return weights_of(all);
}

bool is_toolkit_checkpoint(const fs::path& path) {
  try {
    caffe2::serialize::PyTorchStreamReader reader(path.string());
    // A LibTorch archive (the .ckpt) holds constants and a model, torch.save a bare data.pkl.
    return !reader.hasRecord("data.pkl") || reader.hasRecord("constants.pkl");
  } catch (const c10::Error&) {
    return false;  // not a zip: read_torch_state_dict says what it is
  }
}

WeightsFile read_weights_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw data::FileError(path, "no such weights file");
  WeightsFile file;
  if (is_toolkit_checkpoint(path)) {
    Checkpoint checkpoint = load_checkpoint(path);
    file.weights = std::move(checkpoint.weights);
    file.network = checkpoint.network;
    file.config = checkpoint.config;
    file.modules = recorded_provenance(checkpoint.training, checkpoint.config);
    try {
      file.exposure = data::training_exposure_from_json(checkpoint.training.value("seen", nlohmann::json()));
    } catch (const std::exception& error) {
      throw data::FileError(path, std::string("its record of the samples it trained on: ") +
                                      error.what());
    }
    return file;
  }
  file.weights = read_torch_state_dict(path);
  return file;
}

}  // namespace rose::model
