#pragma once

// The catalog: one SQLite file per dataset project that records what exists (datasets, samples),
// what was done (runs, with tool version and resolved options) and what went wrong (problems).
// Later modules add their tables (renditions, benchmark results, training runs) through the same
// migration mechanism.
//
// Concurrency: a Catalog object is one connection and is not thread-safe; a job has one writer
// thread that owns it and batches its writes in transactions (write_transaction). The file is in
// WAL mode, so readers in other processes are not blocked.
//
// Errors: where the database refuses an operation, every method of libcatalog throws one of
// catalog_error.h's errors naming the file (busy, locked, damaged, or any other); no SQLite
// exception leaves the library.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "rose/catalog/catalog_error.h"
#include "rose/core/error.h"
#include "rose/data/stereo_sample.h"

namespace SQLite {
class Database;
}

namespace rose::catalog {

struct DatasetRecord {
  std::int64_t id = 0;
  std::string adapter;         // registry name
  std::filesystem::path root;  // absolute
};

struct CatalogSample {
  data::StereoSample sample;  // paths relative to `root`
  std::filesystem::path root;
  std::int64_t revision = 1;      // increases each time a file of the sample changed
  std::uint64_t fingerprint = 0;  // of its files when indexed (sample_inspection.h)
  // data::frame_identity of its left image when indexed; 0 when the catalog has none yet (indexed
  // before schema 14, until the next index): frame_identity() in indexed_sample.h computes it.
  std::uint64_t frame_identity = 0;
};

struct SampleFilter {
  std::optional<std::string> dataset;  // adapter name
  std::optional<std::string> split;
  std::optional<std::string> weather;
  std::vector<std::string> sequences;  // any of these; empty: every sequence
};

struct StoredFingerprint {
  std::int64_t sample_id = 0;
  std::uint64_t fingerprint = 0;
  std::string split;
  std::uint64_t frame_identity = 0;  // 0: not recorded
};

struct RunProblem {
  std::string path;
  std::string problem;
};

// How a run ended ("running" until then), as runs.status stores it.
enum class RunStatus { kRunning, kDone, kDoneWithFailures, kFailed, kInterrupted };
// "running", "done", "done_with_failures", "failed", "interrupted"
const char* run_status_name(RunStatus status);

// How a command uses a catalog: one that only reads it never changes the file, not even to
// migrate its schema.
enum class CatalogAccess { kReadWrite, kReadOnly };

class Catalog {
 public:
  // The schema version this build writes; older files are migrated on open.
  static constexpr int kSchemaVersion = 15;

  // kReadWrite: opens or creates the file and migrates it to kSchemaVersion. kReadOnly: opens an
  // existing file without writing to it, and refuses one of an older schema (saying to run a
  // command that writes it once). Throws FileError when the file is not a SQLite database, is
  // another program's database, or was written by a newer toolkit.
  explicit Catalog(const std::filesystem::path& path,
                   CatalogAccess access = CatalogAccess::kReadWrite);
  ~Catalog();

  // Throws FileError unless `path` is a non-empty file: what a command that reads a catalog (or
  // merges a shard) needs before opening it, since opening would make any other path a new,
  // empty catalog.
  static void require_existing(const std::filesystem::path& path);
  // An existing catalog opened for reading (require_existing, then kReadOnly): what a command
  // that only reads opens.
  static std::unique_ptr<Catalog> open_to_read(const std::filesystem::path& path);
  Catalog(const Catalog&) = delete;
  Catalog& operator=(const Catalog&) = delete;

  const std::filesystem::path& path() const { return path_; }
  int schema_version() const;

  // The id of the dataset (adapter, root), created if new. `root` is made absolute.
  std::int64_t ensure_dataset(const std::string& adapter, const std::filesystem::path& root);
  std::vector<DatasetRecord> datasets() const;

  // What the catalog holds of a dataset's samples, keyed by left-image path.
  std::unordered_map<std::string, StoredFingerprint> sample_fingerprints(
      std::int64_t dataset_id) const;

  // Inserts a sample or updates the one with the same (dataset, left path), which keeps its id;
  // an update increases its revision. Returns the sample id. frame_identity 0: not recorded.
  std::int64_t upsert_sample(std::int64_t dataset_id, const data::StereoSample& sample,
                             std::uint64_t fingerprint, std::uint64_t frame_identity = 0);
  // Records the frame identity of a sample indexed before the catalog kept them.
  void set_frame_identity(std::int64_t sample_id, std::uint64_t frame_identity);
  void delete_sample(std::int64_t sample_id);

  std::vector<CatalogSample> samples(const SampleFilter& filter = {}) const;
  std::int64_t sample_count() const;

  // Runs: one row per tool invocation, for reproducibility. A run records its process; runs still
  // marked running whose process on this host is gone (killed, crashed) are marked "interrupted"
  // when the next run begins.
  std::int64_t begin_run(const std::string& tool, const std::string& command_line,
                         const std::string& options_json);
  void finish_run(std::int64_t run_id, RunStatus status, const std::string& summary_json);
  void record_problem(std::int64_t run_id, const std::string& path, const std::string& problem);
  std::vector<RunProblem> run_problems(std::int64_t run_id) const;

  // Marks runs whose process is gone as "interrupted"; returns how many.
  std::size_t mark_interrupted_runs();

  // Runs `work` inside one write transaction (BEGIN IMMEDIATE, so that it waits for another
  // writer up front instead of failing half-way): committed when it returns, rolled back if it
  // throws. Keep `work` short: compute first, then write. A catalog another writer holds past the
  // busy timeout is a CatalogBusyError.
  void write_transaction(const std::function<void()>& work);

  // Whether the file could only be opened for reading (permissions, a read-only medium).
  bool read_only() const;
  // Throws FileError naming the catalog when it is read-only; called before a job writes.
  void require_writable() const;

 private:
  // libcatalog's stores keep their tables in the same connection (src/catalog_connection.h).
  friend SQLite::Database& catalog_connection(Catalog& catalog);

  struct Statements;
  std::filesystem::path path_;
  std::unique_ptr<SQLite::Database> database_;
  std::unique_ptr<Statements> statements_;
};

}  // namespace rose::catalog
