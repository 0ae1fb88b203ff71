#include "rose/model/legacy_checkpoint.h"

#include "rose/core/error.h"
#include "rose/core/json_text.h"
#include "rose/data/pickled_tensors.h"
#include "torch_archive.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

constexpr const char* kLegacyFormat = "rose-checkpoint";

// The header format 1 kept as a string attribute, or null when the archive has none.
nlohmann::json legacy_header(const data::PickledContents& contents) {
  const auto text = contents.strings.find("header");
  if (text == contents.strings.end()) return nullptr;
  const nlohmann::json header = core::parse_json_or_discarded(text->second);
  if (header.is_object() && header.value("format", nlohmann::json()) == kLegacyFormat &&
      header.value("version", nlohmann::json()) == 1)
    return header;
  return nullptr;
}

// Tensors "t0", "t1", ... (or "o0", ...) in the order of the header's list of names.
StateDict named_tensors(const fs::path& path, const StateDict& numbered,
                        const nlohmann::json& names, const std::string& prefix) {
  StateDict named;
  if (!names.is_array()) throw core::FileError(path, "its header's tensor list is not a list");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = numbered.find(prefix + std::to_string(i));
    if (!names[i].is_string() || it == numbered.end())
      throw core::FileError(path, "the checkpoint lacks its tensor number " + std::to_string(i));
    named[names[i].get<std::string>()] = it->second;
  }
  return named;
}

}  // namespace

bool is_legacy_checkpoint(const fs::path& path) {
  try {
    if (!starts_with_zip(path)) return false;
    const TorchArchive archive(path);
    return archive.carries_code() && archive.has_record("data.pkl") &&
           !legacy_header(data::parse_pickled_contents(path, archive.record("data.pkl"))).is_null();
  } catch (const core::FileError&) {
    return false;
  }
}

void refuse_legacy_checkpoint(const fs::path& path) {
  if (is_legacy_checkpoint(path))
    throw core::FileError(path,
                          "a checkpoint of an earlier rose toolkit (format 1, a LibTorch "
                          "archive, which can carry code); convert it once, without "
                          "running anything in it: rose-train upgrade-checkpoint " +
                              path.string());
}

Checkpoint read_legacy_checkpoint(const fs::path& path) {
  const TorchArchive archive(path);
  const data::PickledContents contents =
      data::parse_pickled_contents(path, archive.record("data.pkl"));
  const nlohmann::json header = legacy_header(contents);
  if (header.is_null())
    throw core::FileError(path, "not a checkpoint of an earlier rose toolkit (no format 1 header)");
  const StateDict numbered = archive.tensors(contents.tensors);
  Checkpoint checkpoint;
  try {
    checkpoint.network = header.at("network").get<std::string>();
    checkpoint.config = header.value("config", nlohmann::json::object());
    checkpoint.training = header.value("training", nlohmann::json::object());
    checkpoint.weights = named_tensors(path, numbered, header.at("tensors"), "t");
    checkpoint.optimizer = named_tensors(
        path, numbered, header.value("optimizer_tensors", nlohmann::json::array()), "o");
    if (weights_hash(checkpoint.weights) != header.at("weights_hash").get<std::string>())
      throw core::FileError(path,
                            "the weights do not match their recorded hash (a damaged or "
                            "altered file)");
  } catch (const nlohmann::json::exception&) {
    throw core::FileError(path,
                          "its format 1 header lacks the network, the tensor list or the "
                          "weights hash, or holds them as the wrong types");
  }
  return checkpoint;
}

const core::OptionTable<CheckpointUpgradeRequest>& checkpoint_upgrade_request_options() {
  using Request = CheckpointUpgradeRequest;
  static const core::OptionTable<Request> table(
      "rose-train upgrade-checkpoint",
      {
          core::repeated_option("checkpoints", &Request::checkpoints, "The .ckpt files")
              .given_by_position()
              .required_option()
              .value_shown_as("FILE"),
          core::text_option("out", &Request::out,
                            "Where the converted checkpoint goes (one checkpoint only); default: "
                            "over the old file")
              .value_shown_as("FILE"),
          core::switch_option("force", &Request::force,
                              "Replace a toolkit checkpoint at --out that is no training run's "
                              "(never a run's checkpoint, a catalog or another file)"),
      });
  return table;
}

}  // namespace rose::model
