#pragma once

// The catalog's benchmark tables (schema in catalog_schema.cpp, docs/catalog.md):
//   benchmarks        one row per named run of a predictor: what predicted and with which options;
//   benchmark_items   one row per scored pair (a sample's own images or one of its renditions),
//                     with its split label, status, latency and coverage;
//   benchmark_counts  the raw error counts of an item per (region, scope);
//   benchmark_panels  the predictions a report shows: per split, those of its best and worst pair
//                     by EPE, kept as they are scored.
// Rows only: which prediction a split keeps, how shards merge (eval/benchmark_merge.h) and how a
// map is encoded (eval/kept_prediction.h) are libeval's.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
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

// One prediction a report shows, as benchmark_panels stores it: the best or worst item of a split
// by EPE (all pixels, the benchmark's primary scope), its map a 16-bit PNG at a scale, so that a
// merge copies it as it is (eval/kept_prediction.h decodes it and chooses the scale).
struct StoredPanel {
  std::string split_label;
  PanelRank rank = PanelRank::kBest;
  std::int64_t item_id = 0;
  std::int64_t sample_id = 0;  // the item's (read only: the item says)
  std::int64_t rendition_id = 0;
  double epe = 0.0;
  double disparity_scale = 256.0;  // PNG value / disparity
  std::string png;                 // empty when read without it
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

  // Stores a panel as the best or worst of its split, replacing the one stored before.
  void keep_panel(std::int64_t benchmark_id, const StoredPanel& panel);
  // What is stored for a benchmark, by split and rank; `with_png` false leaves the maps empty.
  std::vector<StoredPanel> panels(std::int64_t benchmark_id, bool with_png = true) const;
  void remove_panel(std::int64_t benchmark_id, const std::string& split_label, PanelRank rank);
  // Drops what is kept for an item (it was rescored and failed).
  void remove_panels_of_item(std::int64_t item_id);

  const Catalog& catalog() const { return catalog_; }
  Catalog& catalog() { return catalog_; }

 private:
  Catalog& catalog_;
  std::unique_ptr<SQLite::Statement> upsert_item_;
  std::unique_ptr<SQLite::Statement> clear_counts_;
  std::unique_ptr<SQLite::Statement> insert_counts_;
};

}  // namespace rose::catalog
