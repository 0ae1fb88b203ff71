// The renditions table: what is recorded reads back field for field, a rendition's identity (its
// folder), what counts as current, how shard catalogs merge, and how rows of older schemas get
// their split labels and their identity.

#include "rose/catalog/rendition_store.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "catalog_connection.h"
#include "rose/core/error.h"
#include "rose/data/rendition_name.h"
#include "test_support.h"

namespace rose::catalog {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

// A catalog with the given frames indexed under `root`; returns the sample ids in order.
std::vector<std::int64_t> index_frames(Catalog& catalog, const fs::path& root,
                                       const std::vector<std::string>& frames) {
  const std::int64_t dataset = catalog.ensure_dataset("kitti2015", root);
  std::vector<std::int64_t> ids;
  for (const std::string& frame : frames)
    ids.push_back(
        catalog.upsert_sample(dataset, testing::kitti2015_sample(frame), 1000 + ids.size()));
  return ids;
}

// A finished rendition written under `name` (its folder and split label).
RenditionRecord named_record(std::int64_t sample_id, const std::string& weather, int severity,
                             const data::RenditionName& name) {
  RenditionRecord r;
  r.sample_id = sample_id;
  r.weather = weather;
  r.severity = severity;
  r.status = RenditionStatus::kDone;
  r.translator = "physics:" + weather;
  r.translator_version = "2";
  r.parameters_json = R"({"visibility_m":60})";
  r.seed = 0xFFFFFFFFFFFFFFFFULL;  // above INT64_MAX: stored as its two's complement
  r.output_root = "/out";
  r.folder = name.folder;
  r.split_label = name.split_label;
  r.sample_fingerprint = 0x8000000000000001ULL;
  r.recipe_hash = "abc123";
  r.left_path = name.folder + "/kitti2015/l.png";
  r.right_path = name.folder + "/kitti2015/r.png";
  r.left_hash = "11";
  r.right_hash = "22";
  r.consistency = 0.25;
  r.pair_consistency = 3.5;
  r.view_consistency = 1.75;
  r.left_change = 12.5;
  r.left_bytes = 1234;
  r.right_bytes = 5678;
  return r;
}

RenditionRecord done_record(std::int64_t sample_id, const std::string& weather, int severity,
                            int default_severity = 3) {
  return named_record(sample_id, weather, severity,
                      data::preset_rendition_name(weather, severity, default_severity));
}

TEST(RenditionStore, ARecordReadsBackFieldForField) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto ids = index_frames(catalog, folder / "kitti", {"000000_10"});
  RenditionStore store(catalog);
  const RenditionRecord written = done_record(ids[0], "fog", 5);
  store.record(written);
  const std::vector<RenditionRecord> rows = store.all();
  ASSERT_EQ(rows.size(), 1u);
  const RenditionRecord& read = rows[0];
  EXPECT_GT(read.id, 0);
  EXPECT_EQ(read.sample_id, written.sample_id);
  EXPECT_EQ(read.weather, "fog");
  EXPECT_EQ(read.severity, 5);
  EXPECT_EQ(read.status, RenditionStatus::kDone);
  EXPECT_EQ(read.translator, written.translator);
  EXPECT_EQ(read.translator_version, "2");
  EXPECT_EQ(read.parameters_json, written.parameters_json);
  EXPECT_EQ(read.seed, written.seed);
  EXPECT_EQ(read.output_root, "/out");
  EXPECT_EQ(read.folder, "fog_s5");
  EXPECT_EQ(read.split_label, "syn-fog-s5");
  EXPECT_EQ(read.sample_fingerprint, written.sample_fingerprint);
  EXPECT_EQ(read.recipe_hash, "abc123");
  EXPECT_EQ(read.left_path, written.left_path);
  EXPECT_EQ(read.right_path, written.right_path);
  EXPECT_EQ(read.left_hash, "11");
  EXPECT_EQ(read.right_hash, "22");
  EXPECT_EQ(read.consistency, 0.25);
  EXPECT_EQ(read.pair_consistency, 3.5);
  EXPECT_EQ(read.view_consistency, 1.75);
  EXPECT_EQ(read.left_change, 12.5);
  EXPECT_EQ(read.left_bytes, 1234);
  EXPECT_EQ(read.right_bytes, 5678);
  EXPECT_EQ(read.problem, "");

  // The same (sample, folder) replaces the row and keeps its id.
  RenditionRecord failed = written;
  failed.status = RenditionStatus::kFailed;
  failed.consistency.reset();
  failed.view_consistency.reset();
  failed.problem = "the translator threw";
  store.record(failed);
  const std::vector<RenditionRecord> again = store.all("fog");
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].id, read.id);
  EXPECT_EQ(again[0].status, RenditionStatus::kFailed);
  EXPECT_FALSE(again[0].consistency);
  EXPECT_FALSE(again[0].view_consistency);  // replaced by NULL, not kept from the row before
  EXPECT_EQ(again[0].problem, "the translator threw");
  EXPECT_TRUE(store.all("rain").empty());
}

// A network's renditions are all at severity 0; its name, in the folder, tells them apart.
RenditionRecord network_record(std::int64_t sample_id, const std::string& weather,
                               const std::string& network) {
  RenditionRecord r =
      named_record(sample_id, weather, 0, data::network_rendition_name(weather, network));
  r.translator = "torchscript";
  return r;
}

TEST(RenditionStore, TwoNetworksForOneWeatherKeepTheirOwnRows) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto ids = index_frames(catalog, folder / "kitti", {"000000_10"});
  RenditionStore store(catalog);
  store.record(network_record(ids[0], "night", "turbo"));
  RenditionRecord other = network_record(ids[0], "night", "unit");
  other.recipe_hash = "def456";
  store.record(other);
  store.record(done_record(ids[0], "night", 3));  // the physics night beside them
  const std::vector<RenditionRecord> rows = store.all("night");
  ASSERT_EQ(rows.size(), 3u);
  std::set<std::string> labels;
  for (const RenditionRecord& r : rows) labels.insert(r.split_label);
  EXPECT_EQ(labels, (std::set<std::string>{"syn-night", "syn-night-turbo", "syn-night-unit"}));
  const auto recorded = store.recorded();
  EXPECT_EQ(recorded.at({ids[0], "night_turbo"}).recipe_hash, "abc123");
  EXPECT_EQ(recorded.at({ids[0], "night_unit"}).recipe_hash, "def456");
  RenditionRecord nameless = other;
  nameless.folder.clear();
  EXPECT_THROW(store.record(nameless), std::invalid_argument);
}

TEST(RenditionStore, CurrentMeansNotFailedSameFilesSameRecipeFilesOnDisk) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto ids = index_frames(catalog, folder / "kitti", {"000000_10"});
  const CatalogSample row = catalog.samples().at(0);
  RenditionStore store(catalog);
  RenditionRecord record = done_record(ids[0], "rain", 3);
  record.sample_fingerprint = row.fingerprint;
  record.output_root = (folder / "out").string();
  testing::write_bytes(folder / "out" / record.left_path, "left bytes");
  testing::write_bytes(folder / "out" / record.right_path, "right");
  record.left_bytes = 10;
  record.right_bytes = 5;
  store.record(record);
  const RecordedRendition recorded = store.recorded().at({ids[0], "rain"});
  EXPECT_TRUE(is_current(recorded, row, "abc123"));
  // Done means on disk: a file gone, or of another size than written, is not current.
  RecordedRendition shorter = recorded;
  shorter.right_bytes = 6;
  EXPECT_FALSE(is_current(shorter, row, "abc123"));
  RecordedRendition unsized = recorded;  // recorded before sizes were: existence is checked
  unsized.left_bytes.reset();
  unsized.right_bytes.reset();
  EXPECT_TRUE(is_current(unsized, row, "abc123"));
  RecordedRendition elsewhere = unsized;
  elsewhere.output_root = (folder / "moved").string();
  EXPECT_FALSE(is_current(elsewhere, row, "abc123"));
  EXPECT_FALSE(is_current(recorded, row, "another recipe"));
  CatalogSample changed = row;
  changed.fingerprint += 1;
  EXPECT_FALSE(is_current(recorded, changed, "abc123"));
  EXPECT_FALSE(made_from_current_files(0, row));  // unknown fingerprint: never current
  RecordedRendition failed = recorded;
  failed.status = RenditionStatus::kFailed;
  EXPECT_FALSE(is_current(failed, row, "abc123"));
  RecordedRendition rejected = recorded;
  rejected.status = RenditionStatus::kRejected;  // rejected renditions are made, only filtered
  EXPECT_TRUE(is_current(rejected, row, "abc123"));
}

TEST(RenditionStore, StatusNamesAreTheCatalogs) {
  for (const RenditionStatus status :
       {RenditionStatus::kDone, RenditionStatus::kFailed, RenditionStatus::kRejected})
    EXPECT_EQ(rendition_status_from_name(rendition_status_name(status)), status);
  EXPECT_STREQ(rendition_status_name(RenditionStatus::kRejected), "rejected");
  EXPECT_THROW(rendition_status_from_name("finished"), std::invalid_argument);
}

TEST(RenditionStore, MergingAShardMatchesSamplesByPathAndNeverLetsAFailureReplaceWork) {
  TemporaryFolder folder;
  const fs::path root = folder / "kitti";
  Catalog main(folder / "main.db");
  // The main catalog indexed the frames in another order: ids differ from the shard's.
  const auto main_ids = index_frames(main, root, {"000002_10", "000001_10", "000000_10"});
  RenditionStore main_store(main);
  main_store.record(done_record(main_ids[1], "fog", 3));  // 000001_10 done here
  {
    Catalog shard(folder / "shard.db");
    const auto ids = index_frames(shard, root, {"000000_10", "000001_10"});
    RenditionStore store(shard);
    RenditionRecord first = done_record(ids[0], "fog", 3);
    first.left_hash = "from-shard";
    first.view_consistency = 6.5;
    store.record(first);
    RenditionRecord failure = done_record(ids[1], "fog", 3);
    failure.status = RenditionStatus::kFailed;
    failure.problem = "out of memory";
    store.record(failure);
  }
  main_store.merge_shard((folder / "shard.db").string());
  std::map<std::int64_t, RenditionRecord> by_sample;
  for (RenditionRecord& r : main_store.all()) by_sample[r.sample_id] = std::move(r);
  ASSERT_EQ(by_sample.size(), 2u);
  EXPECT_EQ(by_sample.at(main_ids[2]).left_hash, "from-shard");  // 000000_10, by its path
  EXPECT_EQ(by_sample.at(main_ids[2]).split_label, "syn-fog");
  EXPECT_EQ(by_sample.at(main_ids[2]).view_consistency, 6.5);           // every score comes along
  EXPECT_EQ(by_sample.at(main_ids[1]).status, RenditionStatus::kDone);  // the failure lost
  EXPECT_EQ(by_sample.at(main_ids[2]).run_id, 0);  // the shard's runs are not this catalog's
  EXPECT_THROW(main_store.merge_shard((folder / "missing.db").string()), core::FileError);
}

TEST(RenditionStore, RowsOfSchemaSixGetTheirSplitLabelsFromTheirFolders) {
  TemporaryFolder folder;
  const fs::path path = folder / "old.db";
  {
    Catalog catalog(path);
    const auto ids = index_frames(catalog, folder / "kitti", {"a", "b", "c"});
    RenditionStore store(catalog);
    store.record(done_record(ids[0], "fog", 3));
    store.record(done_record(ids[1], "rain", 5));
    RenditionRecord network = done_record(ids[2], "night", 0);
    network.folder = "night_turbo";
    store.record(network);
  }
  {
    // Back to version 6, as a catalog written before split labels were recorded.
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec(
        "ALTER TABLE renditions DROP COLUMN left_bytes; ALTER TABLE renditions DROP COLUMN "
        "right_bytes; ALTER TABLE samples DROP COLUMN frame_identity; "
        "ALTER TABLE renditions DROP COLUMN view_consistency; "
        "DROP TABLE training_checkpoints; ALTER TABLE benchmarks DROP COLUMN weights_hash; "
        "DROP TABLE training_samples; "
        "ALTER TABLE renditions DROP COLUMN split_label; DROP TABLE benchmark_panels; "
        "ALTER TABLE renditions DROP COLUMN pair_consistency; "
        "ALTER TABLE benchmarks DROP COLUMN max_disparity; "
        "ALTER TABLE benchmarks DROP COLUMN interpolate; PRAGMA user_version = 6");
  }
  Catalog catalog(path);
  EXPECT_EQ(catalog.schema_version(), Catalog::kSchemaVersion);
  std::map<std::string, std::string> labels;
  for (const RenditionRecord& r : RenditionStore(catalog).all()) labels[r.folder] = r.split_label;
  EXPECT_EQ(labels.at("fog"), "syn-fog");
  EXPECT_EQ(labels.at("rain_s5"), "syn-rain-s5");
  EXPECT_EQ(labels.at("night_turbo"), "syn-night-turbo");
}

TEST(RenditionStore, RowsOfSchemaTwelveReadWithoutAViewScoreAndGetOneWhenRecordedAgain) {
  TemporaryFolder folder;
  const fs::path path = folder / "old.db";
  std::vector<std::int64_t> ids;
  {
    Catalog catalog(path);
    ids = index_frames(catalog, folder / "kitti", {"a"});
    RenditionStore(catalog).record(done_record(ids[0], "rain", 3));
  }
  {
    // Back to version 12, as a catalog written before the view consistency was recorded.
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec(
        "ALTER TABLE renditions DROP COLUMN left_bytes; ALTER TABLE renditions DROP COLUMN "
        "right_bytes; ALTER TABLE samples DROP COLUMN frame_identity; "
        "ALTER TABLE renditions DROP COLUMN view_consistency; PRAGMA user_version = 12");
  }
  {
    // A command that only reads the catalog refuses the old schema and changes nothing...
    EXPECT_THROW(Catalog(path, CatalogAccess::kReadOnly), core::FileError);
    SQLite::Database db(path.string(), SQLite::OPEN_READONLY);
    EXPECT_EQ(db.execAndGet("PRAGMA user_version").getInt(), 12);
  }
  // ... one that writes it migrates it; the old row keeps its scores and has no view score.
  Catalog catalog(path);
  EXPECT_EQ(catalog.schema_version(), Catalog::kSchemaVersion);
  RenditionStore store(catalog);
  std::vector<RenditionRecord> rows = store.all();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].consistency, 0.25);
  EXPECT_EQ(rows[0].pair_consistency, 3.5);
  EXPECT_FALSE(rows[0].view_consistency);
  // Re-scored (a run with --force records the rendition again), it has one.
  RenditionRecord rescored = rows[0];
  rescored.view_consistency = 4.0;
  store.record(rescored);
  rows = store.all();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, rescored.id);
  EXPECT_EQ(rows[0].view_consistency, 4.0);
}

TEST(RenditionStore, RowsOfSchemaEightKeepTheirIdsAndAreKeyedByFolder) {
  TemporaryFolder folder;
  const fs::path path = folder / "old.db";
  std::vector<std::int64_t> ids;
  std::int64_t run = 0;
  {
    Catalog catalog(path);
    ids = index_frames(catalog, folder / "kitti", {"a", "b"});
    run = catalog.begin_run("rose-synth run", "1", "{}");
  }
  {
    // The renditions table as schema 8 had it: unique per (sample, weather, severity).
    SQLite::Database db(path.string(), SQLite::OPEN_READWRITE);
    db.exec(R"sql(
      ALTER TABLE samples DROP COLUMN frame_identity;
      DROP TABLE training_checkpoints;
      ALTER TABLE benchmarks DROP COLUMN weights_hash;
      DROP TABLE training_samples;
      DROP TABLE renditions;
      CREATE TABLE renditions (id INTEGER PRIMARY KEY,
        sample_id INTEGER NOT NULL REFERENCES samples(id) ON DELETE CASCADE,
        weather TEXT NOT NULL, severity INTEGER NOT NULL,
        status TEXT NOT NULL CHECK (status IN ('done', 'failed', 'rejected')),
        sample_revision INTEGER NOT NULL, translator TEXT NOT NULL,
        translator_version TEXT NOT NULL, parameters_json TEXT NOT NULL, seed INTEGER NOT NULL,
        output_root TEXT, left_path TEXT, right_path TEXT, left_hash TEXT, right_hash TEXT,
        consistency REAL, left_change REAL, problem TEXT,
        run_id INTEGER REFERENCES runs(id) ON DELETE SET NULL,
        created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
        UNIQUE (sample_id, weather, severity));
      CREATE INDEX renditions_by_weather ON renditions (weather, status);
      ALTER TABLE renditions ADD COLUMN sample_fingerprint INTEGER NOT NULL DEFAULT 0;
      ALTER TABLE renditions ADD COLUMN recipe_hash TEXT NOT NULL DEFAULT '';
      ALTER TABLE renditions ADD COLUMN folder TEXT NOT NULL DEFAULT '';
      ALTER TABLE renditions ADD COLUMN split_label TEXT NOT NULL DEFAULT '';
      ALTER TABLE renditions ADD COLUMN pair_consistency REAL;
      PRAGMA user_version = 8;
    )sql");
    // Rows as a sqlite3 shell (foreign keys off) can leave them, too.
    db.exec("PRAGMA foreign_keys = OFF");
    SQLite::Statement insert(
        db,
        "INSERT INTO renditions (id, sample_id, weather, severity, status, sample_revision, "
        "translator, translator_version, parameters_json, seed, folder, split_label, "
        "pair_consistency, run_id, created_at) "
        "VALUES (?1, ?2, ?3, ?4, ?5, 1, 't', '1', '{}', 7, ?6, ?7, 1.5, ?8, ?9)");
    const auto add = [&](int id, std::int64_t sample, const char* weather, int severity,
                         const char* status, const char* folder_name, std::int64_t run_id,
                         const char* created_at) {
      insert.reset();
      insert.bind(1, id);
      insert.bind(2, sample);
      insert.bind(3, weather);
      insert.bind(4, severity);
      insert.bind(5, status);
      insert.bind(6, folder_name);
      insert.bind(7, "");  // split labels are migration 7's, tested above
      insert.bind(8, run_id);
      insert.bind(9, created_at);
      insert.exec();
    };
    add(40, ids[0], "night", 0, "done", "night_turbo", run, "2026-01-01T00:00:00Z");
    add(41, ids[0], "fog", 3, "done", "fog", run, "2026-01-01T00:00:00Z");
    // Fog's default severity became 4: the same folder, written again later, then a failure.
    add(43, ids[0], "fog", 4, "done", "fog", run + 7, "2026-02-01T00:00:00Z");
    add(44, ids[0], "fog", 5, "failed", "fog", run, "2026-03-01T00:00:00Z");
    add(42, ids[1], "rain", 2, "failed", "", run, "2026-01-01T00:00:00Z");  // before schema 5
    add(45, ids[1] + 100, "rain", 3, "done", "rain", run, "2026-01-01T00:00:00Z");  // no sample
  }
  Catalog catalog(path);
  EXPECT_EQ(catalog.schema_version(), Catalog::kSchemaVersion);
  RenditionStore store(catalog);
  std::map<std::string, RenditionRecord> by_folder;
  for (RenditionRecord& r : store.all()) by_folder[r.folder] = std::move(r);
  ASSERT_EQ(by_folder.size(), 2u);
  EXPECT_EQ(by_folder.at("night_turbo").id, 40);  // benchmark items refer to these ids
  EXPECT_EQ(by_folder.at("night_turbo").run_id, run);
  EXPECT_EQ(by_folder.at("night_turbo").pair_consistency, 1.5);
  // The fog folder's files are those the newest finished row wrote; its run is gone (NULL).
  EXPECT_EQ(by_folder.at("fog").id, 43);
  EXPECT_EQ(by_folder.at("fog").severity, 4);
  EXPECT_EQ(by_folder.at("fog").run_id, 0);
  SQLite::Statement violations(catalog_connection(catalog), "PRAGMA foreign_key_check");
  EXPECT_FALSE(violations.executeStep());
  EXPECT_EQ(
      catalog_connection(catalog)
          .execAndGet("SELECT count(*) FROM sqlite_master WHERE name = 'renditions_by_weather'")
          .getInt(),
      1);

  // A second network for night now has a row of its own.
  store.record(network_record(ids[0], "night", "unit"));
  EXPECT_EQ(store.all("night").size(), 2u);
  EXPECT_EQ(store.recorded().count({ids[0], "night_turbo"}), 1u);
  // Deleting a sample still takes its renditions along.
  catalog_connection(catalog).exec("DELETE FROM samples WHERE id = " + std::to_string(ids[0]));
  EXPECT_TRUE(store.all().empty());
}

TEST(RenditionStore, ReplacingARowTakesTheNewSeverity) {
  // The default severity of a preset changed: its folder ("fog") now holds another severity.
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto ids = index_frames(catalog, folder / "kitti", {"000000_10"});
  RenditionStore store(catalog);
  store.record(done_record(ids[0], "fog", 3, 3));
  store.record(done_record(ids[0], "fog", 4, 4));
  const std::vector<RenditionRecord> rows = store.all();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].folder, "fog");
  EXPECT_EQ(rows[0].severity, 4);
}

}  // namespace
}  // namespace rose::catalog
