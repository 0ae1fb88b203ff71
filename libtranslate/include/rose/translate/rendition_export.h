#pragma once

// Hands the renditions of a catalog to training code, in three forms:
//   jsonl    : one JSON object per done rendition with sample_id, weather, severity, split_label,
//              left, right, disparity, clear_left, clear_right (absolute paths; disparity null
//              without GT);
//   filelist : "left right disparity" per line (absolute paths; "-" for no GT); a path with a
//              space, quote or backslash is written in double quotes, '"' and '\' escaped;
//   rose     : the folder convention of the released RoSe code, where an adverse file's path is
//              its clear file's path with "clear" replaced by the weather folder:
//              PATH/clear/<dataset folder>/<relative path> and PATH/<weather folder>/<dataset
//              folder>/<relative path>, as symbolic links (or copies).
// Only renditions made from the samples' current files are exported, and nothing is ever written
// into an indexed dataset.

#include <filesystem>
#include <string>

#include "rose/catalog/catalog.h"
#include "rose/core/option_table.h"
#include "rose/core/output_file.h"

namespace rose::translate {

enum class ExportFormat { kJsonl, kFilelist, kRose };

// Throws rose::core::UsageError for an unknown name.
ExportFormat export_format_from(const std::string& name);
std::string export_format_name(ExportFormat format);  // "jsonl", "filelist", "rose"

// What a jsonl or filelist export may replace at its destination: an earlier one, recognised by
// its first line (an object with the export's keys; three fields whose first two are rendition
// files that exist), or an empty file (an export of no renditions).
core::OutputKind earlier_export(ExportFormat format);

// What `rose-synth export` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs' table come from it.
struct ExportRequest {
  std::string db;
  ExportFormat format = ExportFormat::kJsonl;
  std::string out;
  bool copy = false;   // rose: copies instead of links
  bool force = false;  // jsonl, filelist: replace an earlier export
};
const core::OptionTable<ExportRequest>& export_request_options();

// Returns the number of renditions exported.
std::size_t export_renditions(catalog::Catalog& catalog, ExportFormat format,
                              const std::filesystem::path& destination, bool copy_files = false);

}  // namespace rose::translate
