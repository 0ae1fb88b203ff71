#include "rose/catalog/benchmark_store.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <cstdint>

#include "catalog_connection.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"
#include "sqlite_error.h"

namespace rose::catalog {

namespace {

constexpr const char* kBenchmarkColumns =
    "id, name, predictor, predictor_id, predictor_version, max_disparity, interpolate, "
    "options_json, peak_memory_bytes, run_id, created_at, weights_hash";

// The options are checked here, once for every reader: a merge compares them, a report walks them,
// and each would overflow the stack on a crafted record nested 100,000 deep.
BenchmarkRecord read_benchmark(SQLite::Statement& query, const Catalog& catalog) {
  BenchmarkRecord record;
  int c = 0;
  record.id = query.getColumn(c++).getInt64();
  record.name = query.getColumn(c++).getString();
  record.predictor = query.getColumn(c++).getString();
  record.predictor_id = query.getColumn(c++).getString();
  record.predictor_version = query.getColumn(c++).getString();
  if (!query.getColumn(c).isNull()) record.scoring.max_disparity = query.getColumn(c).getDouble();
  ++c;
  record.scoring.interpolate = query.getColumn(c++).getInt() != 0;
  record.options_json = query.getColumn(c++).getString();
  core::require_json_depth(record.options_json, catalog.path(),
                           "benchmark '" + record.name + "' options");
  if (!query.getColumn(c).isNull()) record.peak_memory_bytes = query.getColumn(c).getInt64();
  ++c;
  record.run_id = query.getColumn(c++).getInt64();
  record.created_at = query.getColumn(c++).getString();
  if (!query.getColumn(c).isNull()) record.weights_hash = query.getColumn(c).getString();
  return record;
}

}  // namespace

std::string benchmark_difference(const BenchmarkRecord& record, const BenchmarkRecord& other) {
  if (record.predictor != other.predictor || record.predictor_version != other.predictor_version)
    return "predictor " + record.predictor + " (" + record.predictor_version + ")";
  if (!record.weights_hash.empty() && !other.weights_hash.empty() &&
      record.weights_hash != other.weights_hash)
    return "weights " + record.weights_hash;
  if (record.scoring.max_disparity != other.scoring.max_disparity ||
      record.scoring.interpolate != other.scoring.interpolate)
    return std::string("scoring options max_disp ") +
           (record.scoring.max_disparity ? std::to_string(*record.scoring.max_disparity) : "none") +
           ", interpolate " + (record.scoring.interpolate ? "true" : "false");
  return "";
}

const char* item_status_name(ItemStatus status) {
  return status == ItemStatus::kDone ? "done" : "failed";
}

BenchmarkStore::BenchmarkStore(Catalog& catalog) try
    : catalog_(catalog),
      upsert_item_(std::make_unique<SQLite::Statement>(
          catalog_connection(catalog),
          "INSERT INTO benchmark_items (benchmark_id, sample_id, rendition_id, split_label, "
          "status, sample_revision, input_hash, ground_truth_pixels, predicted_pixels, "
          "latency_ms, problem, run_id, created_at) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, "
          "?10, ?11, ?12, COALESCE(?13, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))) ON CONFLICT "
          "(benchmark_id, sample_id, rendition_id) DO UPDATE SET "
          "split_label = excluded.split_label, status = excluded.status, "
          "sample_revision = excluded.sample_revision, input_hash = excluded.input_hash, "
          "ground_truth_pixels = excluded.ground_truth_pixels, "
          "predicted_pixels = excluded.predicted_pixels, latency_ms = excluded.latency_ms, "
          "problem = excluded.problem, run_id = excluded.run_id, "
          "created_at = excluded.created_at RETURNING id")),
      clear_counts_(std::make_unique<SQLite::Statement>(
          catalog_connection(catalog), "DELETE FROM benchmark_counts WHERE item_id = ?1")),
      insert_counts_(std::make_unique<SQLite::Statement>(
          catalog_connection(catalog),
          "INSERT INTO benchmark_counts (item_id, region, scope, valid, abs_error_sum, over_0_5, "
          "over_1, over_2, over_3, over_4, over_5, d1) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
          "?9, ?10, ?11, ?12)")) {
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog.path(), error);
}

BenchmarkStore::~BenchmarkStore() = default;

std::optional<BenchmarkRecord> BenchmarkStore::find(const std::string& name) const try {
  SQLite::Statement query(catalog_connection(catalog_), std::string("SELECT ") + kBenchmarkColumns +
                                                            " FROM benchmarks WHERE name = ?1");
  query.bind(1, name);
  if (!query.executeStep()) return std::nullopt;
  return read_benchmark(query, catalog_);
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::vector<BenchmarkRecord> BenchmarkStore::all() const try {
  SQLite::Statement query(catalog_connection(catalog_), std::string("SELECT ") + kBenchmarkColumns +
                                                            " FROM benchmarks ORDER BY id");
  std::vector<BenchmarkRecord> records;
  while (query.executeStep()) records.push_back(read_benchmark(query, catalog_));
  return records;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::int64_t BenchmarkStore::save(const BenchmarkRecord& record) try {
  SQLite::Statement upsert(
      catalog_connection(catalog_),
      "INSERT INTO benchmarks (name, predictor, predictor_id, predictor_version, options_json, "
      "run_id, max_disparity, interpolate, weights_hash) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
      "?9) ON CONFLICT (name) DO UPDATE SET "
      "predictor = excluded.predictor, predictor_id = excluded.predictor_id, "
      "predictor_version = excluded.predictor_version, options_json = excluded.options_json, "
      "run_id = excluded.run_id, max_disparity = excluded.max_disparity, "
      "interpolate = excluded.interpolate, weights_hash = excluded.weights_hash RETURNING id");
  upsert.bind(1, record.name);
  upsert.bind(2, record.predictor);
  upsert.bind(3, record.predictor_id);
  upsert.bind(4, record.predictor_version);
  upsert.bind(5, record.options_json);
  if (record.run_id) upsert.bind(6, record.run_id);
  if (record.scoring.max_disparity) upsert.bind(7, *record.scoring.max_disparity);
  upsert.bind(8, record.scoring.interpolate ? 1 : 0);
  if (!record.weights_hash.empty()) upsert.bind(9, record.weights_hash);
  upsert.executeStep();
  return upsert.getColumn(0).getInt64();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void BenchmarkStore::set_peak_memory(std::int64_t benchmark_id, std::int64_t bytes) try {
  SQLite::Statement update(catalog_connection(catalog_),
                           "UPDATE benchmarks SET peak_memory_bytes = ?2 WHERE id = ?1");
  update.bind(1, benchmark_id);
  update.bind(2, bytes);
  update.exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void BenchmarkStore::clear_items(std::int64_t benchmark_id) try {
  SQLite::Statement remove(catalog_connection(catalog_),
                           "DELETE FROM benchmark_items WHERE benchmark_id = ?1");
  remove.bind(1, benchmark_id);
  remove.exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::int64_t BenchmarkStore::record(const BenchmarkItem& item) try {
  SQLite::Statement& s = *upsert_item_;
  s.tryReset();
  s.clearBindings();
  s.bind(1, item.benchmark_id);
  s.bind(2, item.sample_id);
  s.bind(3, item.rendition_id);
  s.bind(4, item.split_label);
  s.bind(5, item_status_name(item.status));
  s.bind(6, item.sample_revision);
  s.bind(7, item.input_hash);
  if (item.status == ItemStatus::kDone) {
    s.bind(8, item.score.ground_truth_pixels);
    s.bind(9, item.score.predicted_pixels);
  }
  if (item.latency_ms) s.bind(10, *item.latency_ms);
  s.bind(11, core::stored_problem(item.problem));
  if (item.run_id) s.bind(12, item.run_id);
  if (!item.created_at.empty()) s.bind(13, item.created_at);
  s.executeStep();
  const std::int64_t item_id = s.getColumn(0).getInt64();
  s.tryReset();

  clear_counts_->tryReset();
  clear_counts_->bind(1, item_id);
  clear_counts_->exec();
  if (item.status != ItemStatus::kDone) return item_id;
  for (const Scope scope : {Scope::kFilled, Scope::kEst}) {
    for (int r = 0; r < kRegionCount; ++r) {
      const Region region = static_cast<Region>(r);
      const std::optional<ErrorCounts>& counts = item.score.at(scope, region);
      if (!counts) continue;
      SQLite::Statement& insert = *insert_counts_;
      insert.tryReset();
      insert.bind(1, item_id);
      insert.bind(2, region_name(region));
      insert.bind(3, scope_name(scope));
      insert.bind(4, counts->valid);
      insert.bind(5, counts->abs_error_sum);
      for (std::size_t i = 0; i < counts->over.size(); ++i)
        insert.bind(static_cast<int>(6 + i), counts->over[i]);
      insert.bind(12, counts->d1);
      insert.exec();
    }
  }
  return item_id;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::map<BenchmarkItemKey, BenchmarkItem> BenchmarkStore::items(std::int64_t benchmark_id,
                                                                bool with_counts) const try {
  SQLite::Statement query(
      catalog_connection(catalog_),
      "SELECT id, sample_id, rendition_id, split_label, status, sample_revision, input_hash, "
      "ground_truth_pixels, predicted_pixels, latency_ms, problem, run_id, created_at "
      "FROM benchmark_items WHERE benchmark_id = ?1");
  query.bind(1, benchmark_id);
  std::map<BenchmarkItemKey, BenchmarkItem> items;
  std::map<std::int64_t, BenchmarkItem*> by_id;
  while (query.executeStep()) {
    BenchmarkItem item;
    int c = 0;
    item.id = query.getColumn(c++).getInt64();
    item.benchmark_id = benchmark_id;
    item.sample_id = query.getColumn(c++).getInt64();
    item.rendition_id = query.getColumn(c++).getInt64();
    item.split_label = query.getColumn(c++).getString();
    item.status = query.getColumn(c++).getString() == item_status_name(ItemStatus::kDone)
                      ? ItemStatus::kDone
                      : ItemStatus::kFailed;
    item.sample_revision = query.getColumn(c++).getInt64();
    item.input_hash = query.getColumn(c++).getString();
    item.score.ground_truth_pixels = query.getColumn(c++).getInt64();
    item.score.predicted_pixels = query.getColumn(c++).getInt64();
    if (!query.getColumn(c).isNull()) item.latency_ms = query.getColumn(c).getDouble();
    ++c;
    item.problem = query.getColumn(c++).getString();
    item.run_id = query.getColumn(c++).getInt64();
    item.created_at = query.getColumn(c++).getString();
    BenchmarkItem& stored = items[{item.sample_id, item.rendition_id}] = std::move(item);
    by_id[stored.id] = &stored;
  }
  if (!with_counts) return items;
  SQLite::Statement counts_query(
      catalog_connection(catalog_),
      "SELECT c.item_id, c.region, c.scope, c.valid, c.abs_error_sum, c.over_0_5, c.over_1, "
      "c.over_2, c.over_3, c.over_4, c.over_5, c.d1 FROM benchmark_counts c "
      "JOIN benchmark_items i ON i.id = c.item_id WHERE i.benchmark_id = ?1");
  counts_query.bind(1, benchmark_id);
  while (counts_query.executeStep()) {
    const auto found = by_id.find(counts_query.getColumn(0).getInt64());
    const std::optional<Region> region = region_from_name(counts_query.getColumn(1).getString());
    if (found == by_id.end() || !region) continue;
    const Scope scope =
        counts_query.getColumn(2).getString() == "est" ? Scope::kEst : Scope::kFilled;
    ErrorCounts counts;
    counts.valid = counts_query.getColumn(3).getInt64();
    counts.abs_error_sum = counts_query.getColumn(4).getDouble();
    for (std::size_t i = 0; i < counts.over.size(); ++i)
      counts.over[i] = counts_query.getColumn(static_cast<int>(5 + i)).getInt64();
    counts.d1 = counts_query.getColumn(11).getInt64();
    found->second->score.at(scope, *region) = counts;
  }
  return items;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

const char* panel_rank_name(PanelRank rank) { return rank == PanelRank::kBest ? "best" : "worst"; }

void BenchmarkStore::keep_panel(std::int64_t benchmark_id, const StoredPanel& panel) try {
  SQLite::Statement upsert(
      catalog_connection(catalog_),
      "INSERT INTO benchmark_panels (benchmark_id, split_label, rank, item_id, epe, "
      "disparity_scale, prediction_png) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) "
      "ON CONFLICT (benchmark_id, split_label, rank) DO UPDATE SET item_id = excluded.item_id, "
      "epe = excluded.epe, disparity_scale = excluded.disparity_scale, "
      "prediction_png = excluded.prediction_png");
  upsert.bind(1, benchmark_id);
  upsert.bind(2, panel.split_label);
  upsert.bind(3, panel_rank_name(panel.rank));
  upsert.bind(4, panel.item_id);
  upsert.bind(5, panel.epe);
  upsert.bind(6, panel.disparity_scale);
  upsert.bind(7, panel.png.data(), static_cast<int>(panel.png.size()));
  upsert.exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

std::vector<StoredPanel> BenchmarkStore::panels(std::int64_t benchmark_id, bool with_png) const
    try {
  SQLite::Statement query(
      catalog_connection(catalog_),
      std::string("SELECT p.split_label, p.rank, p.item_id, i.sample_id, i.rendition_id, "
                  "p.epe, p.disparity_scale") +
          (with_png ? ", p.prediction_png" : "") +
          " FROM benchmark_panels p JOIN benchmark_items i ON i.id = p.item_id "
          "WHERE p.benchmark_id = ?1 ORDER BY p.split_label, p.rank");
  query.bind(1, benchmark_id);
  std::vector<StoredPanel> panels;
  while (query.executeStep()) {
    StoredPanel panel;
    panel.split_label = query.getColumn(0).getString();
    panel.rank = query.getColumn(1).getString() == "best" ? PanelRank::kBest : PanelRank::kWorst;
    panel.item_id = query.getColumn(2).getInt64();
    panel.sample_id = query.getColumn(3).getInt64();
    panel.rendition_id = query.getColumn(4).getInt64();
    panel.epe = query.getColumn(5).getDouble();
    panel.disparity_scale = query.getColumn(6).getDouble();
    if (with_png) {
      const SQLite::Column blob = query.getColumn(7);
      panel.png.assign(static_cast<const char*>(blob.getBlob()),
                       static_cast<std::size_t>(blob.getBytes()));
    }
    panels.push_back(std::move(panel));
  }
  return panels;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void BenchmarkStore::remove_panel(std::int64_t benchmark_id, const std::string& split_label,
                                  PanelRank rank) try {
  SQLite::Statement remove(catalog_connection(catalog_),
                           "DELETE FROM benchmark_panels WHERE benchmark_id = ?1 AND "
                           "split_label = ?2 AND rank = ?3");
  remove.bind(1, benchmark_id);
  remove.bind(2, split_label);
  remove.bind(3, panel_rank_name(rank));
  remove.exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

void BenchmarkStore::remove_panels_of_item(std::int64_t item_id) try {
  SQLite::Statement remove(catalog_connection(catalog_),
                           "DELETE FROM benchmark_panels WHERE item_id = ?1");
  remove.bind(1, item_id);
  remove.exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(catalog_.path(), error);
}

}  // namespace rose::catalog
