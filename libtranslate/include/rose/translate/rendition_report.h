#pragma once

// Summaries and checks of a catalog's renditions: `rose-synth status` and `rose-synth verify`.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rose/data/catalog.h"

namespace rose::translate {

// {"samples": N, "renditions": {"<folder>": {"weather", "severity", "translator", "done",
//  "failed", "rejected", "stale", "pending", "consistency_median"}}} with one entry per output
// folder ("fog" at the default severity, "fog_s5", "night_<network>"). N counts the clear samples.
// done and rejected count only renditions made from the samples' current files, the ones
// rose-bench uses; stale counts those made from files that changed since; pending = N - done -
// rejected (failed and stale items are redone by the next run). consistency_median is over done
// renditions, null when none has a score.
nlohmann::json synthesis_status(data::Catalog& catalog);

struct VerifyProblem {
  std::string path;
  std::string problem;  // "missing" or "checksum differs (recorded X, now Y)"
};

// Re-hashes every recorded output of done and rejected renditions.
std::vector<VerifyProblem> verify_renditions(data::Catalog& catalog, std::size_t* checked = nullptr);

}  // namespace rose::translate
