#include "rose/model/checkpoint_export.h"

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/serialization/export.h>
#include <torch/csrc/jit/serialization/pickler.h>

#include <fstream>
#include <sstream>

#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"
#include "rose/core/output_file.h"
#include "rose/data/training_exposure.h"
#include "rose/model/dpt_features.h"
#include "rose/model/module_provenance.h"
#include "rose/model/raft_stereo.h"
#include "rose/model/rose_config.h"
#include "rose/model/rose_network.h"
#include "rose/model/state_dict.h"
#include "rose/model/training_record.h"
#include "torch_archive.h"

namespace rose::model {

namespace fs = std::filesystem;

namespace {

constexpr ExportLayout kExportLayouts[] = {ExportLayout::kReleasedRose, ExportLayout::kRaftStereo};

// "released, raft-stereo".
std::string export_layout_names() {
  std::string names;
  for (const ExportLayout layout : kExportLayouts)
    names += (names.empty() ? "" : ", ") + export_layout_name(layout);
  return names;
}

constexpr const char* kExportFormat = "rose-export";
// 2: the description is also a record inside the archive, and carries seen_hash.
constexpr int kExportVersion = 2;
constexpr int kFirstExportVersionWithSeenHash = 2;
// The record inside the archive (beside data.pkl) that holds the description: torch.load reads
// only the records data.pkl names, and the weights cannot lose their description by a move.
constexpr const char* kDescriptionRecord = "rose.json";
// Where RoSe keeps Depth Anything's head, and the paper variant's amplitude filter.
constexpr const char* kDepthHeadPrefix = "backbone.model.depth_head.";
constexpr const char* kAmplitudeFilter = "enhance_block.fgm_block";
constexpr const char* kDataParallelPrefix = "module.";

const char* network_of(ExportLayout layout) {
  return layout == ExportLayout::kReleasedRose ? "rose" : "raft-stereo";
}

bool afem_is_initial(const Checkpoint& checkpoint) {
  const std::optional<ModuleProvenance> provenance = training_record_of(checkpoint).modules;
  return provenance && has_initial_weights(*provenance, "enhance_block");
}

StateDict released_rose_state_dict(const Checkpoint& checkpoint) {
  RoseConfig config;
  try {
    config = rose_config_from_json(checkpoint.config);
  } catch (const std::invalid_argument& error) {
    throw core::UsageError(std::string("the checkpoint's network configuration: ") + error.what());
  }
  if (config.feature_extractor != FeatureExtractor::kFpnAndVfm)
    throw core::UsageError(
        "the released RoSe code always builds the foundation model and both CNN "
        "encoders; this network's feature_extractor is " +
        feature_extractor_name(config.feature_extractor) + ": it cannot hold it");
  if (!config.enhancement)
    throw core::UsageError(
        "the released RoSe code always builds AFEM (enhance_block), which "
        "this network has not: it cannot hold it");
  if (config.filters_amplitude() && !afem_is_initial(checkpoint))
    throw core::UsageError(std::string("the network is the paper variant, whose trained Fourier "
                                       "amplitude filter (") +
                           kAmplitudeFilter +
                           ") the released RoSe code builds but never runs: its predictions "
                           "would differ; export a network of variant 'released'");
  StateDict exported = checkpoint.weights;
  for (auto& [name, zeros] : unused_dpt_head_placeholders(config.vfm.features))
    exported.emplace(kDepthHeadPrefix + name, std::move(zeros));  // kept where present
  return exported;
}

StateDict raft_stereo_state_dict(const Checkpoint& checkpoint) {
  StateDict exported;
  for (const auto& [name, tensor] : checkpoint.weights)
    exported[kDataParallelPrefix + name] = tensor;
  return exported;
}

// torch.save's zip format of {name: tensor}, or {'model': {name: tensor}}, with each tensor on
// its own storage (a view would carry the whole storage it views). The dicts are plain pickle
// dicts, as Python writes them: TorchScript's type tags would need torch.jit to read.
void write_torch_archive(const fs::path& path, const StateDict& weights, ExportLayout layout,
                         const std::string& description) {
  c10::Dict<std::string, torch::Tensor> state_dict;
  for (const auto& [name, tensor] : weights)
    state_dict.insert(name, tensor.detach().to(torch::kCPU).contiguous().clone());
  c10::IValue top = state_dict;
  if (layout == ExportLayout::kReleasedRose) {
    c10::impl::GenericDict checkpoint(c10::StringType::get(), c10::AnyType::get());
    checkpoint.insert("model", state_dict);
    top = checkpoint;
  }
  std::string pickle;
  torch::jit::Pickler pickler([&](const char* bytes, size_t size) { pickle.append(bytes, size); },
                              nullptr, nullptr, nullptr, nullptr, /*tag_aggregates=*/false);
  pickler.protocol();
  pickler.pushIValue(top);
  pickler.stop();
  core::write_atomically(path, [&](const fs::path& temporary) {
    std::ofstream file(temporary, std::ios::binary);
    caffe2::serialize::PyTorchStreamWriter writer([&](const void* bytes, size_t size) {
      file.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
      return file ? size : 0;
    });
    torch::jit::writeArchiveAndTensors("data", pickle.data(), pickle.size(), pickler.tensorData(),
                                       writer);
    writer.writeRecord(kDescriptionRecord, description.data(), description.size());
    writer.writeEndOfFile();
    file.close();
    if (!file) throw core::FileError(path, "cannot be written (is the disk full?)");
  });
}

}  // namespace

std::string export_layout_name(ExportLayout layout) {
  return layout == ExportLayout::kReleasedRose ? "released" : "raft-stereo";
}

ExportLayout export_layout_from_name(const std::string& name) {
  for (const ExportLayout layout : kExportLayouts)
    if (name == export_layout_name(layout)) return layout;
  throw std::invalid_argument("unknown export format '" + name + "' (" + export_layout_names() +
                              ")");
}

const core::OptionTable<CheckpointExportRequest>& checkpoint_export_request_options() {
  using Request = CheckpointExportRequest;
  static const core::OptionTable<Request> table(
      "rose-train export",
      {
          core::text_option("checkpoint", &Request::checkpoint, "A rose-train checkpoint (.ckpt)")
              .required_option()
              .value_shown_as("FILE"),
          core::named_option(
              "format", &Request::layout, export_layout_from_name, export_layout_name,
              "The layout of the official code to write for: " + export_layout_names() +
                  " (the released RoSe code's training checkpoint, the official "
                  "RAFT-Stereo state dict)")
              .required_option(),
          core::text_option("out", &Request::out, "The .pth file to write")
              .required_option()
              .value_shown_as("FILE"),
          core::switch_option("force", &Request::force,
                              "Replace an earlier export at --out (never another file: a "
                              "checkpoint, a catalog, another program's)"),
      });
  return table;
}

StateDict exported_state_dict(const Checkpoint& checkpoint, ExportLayout layout) {
  if (checkpoint.network != network_of(layout))
    throw core::UsageError("the format " + export_layout_name(layout) + " holds a " +
                           network_of(layout) + " network, and the checkpoint holds a " +
                           checkpoint.network + " network");
  return layout == ExportLayout::kReleasedRose ? released_rose_state_dict(checkpoint)
                                               : raft_stereo_state_dict(checkpoint);
}

fs::path export_description_path(const fs::path& weights_path) {
  fs::path description = weights_path;
  return description.replace_extension(".json");
}

namespace {

// A description is a few kB; a file beside the weights that is far larger is not one to read.
constexpr std::uintmax_t kLargestDescription = 16u << 20;

// The JSON at `path` when it is an export description this toolkit wrote (by its "format"), null
// otherwise: no regular file there, one over kLargestDescription, no JSON, another program's.
nlohmann::json export_description_at(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > kLargestDescription)
    return nullptr;
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json description = core::parse_json_or_discarded(text.str());
  if (!description.is_object() || description.value("format", nlohmann::json()) != kExportFormat)
    return nullptr;
  return description;
}

// The network the checkpoint's configuration describes must hold its weights, as the network that
// reads the export will (rose-bench's rose: and raft-stereo: predictors): a header edited to
// another size must not leave as a file that then cannot load.
void require_weights_fit_configuration(const Checkpoint& checkpoint, const fs::path& source) {
  StateDictMismatch mismatch;
  if (checkpoint.network == "raft-stereo") {
    RaftStereo network(raft_stereo_config_from_json(checkpoint.config));
    mismatch = compare_state_dict(*network, checkpoint.weights);
  } else {
    RoseNetwork network(rose_config_from_json(checkpoint.config));
    mismatch = compare_state_dict(*network, checkpoint.weights);
  }
  if (!mismatch.empty())
    throw core::MismatchError(source,
                              "the weights do not fit the network its configuration "
                              "describes, so no export of it would load:\n" +
                                  mismatch.describe());
}

// What an export may replace, by content: the weights and the description of an earlier export.
core::OutputKind earlier_export() {
  return {"an earlier export (a .pth with its export description inside or beside it)",
          [](const fs::path& path) -> std::string {
            if (is_toolkit_checkpoint(path)) return "a toolkit checkpoint";
            if (!starts_with_zip(path)) return "no PyTorch zip archive";
            try {
              if (TorchArchive(path).has_record(kDescriptionRecord)) return "";
            } catch (const core::FileError&) {
              return "a damaged PyTorch archive";
            }
            if (export_description_at(export_description_path(path)).is_null())
              return "a PyTorch file without an export description";
            return "";
          }};
}
core::OutputKind earlier_export_description() {
  return {"an earlier export's description", [](const fs::path& path) -> std::string {
            if (is_toolkit_checkpoint(path)) return "a toolkit checkpoint";
            return export_description_at(path).is_null() ? "another program's file" : "";
          }};
}

}  // namespace

ExportSummary write_export(const Checkpoint& checkpoint, ExportLayout layout, const fs::path& out,
                           const fs::path& source, bool force) {
  if (out.extension() == ".json")
    throw core::UsageError(out.string() +
                           ": the export's description goes beside it as .json; "
                           "name the weights file .pth");
  // Neither file may land on anything but an earlier export (the checkpoint being exported, a
  // run's other checkpoints, a catalog, a JSON file of another program that shares the name).
  const fs::path description_path = export_description_path(out);
  core::require_writable_output(out, "--out", force, earlier_export());
  core::require_writable_output(description_path, "--out's description", force,
                                earlier_export_description());
  require_weights_fit_configuration(checkpoint, source);
  const StateDict exported = exported_state_dict(checkpoint, layout);
  const TrainingRecord record = training_record_of(checkpoint);
  ExportSummary summary;
  summary.entries = exported.size();
  summary.placeholders = exported.size() - checkpoint.weights.size();
  summary.weights_hash = weights_hash(exported);
  nlohmann::json description = {{"format", kExportFormat},
                                {"version", kExportVersion},
                                {"layout", export_layout_name(layout)},
                                {"network", checkpoint.network},
                                {"config", checkpoint.config},
                                {"weights_hash", summary.weights_hash},
                                {"entries", summary.entries},
                                {"zero_placeholders", summary.placeholders},
                                {"checkpoint",
                                 {{"file", source.string()},
                                  {"weights_hash", weights_hash(checkpoint.weights)},
                                  {"step", record.step}}}};
  write_modules_and_frames(record, description);
  description["seen_hash"] = exposure_hash(description);
  const std::string text = description.dump(2) + "\n";
  // The weights first: a description never names weights that are not there.
  write_torch_archive(out, exported, layout, text);
  core::write_file_atomically(description_path, text);
  return summary;
}

namespace {

// An export description as read (from `source`: the archive's record or the file beside it),
// checked against the weights it came with. The archive's record always carries seen_hash (it
// came with it); the file beside it from version 2 on, and whenever it has one.
nlohmann::json checked_description(nlohmann::json description, const fs::path& source,
                                   const fs::path& weights_path, const StateDict& weights,
                                   bool in_archive) {
  if (description["weights_hash"] != weights_hash(weights))
    throw core::FileError(source, "describes other weights than " + weights_path.string() +
                                      " (an export whose .pth was replaced); remove it to read the "
                                      "file as a plain state dict");
  if (!description.contains("network") || !description["network"].is_string() ||
      !description.contains("config") || !description["config"].is_object())
    throw core::FileError(source, "an export description without its network and configuration");
  const nlohmann::json version = description.value("version", nlohmann::json());
  if (!version.is_number_integer())
    throw core::FileError(source, "an export description without a whole-number version");
  if ((in_archive || version.get<int>() >= kFirstExportVersionWithSeenHash ||
       description.contains("seen_hash")) &&
      description.value("seen_hash", nlohmann::json()) != exposure_hash(description))
    throw core::FileError(source,
                          "its record of the frames the network trained on does not match "
                          "its recorded hash (an altered file)");
  try {
    modules_and_frames_from_json(description);
  } catch (const std::invalid_argument& error) {
    throw core::FileError(source,
                          std::string("its record of the network's training: ") + error.what());
  }
  return description;
}

}  // namespace

nlohmann::json read_export_description(const fs::path& weights_path, const StateDict& weights) {
  // The archive's own record first: what travels with the weights.
  const TorchArchive archive(weights_path);
  if (archive.has_record(kDescriptionRecord)) {
    const std::string text = archive.record(kDescriptionRecord);
    const fs::path source = weights_path.string() + ":" + kDescriptionRecord;
    if (text.size() > kLargestDescription)
      throw core::FileError(source, "is over 16 MB: not an export description");
    nlohmann::json description = core::parse_json(text, source, "its export description");
    if (!description.is_object() || description.value("format", nlohmann::json()) != kExportFormat)
      throw core::FileError(source, "is not an export description of this toolkit");
    return checked_description(std::move(description), source, weights_path, weights, true);
  }
  const fs::path path = export_description_path(weights_path);
  std::error_code ec;
  if (path == weights_path || !fs::is_regular_file(path, ec)) return nullptr;
  if (fs::file_size(path, ec) > kLargestDescription)
    throw core::FileError(path, "is over 16 MB: not an export description (move it away to read " +
                                    weights_path.string() + " as a plain state dict)");
  // Another program's JSON of the same name is not this toolkit's to read.
  nlohmann::json description = export_description_at(path);
  if (description.is_null()) return nullptr;
  return checked_description(std::move(description), path, weights_path, weights, false);
}

}  // namespace rose::model
