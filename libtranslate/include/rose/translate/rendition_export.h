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

namespace rose::translate {

enum class ExportFormat { kJsonl, kFilelist, kRose };

// Throws rose::core::UsageError for an unknown name.
ExportFormat export_format_from(const std::string& name);

// Returns the number of renditions exported.
std::size_t export_renditions(catalog::Catalog& catalog, ExportFormat format,
                              const std::filesystem::path& destination, bool copy_files = false);

}  // namespace rose::translate
