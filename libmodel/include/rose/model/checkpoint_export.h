#pragma once

// A trained network leaves the toolkit as the official Python code holds it: the released RoSe
// code's training checkpoint ({'model': state_dict}, its key names: 602 entries for ViT-B with a
// batch-norm context encoder) or the official RAFT-Stereo state dict (DataParallel's "module."
// names, as its released checkpoints have them). The file is PyTorch's zip format, so torch.load
// reads it; the network configuration, where the weights came from and the frames their training
// drew from (the leakage guard's record) go inside it as the record `rose.json`, which torch.load
// ignores, and beside it as JSON for people (export_description_path). rose-bench reads them back
// (the archive's record first), so that `rose:FILE.pth` predicts what the checkpoint predicts and
// is refused on the frames it trained on.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "rose/core/option_table.h"
#include "rose/model/checkpoint.h"

namespace rose::model {

enum class ExportLayout {
  kReleasedRose,  // cocowy1/RoSe: {'model': state_dict}
  kRaftStereo,    // princeton-vl/RAFT-Stereo: the state dict of DataParallel(RAFTStereo)
};

// "released", "raft-stereo"; throws std::invalid_argument naming the choices.
ExportLayout export_layout_from_name(const std::string& name);
std::string export_layout_name(ExportLayout layout);

// What `rose-train export` is asked, as an option table (rose/core/option_table.h).
struct CheckpointExportRequest {
  std::string checkpoint, out;
  ExportLayout layout = ExportLayout::kReleasedRose;  // --format
  bool force = false;                                 // replace an earlier export at out
};
const core::OptionTable<CheckpointExportRequest>& checkpoint_export_request_options();

// The checkpoint's weights under the layout's names, with the entries the target code builds and
// the toolkit does not (the Depth Anything decoder parts RoSe never runs: zeros). Throws
// core::UsageError when the target code cannot hold the network, naming the module: another
// network, a RoSe network without AFEM, or the paper variant's Fourier amplitude filter (the
// released code builds it but never runs it, so its predictions would differ).
StateDict exported_state_dict(const Checkpoint& checkpoint, ExportLayout layout);

// Where the description of an export `weights_path` goes: beside it, with the extension .json.
std::filesystem::path export_description_path(const std::filesystem::path& weights_path);

struct ExportSummary {
  std::size_t entries = 0;       // state-dict entries written
  std::size_t placeholders = 0;  // of which zeros for parts the target builds and never runs
  std::string weights_hash;      // of the written state dict (weights_hash())
};

// Writes the export of `checkpoint` to `out` (torch.save's zip format) and its description
// beside it, each atomically. `source` names the checkpoint in the description. Either file that
// exists is replaced only with `force` and only when it is an earlier export's (by content,
// core/output_file.h): never the checkpoint, another checkpoint, a catalog or another program's
// file. Throws core::UsageError for those and as exported_state_dict does, core::MismatchError
// naming `source` when its weights do not fit the network its configuration describes (a file
// that would not load), core::FileError naming a file it cannot write.
ExportSummary write_export(const Checkpoint& checkpoint, ExportLayout layout,
                           const std::filesystem::path& out, const std::filesystem::path& source,
                           bool force = false);

// The description of a torch.save file when it is one this toolkit wrote for `weights` (the state
// dict as read from it; hashed only when there is such a description): the archive's `rose.json`
// record, or for exports before it the JSON beside the file; null when there is neither. Throws
// core::FileError naming the description when it describes other weights, or when its record of
// the frames the network trained on does not match its hash (emptied by hand).
nlohmann::json read_export_description(const std::filesystem::path& weights_path,
                                       const StateDict& weights);

}  // namespace rose::model
