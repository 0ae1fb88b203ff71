#pragma once

// The catalog's benchmark tables (schema in catalog_schema.cpp, docs/catalog.md):
//   benchmarks        one row per named run of a predictor: what predicted and with which options;
//   benchmark_items   one row per scored pair (a sample's own images or one of its renditions),
//                     with its split label, status, latency and coverage;
//   benchmark_counts  the raw error counts of an item per (region, scope);
//   benchmark_panels  the predictions a report shows: per split, those of its best and worst pair
//                     by EPE, kept as they are scored.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/catalog/error_counts.h"

namespace SQLite {
class Statement;
}

namespace rose::catalog {

struct BenchmarkRecord {
  std::int64_t id = 0;
  std::string name;
  std::string predictor;  // the spec as given: "sgbm", "dir:/path", ...
  std::string predictor_id;
  std::string predictor_version;
  std::string weights_hash;  // the scored weights' (Predictor::weights_hash), empty: none
  ScoringOptions scoring;
  std::string options_json = "{}";  // the rest of what it was run with: selection, suite, ...
  std::optional<std::int64_t> peak_memory_bytes;
  std::int64_t run_id = 0;
  std::string created_at;
};

// What differs between two records that must agree for their items to be one benchmark's: the
// predictor (spec and version), the weights it scored (where both name them) and the scoring
// options. Empty when they agree; otherwise what `record` has of the first that differs, for a
// message: "predictor sgbm (1)", "weights 1a2b...", "scoring options max_disp none, ...".
std::string benchmark_difference(const BenchmarkRecord& record, const BenchmarkRecord& other);

enum class ItemStatus { kDone, kFailed };
const char* item_status_name(ItemStatus status);  // "done", "failed": as the catalog stores them

struct BenchmarkItem {
  std::int64_t id = 0;
  std::int64_t benchmark_id = 0;
  std::int64_t sample_id = 0;
  std::int64_t rendition_id = 0;  // 0: the sample's own images
  std::string split_label;        // "clear", "rainy", "syn-fog", ...
  ItemStatus status = ItemStatus::kDone;
  std::int64_t sample_revision = 1;
  std::string input_hash;
  std::optional<double> latency_ms;
  std::string problem;
  std::int64_t run_id = 0;
  std::string created_at;  // when it was scored; record() with it empty: now
  SampleScore score;       // done items only
};

using BenchmarkItemKey = std::pair<std::int64_t, std::int64_t>;  // sample, rendition

enum class PanelRank { kBest, kWorst };
const char* panel_rank_name(PanelRank rank);  // "best", "worst"

// One prediction a report shows: the best or worst item of a split by EPE (all pixels, the
// benchmark's primary scope).
struct KeptPrediction {
  std::string split_label;
  PanelRank rank = PanelRank::kBest;
  std::int64_t item_id = 0;
  std::int64_t sample_id = 0;
  std::int64_t rendition_id = 0;
  double epe = 0.0;
  cv::Mat1f disparity;  // NaN where the predictor gave none
};

// What merge_shards did. A shard's items that are what its copy started with, or no later than
// what this catalog has, are not written and not counted: every clean merge has them.
struct BenchmarkMergeSummary {
  std::size_t benchmarks = 0;  // named benchmarks the shards ran as shards
  std::size_t items = 0;       // items written
  // A shard's failure not written: scored after the done item this catalog has of the pair.
  std::size_t failures_not_merged = 0;
  // A shard's item not written: this catalog has no such sample (same dataset, root and left
  // path, with the same files) or rendition (same folder, with the left image the item was
  // scored on), or it was scored on files its own catalog no longer indexes.
  std::size_t unmatched = 0;
  // Benchmarks the shard catalogs hold that none of them ran as a shard (the copies' of the
  // catalog's other benchmarks): left out.
  std::size_t skipped_benchmarks = 0;
};

class BenchmarkStore {
 public:
  explicit BenchmarkStore(Catalog& catalog);
  ~BenchmarkStore();

  std::optional<BenchmarkRecord> find(const std::string& name) const;
  std::vector<BenchmarkRecord> all() const;
  // Inserts a benchmark, or updates the predictor version, options and run of the one with the
  // same name. Returns its id.
  std::int64_t save(const BenchmarkRecord& record);
  void set_peak_memory(std::int64_t benchmark_id, std::int64_t bytes);
  // Deletes every item of a benchmark (and their counts): a forced rerun starts from nothing.
  void clear_items(std::int64_t benchmark_id);

  // Inserts or replaces an item and its counts; returns the item's id.
  std::int64_t record(const BenchmarkItem& item);
  // What is recorded for a benchmark, by (sample, rendition).
  std::map<BenchmarkItemKey, BenchmarkItem> items(std::int64_t benchmark_id,
                                                  bool with_counts = false) const;

  // Keeps a prediction as the best or worst of its split, replacing the one kept before; forget
  // drops what is kept for an item (it was rescored and failed).
  void keep_prediction(std::int64_t benchmark_id, const KeptPrediction& kept);
  void forget_prediction(std::int64_t item_id);
  // What is kept for a benchmark; `with_disparity` false leaves the maps empty.
  std::vector<KeptPrediction> kept_predictions(std::int64_t benchmark_id,
                                               bool with_disparity = true) const;

  // Folds the benchmarks of shard catalogs (rose-bench run --shard i/N, each run on a copy of
  // this catalog) into this one, by benchmark name: only those a shard ran as a shard (its
  // options record "shard"), not the copies of this catalog's other benchmarks it holds too.
  // Items map to this catalog's samples by (dataset adapter, root, left path, same files) and to
  // its renditions by (sample, folder, the left image's hash the item was scored on). A failure
  // never replaces a done item and a done item always replaces a failure; of two alike, the one
  // scored later stays.
  // The kept predictions of each split are the best and worst by EPE of all the candidates (this
  // catalog's and every shard's), ties going to the pair a single run scores first, so a split
  // keeps what one run over every pair would; the peak memory is the largest. Every shard is
  // opened (migrated) and checked before anything is written, and everything is written in one
  // transaction, so a bad shard changes nothing. Throws UsageError for this catalog given as a
  // shard, FileError naming a shard that cannot be read, and MismatchError naming a shard whose
  // benchmark of a name was run with another predictor, weights or scoring options than this
  // catalog's or an earlier shard's, or with other recorded options (selection, suite,
  // allow_seen, ...; all but "shard" and "jobs") than an earlier shard's, naming the option.
  BenchmarkMergeSummary merge_shards(const std::vector<std::filesystem::path>& shard_paths);

 private:
  Catalog& catalog_;
  std::unique_ptr<SQLite::Statement> upsert_item_;
  std::unique_ptr<SQLite::Statement> clear_counts_;
  std::unique_ptr<SQLite::Statement> insert_counts_;
};

}  // namespace rose::catalog
