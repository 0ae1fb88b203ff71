#include "rose/catalog/catalog.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "catalog_connection.h"
#include "catalog_schema.h"
#include "rose/core/error.h"
#include "rose/core/process_liveness.h"
#include "rose/data/version.h"
#include "sqlite_error.h"
#include "stored_integer.h"

namespace rose::catalog {
namespace fs = std::filesystem;

namespace {

void bind_optional(SQLite::Statement& statement, const char* name,
                   const std::optional<std::string>& value) {
  if (value)
    statement.bind(name, *value);
  else
    statement.bind(name);  // NULL
}

std::optional<std::string> optional_text(const SQLite::Column& column) {
  if (column.isNull()) return std::nullopt;
  return column.getString();
}

constexpr const char* kSampleColumns =
    "s.id, d.adapter, d.root, s.split, s.sequence, s.frame, s.weather, s.left_path, "
    "s.right_path, s.disparity_path, s.disparity_noc_path, s.disparity_right_path, "
    "s.noc_mask_path, s.object_map_path, s.depth_path, s.calibration_path, s.width, s.height, "
    "s.fx, s.fy, s.cx, s.cy, s.baseline_m, s.doffs, s.disparity_scale, s.revision, s.fingerprint, "
    "s.frame_identity";

// How long a writer waits for another one: short transactions make waits of milliseconds; the
// variable exists so that tests can see the end of a wait without sitting through it.
int busy_timeout_ms() {
  const char* text = std::getenv("ROSE_CATALOG_BUSY_TIMEOUT_MS");
  const int value = text ? std::atoi(text) : 0;
  return value > 0 ? value : 10000;
}

// NULL (not recorded) reads as 0.
std::uint64_t stored_identity(const SQLite::Column& column) {
  return column.isNull() ? 0 : from_stored_integer(column.getInt64());
}

// A calibration value stored as NULL (never written so by this toolkit) reads as NaN, not 0.
double stored_real(const SQLite::Column& column) {
  return column.isNull() ? std::nan("") : column.getDouble();
}

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

}  // namespace

// Statements prepared once per connection and reused (reset after each use).
struct Catalog::Statements {
  explicit Statements(SQLite::Database& db)
      : insert_dataset(db,
                       "INSERT INTO datasets (adapter, root) VALUES (?, ?) "
                       "ON CONFLICT (adapter, root) DO NOTHING"),
        find_dataset(db, "SELECT id FROM datasets WHERE adapter = ? AND root = ?"),
        fingerprints(db,
                     "SELECT left_path, id, fingerprint, split, frame_identity FROM samples "
                     "WHERE dataset_id = ?"),
        upsert_sample(db, R"sql(
          INSERT INTO samples (dataset_id, split, sequence, frame, weather, left_path, right_path,
            disparity_path, disparity_noc_path, disparity_right_path, noc_mask_path,
            object_map_path, depth_path, calibration_path, width, height, fx, fy, cx, cy,
            baseline_m, doffs, disparity_scale, fingerprint, frame_identity)
          VALUES (:dataset, :split, :sequence, :frame, :weather, :left, :right, :disparity,
            :disparity_noc, :disparity_right, :noc_mask, :object_map, :depth, :calibration,
            :width, :height, :fx, :fy, :cx, :cy, :baseline, :doffs, :scale, :fingerprint,
            :frame_identity)
          ON CONFLICT (dataset_id, left_path) DO UPDATE SET
            split = excluded.split, sequence = excluded.sequence, frame = excluded.frame,
            weather = excluded.weather, right_path = excluded.right_path,
            disparity_path = excluded.disparity_path,
            disparity_noc_path = excluded.disparity_noc_path,
            disparity_right_path = excluded.disparity_right_path,
            noc_mask_path = excluded.noc_mask_path, object_map_path = excluded.object_map_path,
            depth_path = excluded.depth_path, calibration_path = excluded.calibration_path,
            width = excluded.width, height = excluded.height, fx = excluded.fx,
            fy = excluded.fy, cx = excluded.cx, cy = excluded.cy,
            baseline_m = excluded.baseline_m, doffs = excluded.doffs,
            disparity_scale = excluded.disparity_scale, fingerprint = excluded.fingerprint,
            frame_identity = excluded.frame_identity,
            revision = revision + 1
          RETURNING id)sql"),
        set_frame_identity(db, "UPDATE samples SET frame_identity = ? WHERE id = ?"),
        delete_sample(db, "DELETE FROM samples WHERE id = ?"),
        begin_run(db,
                  "INSERT INTO runs (tool, tool_version, command_line, options_json, pid, "
                  "host) VALUES (?, ?, ?, ?, ?, ?)"),
        finish_run(db,
                   "UPDATE runs SET status = ?, summary_json = ?, "
                   "finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?"),
        record_problem(db, "INSERT INTO run_problems (run_id, path, problem) VALUES (?, ?, ?)") {}

  SQLite::Statement insert_dataset;
  SQLite::Statement find_dataset;
  SQLite::Statement fingerprints;
  SQLite::Statement upsert_sample;
  SQLite::Statement set_frame_identity;
  SQLite::Statement delete_sample;
  SQLite::Statement begin_run;
  SQLite::Statement finish_run;
  SQLite::Statement record_problem;
};

namespace {

// Resets a kept statement whatever happens to the step that uses it. The reset must not throw:
// after a failed step SQLite's reset returns that step's error again, and a destructor that threw
// while the first exception unwinds would terminate the process.
class StatementUse {
 public:
  explicit StatementUse(SQLite::Statement& statement) : statement_(statement) {
    statement_.tryReset();
  }
  ~StatementUse() {
    statement_.tryReset();
    try {
      statement_.clearBindings();
    } catch (...) {
    }
  }
  SQLite::Statement* operator->() { return &statement_; }
  SQLite::Statement& operator*() { return statement_; }

 private:
  SQLite::Statement& statement_;
};

// A database that holds tables is some other program's unless it has a schema version and the
// samples table every catalog schema has had: opening it as a catalog would add the catalog's
// tables to it (or journal it).
void refuse_foreign_database(SQLite::Database& database, const fs::path& path) {
  if (database.execAndGet("PRAGMA user_version").getInt() >= 1 &&
      database.execAndGet("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND "
                          "name = 'samples'")
              .getInt() > 0)
    return;
  SQLite::Statement tables(
      database, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name LIMIT 4");
  std::string names;
  while (tables.executeStep())
    names += (names.empty() ? "" : ", ") + tables.getColumn(0).getString();
  if (!names.empty())
    throw core::FileError(path,
                          "an SQLite database that is not a rose catalog (it holds tables of its "
                          "own: " +
                              names + "); nothing was written to it, give another --db");
}

}  // namespace

std::unique_ptr<Catalog> Catalog::open_to_read(const fs::path& path) {
  require_existing(path);
  return std::make_unique<Catalog>(path, CatalogAccess::kReadOnly);
}

void Catalog::require_existing(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status))
    throw core::FileError(path, "no catalog here (create one with 'rose-synth index')");
  if (!fs::is_regular_file(status))
    throw core::FileError(path, "not a catalog file (a folder, or a special file)");
  if (fs::file_size(path, ec) == 0 && !ec)
    throw core::FileError(path,
                          "an empty file, not a catalog (create one with 'rose-synth index')");
}

Catalog::Catalog(const fs::path& path, CatalogAccess access) : path_(path) {
  try {
    const bool writes = access == CatalogAccess::kReadWrite;
    if (writes && path.has_parent_path()) fs::create_directories(path.parent_path());
    database_ = std::make_unique<SQLite::Database>(
        path.string(),
        writes ? SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE : SQLite::OPEN_READONLY);
    database_->setBusyTimeout(busy_timeout_ms());
    refuse_foreign_database(*database_, path);  // before anything is written to it
    if (!read_only()) database_->exec("PRAGMA journal_mode = WAL");
    database_->exec("PRAGMA synchronous = NORMAL");
    database_->exec("PRAGMA foreign_keys = ON");
    if (!read_only()) {
      migrate_catalog(*database_, kSchemaVersion);
    } else if (schema_version() > kSchemaVersion) {
      migrate_catalog(*database_, kSchemaVersion);  // refuses a newer catalog, writing nothing
    } else if (schema_version() != kSchemaVersion) {
      throw core::FileError(path,
                            "the catalog has schema version " + std::to_string(schema_version()) +
                                " and this toolkit's is " + std::to_string(kSchemaVersion) +
                                (writes ? "; the file is read-only: make it writable once"
                                        : "; this command only reads it: run one that writes "
                                          "it (rose-synth index or run, rose-bench run) once"));
    }
    statements_ = std::make_unique<Statements>(*database_);
  } catch (const SQLite::Exception& error) {
    throw_catalog_error(path, error, "cannot open as a catalog");
  }
}

Catalog::~Catalog() = default;

int Catalog::schema_version() const try {
  return database_->execAndGet("PRAGMA user_version").getInt();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::int64_t Catalog::ensure_dataset(const std::string& adapter, const fs::path& root) try {
  const std::string absolute_root = fs::absolute(root).lexically_normal().generic_string();
  {
    StatementUse insert(statements_->insert_dataset);
    insert->bind(1, adapter);
    insert->bind(2, absolute_root);
    insert->exec();
  }
  StatementUse find(statements_->find_dataset);
  find->bind(1, adapter);
  find->bind(2, absolute_root);
  find->executeStep();
  return find->getColumn(0).getInt64();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::vector<DatasetRecord> Catalog::datasets() const try {
  SQLite::Statement query(*database_, "SELECT id, adapter, root FROM datasets ORDER BY id");
  std::vector<DatasetRecord> records;
  while (query.executeStep())
    records.push_back({query.getColumn(0).getInt64(), query.getColumn(1).getString(),
                       query.getColumn(2).getString()});
  return records;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::unordered_map<std::string, StoredFingerprint> Catalog::sample_fingerprints(
    std::int64_t dataset_id) const try {
  StatementUse query(statements_->fingerprints);
  query->bind(1, dataset_id);
  std::unordered_map<std::string, StoredFingerprint> stored;
  while (query->executeStep()) {
    stored.emplace(
        query->getColumn(0).getString(),
        StoredFingerprint{query->getColumn(1).getInt64(),
                          from_stored_integer(query->getColumn(2).getInt64()),
                          query->getColumn(3).getString(), stored_identity(query->getColumn(4))});
  }
  return stored;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::int64_t Catalog::upsert_sample(std::int64_t dataset_id, const data::StereoSample& sample,
                                    std::uint64_t fingerprint, std::uint64_t frame_identity) try {
  const data::SampleFiles& files = sample.files;
  const data::Calibration& calibration = sample.calibration;
  for (const double value : {calibration.fx, calibration.fy, calibration.cx, calibration.cy,
                             calibration.baseline_m, calibration.doffs})
    if (!std::isfinite(value))
      throw core::FileError(files.calibration.value_or(files.left),
                            "the calibration has a value that is not a finite number");
  StatementUse upsert(statements_->upsert_sample);
  upsert->bind(":dataset", dataset_id);
  upsert->bind(":split", sample.split);
  upsert->bind(":sequence", sample.sequence);
  upsert->bind(":frame", sample.frame);
  upsert->bind(":weather", sample.weather);
  upsert->bind(":left", files.left);
  upsert->bind(":right", files.right);
  bind_optional(*upsert, ":disparity", files.disparity);
  bind_optional(*upsert, ":disparity_noc", files.disparity_noc);
  bind_optional(*upsert, ":disparity_right", files.disparity_right);
  bind_optional(*upsert, ":noc_mask", files.noc_mask);
  bind_optional(*upsert, ":object_map", files.object_map);
  bind_optional(*upsert, ":depth", files.depth);
  bind_optional(*upsert, ":calibration", files.calibration);
  upsert->bind(":width", sample.width);
  upsert->bind(":height", sample.height);
  upsert->bind(":fx", calibration.fx);
  upsert->bind(":fy", calibration.fy);
  upsert->bind(":cx", calibration.cx);
  upsert->bind(":cy", calibration.cy);
  upsert->bind(":baseline", calibration.baseline_m);
  upsert->bind(":doffs", calibration.doffs);
  upsert->bind(":scale", sample.disparity_scale);
  upsert->bind(":fingerprint", to_stored_integer(fingerprint));
  if (frame_identity != 0)
    upsert->bind(":frame_identity", to_stored_integer(frame_identity));
  else
    upsert->bind(":frame_identity");
  upsert->executeStep();
  return upsert->getColumn(0).getInt64();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

void Catalog::set_frame_identity(std::int64_t sample_id, std::uint64_t frame_identity) try {
  StatementUse update(statements_->set_frame_identity);
  update->bind(1, to_stored_integer(frame_identity));
  update->bind(2, sample_id);
  update->exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

void Catalog::delete_sample(std::int64_t sample_id) try {
  StatementUse remove(statements_->delete_sample);
  remove->bind(1, sample_id);
  remove->exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::vector<CatalogSample> Catalog::samples(const SampleFilter& filter) const try {
  std::string sql = std::string("SELECT ") + kSampleColumns +
                    " FROM samples s JOIN datasets d ON d.id = s.dataset_id WHERE 1";
  if (filter.dataset) sql += " AND d.adapter = :dataset";
  if (filter.split) sql += " AND s.split = :split";
  if (filter.weather) sql += " AND s.weather = :weather";
  if (!filter.sequences.empty())
    sql += " AND s.sequence IN (SELECT value FROM json_each(:sequences))";
  sql += " ORDER BY s.id";
  SQLite::Statement query(*database_, sql);
  if (filter.dataset) query.bind(":dataset", *filter.dataset);
  if (filter.split) query.bind(":split", *filter.split);
  if (filter.weather) query.bind(":weather", *filter.weather);
  if (!filter.sequences.empty()) query.bind(":sequences", nlohmann::json(filter.sequences).dump());

  std::vector<CatalogSample> rows;
  while (query.executeStep()) {
    CatalogSample row;
    data::StereoSample& s = row.sample;
    int c = 0;
    s.id = query.getColumn(c++).getInt64();
    s.dataset = query.getColumn(c++).getString();
    row.root = query.getColumn(c++).getString();
    s.split = query.getColumn(c++).getString();
    s.sequence = query.getColumn(c++).getString();
    s.frame = query.getColumn(c++).getString();
    s.weather = query.getColumn(c++).getString();
    s.files.left = query.getColumn(c++).getString();
    s.files.right = query.getColumn(c++).getString();
    s.files.disparity = optional_text(query.getColumn(c++));
    s.files.disparity_noc = optional_text(query.getColumn(c++));
    s.files.disparity_right = optional_text(query.getColumn(c++));
    s.files.noc_mask = optional_text(query.getColumn(c++));
    s.files.object_map = optional_text(query.getColumn(c++));
    s.files.depth = optional_text(query.getColumn(c++));
    s.files.calibration = optional_text(query.getColumn(c++));
    s.width = query.getColumn(c++).getInt();
    s.height = query.getColumn(c++).getInt();
    s.calibration.fx = stored_real(query.getColumn(c++));
    s.calibration.fy = stored_real(query.getColumn(c++));
    s.calibration.cx = stored_real(query.getColumn(c++));
    s.calibration.cy = stored_real(query.getColumn(c++));
    s.calibration.baseline_m = stored_real(query.getColumn(c++));
    s.calibration.doffs = stored_real(query.getColumn(c++));
    s.disparity_scale = query.getColumn(c++).getDouble();
    row.revision = query.getColumn(c++).getInt64();
    row.fingerprint = from_stored_integer(query.getColumn(c++).getInt64());
    row.frame_identity = stored_identity(query.getColumn(c++));
    rows.push_back(std::move(row));
  }
  return rows;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::int64_t Catalog::sample_count() const try {
  return database_->execAndGet("SELECT count(*) FROM samples").getInt64();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::int64_t Catalog::begin_run(const std::string& tool, const std::string& command_line,
                                const std::string& options_json) try {
  StatementUse insert(statements_->begin_run);
  insert->bind(1, tool);
  insert->bind(2, std::string(version()) + "+" + git_revision());
  insert->bind(3, command_line);
  insert->bind(4, options_json);
  insert->bind(5, static_cast<std::int64_t>(::getpid()));
  insert->bind(6, host_name());
  mark_interrupted_runs();
  insert->exec();
  return database_->getLastInsertRowid();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

const char* run_status_name(RunStatus status) {
  switch (status) {
    case RunStatus::kRunning:
      return "running";
    case RunStatus::kDone:
      return "done";
    case RunStatus::kDoneWithFailures:
      return "done_with_failures";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "running";
}

void Catalog::finish_run(std::int64_t run_id, RunStatus status,
                         const std::string& summary_json) try {
  StatementUse update(statements_->finish_run);
  update->bind(1, run_status_name(status));
  update->bind(2, summary_json);
  update->bind(3, run_id);
  update->exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

void Catalog::record_problem(std::int64_t run_id, const std::string& path,
                             const std::string& problem) try {
  StatementUse insert(statements_->record_problem);
  insert->bind(1, run_id);
  insert->bind(2, path);
  insert->bind(3, core::stored_problem(problem));
  insert->exec();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::vector<RunProblem> Catalog::run_problems(std::int64_t run_id) const try {
  SQLite::Statement query(*database_,
                          "SELECT path, problem FROM run_problems WHERE run_id = ? ORDER BY id");
  query.bind(1, run_id);
  std::vector<RunProblem> problems;
  while (query.executeStep())
    problems.push_back({query.getColumn(0).getString(), query.getColumn(1).getString()});
  return problems;
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

std::size_t Catalog::mark_interrupted_runs() try {
  SQLite::Statement running(*database_, "SELECT id, pid, host FROM runs WHERE status = 'running'");
  std::vector<std::int64_t> gone;
  const std::string host = host_name();
  while (running.executeStep()) {
    // Runs of schema 4 have no process; runs of another host cannot be checked from here.
    if (running.getColumn(1).isNull() || running.getColumn(2).getString() != host) continue;
    const std::int64_t pid = running.getColumn(1).getInt64();
    if (pid != ::getpid() && !core::process_exists(pid))
      gone.push_back(running.getColumn(0).getInt64());
  }
  for (const std::int64_t id : gone)
    finish_run(
        id, RunStatus::kInterrupted,
        R"json({"error": "the process ended without finishing the run (killed or crashed)"})json");
  return gone.size();
} catch (const SQLite::Exception& error) {
  throw_catalog_error(path_, error);
}

void Catalog::write_transaction(const std::function<void()>& work) {
  try {
    SQLite::Transaction transaction(*database_, SQLite::TransactionBehavior::IMMEDIATE);
    work();
    transaction.commit();
  } catch (const SQLite::Exception& error) {
    throw_catalog_error(path_, error);
  }
}

bool Catalog::read_only() const { return sqlite3_db_readonly(database_->getHandle(), "main") == 1; }

void Catalog::require_writable() const {
  if (read_only())
    throw core::FileError(path_,
                          "the catalog is read-only (check the file's and its folder's "
                          "permissions); this command writes to it");
}

SQLite::Database& catalog_connection(Catalog& catalog) { return *catalog.database_; }

}  // namespace rose::catalog
