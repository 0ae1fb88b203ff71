#pragma once

// Summaries and checks of a catalog's renditions: `rose-synth status` and `rose-synth verify`.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"

namespace rose::translate {

// Where one output folder stands ("fog" at the default severity, "fog_s5", "night_<network>").
// done and rejected count only renditions made from the samples' current files, the ones
// rose-bench uses, whose files are on disk as written; stale counts those made from files that
// changed since; missing those recorded done or rejected whose files are gone or of another size;
// pending = samples - done - rejected (failed, stale and missing items are redone by the next run).
struct FolderStatus {
  std::string weather, translator;
  int severity = 0;
  std::int64_t done = 0, failed = 0, rejected = 0, stale = 0, missing = 0, pending = 0;
  std::optional<double> consistency_median;  // over done renditions; none when none has a score
};

// What `rose-synth status` shows: the clear samples and, per output folder, its renditions.
struct SynthesisStatus {
  std::int64_t samples = 0;
  std::map<std::string, FolderStatus> folders;
};

SynthesisStatus synthesis_status(catalog::Catalog& catalog);

// {"samples": N, "renditions": {"<folder>": {"weather", "severity", "translator", "done",
//  "failed", "rejected", "stale", "missing", "pending", "consistency_median"}}}: `rose-synth status
//  --json`.
nlohmann::json to_json(const SynthesisStatus& status);

struct VerifyProblem {
  std::string path;
  std::string problem;  // "missing" or "checksum differs (recorded X, now Y)"
};

// Re-hashes every recorded output of done and rejected renditions.
std::vector<VerifyProblem> verify_renditions(catalog::Catalog& catalog,
                                             std::size_t* checked = nullptr);

}  // namespace rose::translate
