#include "rose/model/weights_file.h"

#include <fstream>

#include "rose/core/error.h"
#include "rose/data/pickled_tensors.h"
#include "rose/model/checkpoint.h"
#include "rose/model/checkpoint_export.h"
#include "rose/model/legacy_checkpoint.h"
#include "rose/model/training_record.h"
#include "torch_archive.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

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

// torch.save before 1.6 wrote a bare pickle (protocol 2: 0x80 0x02).
bool starts_with_pickle(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[2] = {};
  in.read(magic, 2);
  return in.gcount() == 2 && static_cast<unsigned char>(magic[0]) == 0x80 && magic[1] >= 2 &&
         magic[1] <= 5;
}

}  // namespace

StateDict read_torch_state_dict(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw core::FileError(path, "no such weights file");
  if (fs::is_regular_file(path, ec) && !starts_with_zip(path)) {
    if (!starts_with_pickle(path))
      throw core::FileError(path,
                            "neither a rose checkpoint nor a PyTorch archive (it starts "
                            "with neither's signature)");
    throw core::FileError(
        path,
        "PyTorch's legacy format (torch < 1.6) is not read; re-save it once with: python3 "
        "-c \"import torch; torch.save(torch.load('" +
            path.string() + "', map_location='cpu'), '" + path.string() + ".zip')\"");
  }
  const TorchArchive archive(path);
  if (archive.carries_code()) {
    refuse_legacy_checkpoint(path);
    throw core::FileError(path,
                          "a TorchScript archive, which is a program, not weights: its "
                          "code is not run here (a TorchScript predictor is given as "
                          "torchscript:FILE)");
  }
  if (!archive.has_record("data.pkl"))
    throw core::FileError(path, "not a torch.save archive (no data.pkl)");
  try {
    return weights_of(
        archive.tensors(data::parse_pickled_tensors(path, archive.record("data.pkl"))));
  } catch (const std::bad_alloc&) {
    throw core::FileError(path, "an archive record declares more data than can be held");
  }
}

WeightsFile read_weights_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw core::FileError(path, "no such weights file");
  WeightsFile file;
  if (is_toolkit_checkpoint(path)) {
    Checkpoint checkpoint = load_checkpoint(path);
    file.weights = std::move(checkpoint.weights);
    file.network = checkpoint.network;
    file.config = checkpoint.config;
    TrainingRecord record = training_record_of(checkpoint);
    file.modules = std::move(record.modules);
    file.exposure = record.seen.value_or(data::TrainingExposure{});
    return file;
  }
  file.weights = read_torch_state_dict(path);
  // An export of rose-train (checkpoint_export.h) says inside or beside it what the checkpoint
  // said; read_export_description has checked its record of the frames, naming where it is.
  const nlohmann::json description = read_export_description(path, file.weights);
  if (!description.is_null()) {
    file.network = description["network"].get<std::string>();
    file.config = description["config"];
    TrainingRecord record = modules_and_frames_from_json(description);
    file.modules = std::move(record.modules);
    file.exposure = record.seen.value_or(data::TrainingExposure{});
  }
  return file;
}

}  // namespace rose::model
