#pragma once

// Summaries and checks of a catalog's renditions: `rose-synth status` and `rose-synth verify`.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rose/data/catalog.h"

namespace rose::translate {

// {"samples": N, "renditions": {"<weather>": {"done", "failed", "rejected", "pending",
//  "consistency_median"}}} where N counts the clear samples and pending = N - done - rejected -
// failed (failed items are retried by the next run). consistency_median is over done renditions,
// null when none has a score.
nlohmann::json synthesis_status(data::Catalog& catalog);

struct VerifyProblem {
  std::string path;
  std::string problem;  // "missing" or "checksum differs (recorded X, now Y)"
};

// Re-hashes every recorded output of done and rejected renditions.
std::vector<VerifyProblem> verify_renditions(data::Catalog& catalog, std::size_t* checked = nullptr);

// Copies the renditions of every shard catalog into `catalog`, matching samples by (dataset,
// root, left path); returns how many rows were merged. Shards are migrated to the current schema
// first.
std::size_t merge_shard_catalog(data::Catalog& catalog, const std::string& shard_path);

}  // namespace rose::translate
