#include "rose/catalog/catalog.h"

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "catalog_connection.h"
#include "rose/core/error.h"
#include "test_support.h"

namespace rose::catalog {
namespace {

using testing::TemporaryFolder;

// A connection to `path` that waits only 50 ms for another writer.
std::unique_ptr<Catalog> impatient_writer(const std::filesystem::path& path) {
  ::setenv("ROSE_CATALOG_BUSY_TIMEOUT_MS", "50", 1);
  auto writer = std::make_unique<Catalog>(path);
  ::unsetenv("ROSE_CATALOG_BUSY_TIMEOUT_MS");
  return writer;
}

TEST(Catalog, CreatesTheNewestSchemaInWalMode) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  EXPECT_EQ(catalog.schema_version(), Catalog::kSchemaVersion);
  EXPECT_EQ(catalog_connection(catalog).execAndGet("PRAGMA journal_mode").getString(), "wal");
  EXPECT_EQ(catalog_connection(catalog).execAndGet("PRAGMA foreign_keys").getInt(), 1);
  EXPECT_EQ(catalog_connection(catalog).execAndGet("PRAGMA synchronous").getInt(), 1);  // NORMAL
}

// A write that waits past the busy timeout for another writer is the toolkit's own error, naming
// the catalog (a caller may keep the work and try again), and any other SQLite failure of a write
// a FileError naming it: no SQLite exception leaves a write.
TEST(Catalog, AWriteThatCannotTakeTheCatalogIsTheToolkitsOwnError) {
  TemporaryFolder folder;
  const std::filesystem::path path = folder / "c.db";
  Catalog catalog(path);
  const std::unique_ptr<Catalog> impatient = impatient_writer(path);
  Catalog& writer = *impatient;
  {
    SQLite::Database holder(path.string(), SQLite::OPEN_READWRITE);
    holder.exec("BEGIN EXCLUSIVE");
    try {
      writer.write_transaction([&] { writer.ensure_dataset("kitti2015", folder / "root"); });
      FAIL() << "a write went through another writer's exclusive lock";
    } catch (const CatalogBusyError& error) {
      EXPECT_EQ(error.path(), path);
      EXPECT_NE(std::string(error.what()).find("busy"), std::string::npos) << error.what();
    }
    holder.exec("ROLLBACK");
  }
  writer.write_transaction([&] { writer.ensure_dataset("kitti2015", folder / "root"); });
  EXPECT_EQ(catalog.datasets().size(), 1u);
  try {
    writer.write_transaction(
        [&] { catalog_connection(writer).exec("INSERT INTO no_such_table VALUES (1)"); });
    FAIL() << "a failed write was not reported";
  } catch (const CatalogBusyError&) {
    FAIL() << "a failed statement was taken for a busy catalog";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(std::string(error.what()).find("no_such_table"), std::string::npos) << error.what();
  }
}

// Outside a write transaction too, a store's write or a read that the database refuses is the
// toolkit's own error naming the catalog, of the kind a caller can act on: a busy catalog may be
// tried again, a read-only one needs its permissions, a damaged one a copy.
TEST(Catalog, EveryRefusalOfTheDatabaseIsACatalogErrorNamingTheFile) {
  TemporaryFolder folder;
  const std::filesystem::path path = folder / "c.db";
  {
    Catalog catalog(path);
    for (int i = 0; i < 200; ++i)  // enough rows to fill pages beyond the schema's
      catalog.upsert_sample(catalog.ensure_dataset("kitti2015", folder / "root"),
                            testing::kitti2015_sample("0" + std::to_string(100000 + i) + "_10"),
                            static_cast<std::uint64_t>(i));
  }
  {
    const std::unique_ptr<Catalog> writer = impatient_writer(path);
    SQLite::Database holder(path.string(), SQLite::OPEN_READWRITE);
    holder.exec("BEGIN EXCLUSIVE");
    try {
      writer->begin_run("test", "test", "{}");
      FAIL() << "a write went through another writer's exclusive lock";
    } catch (const CatalogBusyError& error) {
      EXPECT_EQ(error.path(), path);
    }
    holder.exec("ROLLBACK");
  }
  {
    Catalog reader(path, CatalogAccess::kReadOnly);
    try {
      reader.ensure_dataset("ms2", folder / "other");
      FAIL() << "a read-only catalog took a write";
    } catch (const CatalogBusyError&) {
      FAIL() << "a read-only catalog was taken for a busy one";
    } catch (const CatalogError& error) {
      EXPECT_EQ(error.path(), path);
      EXPECT_NE(error.problem().find("cannot be written"), std::string::npos) << error.what();
    }
  }
  {  // damage every page after the first (the header and the schema stay readable)
    std::string bytes = testing::read_bytes(path);
    ASSERT_GT(bytes.size(), 3 * 4096u);
    for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(0xA5 ^ i);
    testing::write_text(path, bytes);
    std::filesystem::remove(path.string() + "-wal");
    std::filesystem::remove(path.string() + "-shm");
  }
  try {
    Catalog damaged(path);
    damaged.samples();
    FAIL() << "a damaged catalog was read";
  } catch (const CatalogCorruptError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(error.problem().find("damaged"), std::string::npos) << error.what();
  }
}

TEST(Catalog, AFileThatIsNoDatabaseIsACorruptCatalog) {
  TemporaryFolder folder;
  testing::write_text(folder / "text.db", std::string(4096, 'x'));
  try {
    Catalog catalog(folder / "text.db");
    FAIL() << "a text file was opened as a catalog";
  } catch (const CatalogCorruptError& error) {
    EXPECT_EQ(error.path(), folder / "text.db");
    EXPECT_NE(error.problem().find("not an SQLite database"), std::string::npos) << error.what();
  }
}

TEST(Catalog, UpsertIsIdempotentAndKeepsIds) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto dataset = catalog.ensure_dataset("kitti2015", folder / "root");
  EXPECT_EQ(catalog.ensure_dataset("kitti2015", folder / "root/../root"), dataset);
  const auto id = catalog.upsert_sample(dataset, testing::kitti2015_sample("000000_10"), 42);
  data::StereoSample changed = testing::kitti2015_sample("000000_10");
  changed.width = 1241;
  EXPECT_EQ(catalog.upsert_sample(dataset, changed, 43), id);
  EXPECT_EQ(catalog.sample_count(), 1);
  const auto rows = catalog.samples();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].sample.width, 1241);
  EXPECT_EQ(rows[0].revision, 2);
  EXPECT_EQ(catalog.sample_fingerprints(dataset).at("training/image_2/000000_10.png").fingerprint,
            43u);
}

TEST(Catalog, FingerprintsKeepAllSixtyFourBits) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto dataset = catalog.ensure_dataset("kitti2015", folder.path());
  catalog.upsert_sample(dataset, testing::kitti2015_sample("a"), 0xFEDCBA9876543210ULL);
  EXPECT_EQ(catalog.sample_fingerprints(dataset).begin()->second.fingerprint,
            0xFEDCBA9876543210ULL);
}

TEST(Catalog, FiltersAndRoundTripsEveryField) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto dataset = catalog.ensure_dataset("kitti2015", folder.path());
  data::StereoSample sample = testing::kitti2015_sample("000001_10");
  sample.weather = "night";
  sample.files.object_map = "training/obj_map/000001_10.png";
  sample.files.calibration = "training/calib_cam_to_cam/000001.txt";
  sample.disparity_scale = 128.0;
  catalog.upsert_sample(dataset, testing::kitti2015_sample("000000_10"), 1);
  catalog.upsert_sample(dataset, sample, 2);
  const auto night = catalog.samples({std::nullopt, std::nullopt, std::string("night"), {}});
  ASSERT_EQ(night.size(), 1u);
  const data::StereoSample& read = night[0].sample;
  EXPECT_EQ(read.files.object_map, sample.files.object_map);
  EXPECT_EQ(read.files.calibration, sample.files.calibration);
  EXPECT_FALSE(read.files.disparity_right);
  EXPECT_EQ(read.calibration, sample.calibration);
  EXPECT_EQ(read.disparity_scale, 128.0);
  EXPECT_EQ(night[0].root, std::filesystem::absolute(folder.path()).lexically_normal());
  EXPECT_EQ(catalog.samples({std::string("ms2"), std::nullopt, std::nullopt, {}}).size(), 0u);
  EXPECT_EQ(catalog.samples({std::nullopt, std::string("training"), std::nullopt, {}}).size(), 2u);
}

TEST(Catalog, ASequenceFilterSelectsExactlyTheListedSequences) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto dataset = catalog.ensure_dataset("kitti2015", folder.path());
  const char* sequences[] = {"2018-07-09-16-11-56", "2018-07-11-14-48-52", "", "x'); DROP--"};
  for (int i = 0; i < 4; ++i) {
    data::StereoSample sample = testing::kitti2015_sample("00000" + std::to_string(i) + "_10");
    sample.sequence = sequences[i];
    catalog.upsert_sample(dataset, sample, static_cast<std::uint64_t>(i));
  }
  const auto selected = catalog.samples(
      {std::nullopt, std::nullopt, std::nullopt, {"2018-07-09-16-11-56", "x'); DROP--"}});
  ASSERT_EQ(selected.size(), 2u);
  EXPECT_EQ(selected[0].sample.sequence, "2018-07-09-16-11-56");
  EXPECT_EQ(selected[1].sample.sequence, "x'); DROP--");
  EXPECT_EQ(catalog.samples({std::nullopt, std::nullopt, std::nullopt, {"none"}}).size(), 0u);
  EXPECT_EQ(catalog.samples().size(), 4u);
}

TEST(Catalog, ReopeningMigratesNothing) {
  TemporaryFolder folder;
  {
    Catalog catalog(folder / "c.db");
    catalog.upsert_sample(catalog.ensure_dataset("kitti2015", folder.path()),
                          testing::kitti2015_sample("000000_10"), 1);
  }
  Catalog again(folder / "c.db");
  EXPECT_EQ(again.schema_version(), Catalog::kSchemaVersion);
  EXPECT_EQ(again.sample_count(), 1);
}

// The schema as version 1 of the toolkit wrote it, with one sample in it.
void write_version1_catalog(const std::filesystem::path& path) {
  SQLite::Database db(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
  db.exec(R"sql(
    CREATE TABLE datasets (id INTEGER PRIMARY KEY, adapter TEXT NOT NULL, root TEXT NOT NULL,
      created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
      UNIQUE (adapter, root));
    CREATE TABLE samples (id INTEGER PRIMARY KEY,
      dataset_id INTEGER NOT NULL REFERENCES datasets(id) ON DELETE CASCADE,
      split TEXT NOT NULL, sequence TEXT NOT NULL, frame TEXT NOT NULL, weather TEXT NOT NULL,
      left_path TEXT NOT NULL, right_path TEXT NOT NULL, disparity_path TEXT,
      width INTEGER NOT NULL, height INTEGER NOT NULL,
      fx REAL, fy REAL, cx REAL, cy REAL, baseline_m REAL, doffs REAL,
      UNIQUE (dataset_id, left_path));
    INSERT INTO datasets (adapter, root) VALUES ('kitti2015', '/data/kitti');
    INSERT INTO samples VALUES (7, 1, 'training', '', '000000_10', 'clear',
      'training/image_2/000000_10.png', 'training/image_3/000000_10.png',
      'training/disp_occ_0/000000_10.png', 1242, 375, 721.5, 721.5, 609.5, 172.8, 0.54, 0);
    PRAGMA user_version = 1;
  )sql");
}

TEST(Catalog, MigratesAVersion1File) {
  TemporaryFolder folder;
  write_version1_catalog(folder / "old.db");
  Catalog catalog(folder / "old.db");
  EXPECT_EQ(catalog.schema_version(), Catalog::kSchemaVersion);
  const auto rows = catalog.samples();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].sample.id, 7);
  EXPECT_EQ(rows[0].sample.files.disparity, "training/disp_occ_0/000000_10.png");
  EXPECT_EQ(rows[0].sample.disparity_scale, 256.0);
  EXPECT_EQ(rows[0].revision, 1);
  // Fingerprint 0 (unknown) makes the next index re-inspect the sample instead of trusting it.
  EXPECT_EQ(catalog.sample_fingerprints(1).at("training/image_2/000000_10.png").fingerprint, 0u);
  // The new tables work.
  const auto run = catalog.begin_run("test", "test", "{}");
  catalog.record_problem(run, "a.png", "bad");
  EXPECT_EQ(catalog.run_problems(run).size(), 1u);
}

TEST(Catalog, AReadOnlyOpeningNeverMigrates) {
  TemporaryFolder folder;
  write_version1_catalog(folder / "old.db");
  const std::string before = testing::read_bytes(folder / "old.db");
  try {
    Catalog catalog(folder / "old.db", CatalogAccess::kReadOnly);
    ADD_FAILURE() << "an old catalog was opened to read without its migration";
  } catch (const core::FileError& error) {
    EXPECT_NE(error.problem().find("this command only reads it: run one that writes it"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(testing::read_bytes(folder / "old.db"), before);
  { Catalog migrated(folder / "old.db"); }
  Catalog reader(folder / "old.db", CatalogAccess::kReadOnly);
  EXPECT_EQ(reader.samples().size(), 1u);
}

TEST(Catalog, AProblemIsStoredAsItsFirstLine) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto run = catalog.begin_run("test", "test", "{}");
  catalog.record_problem(run, "a.pt",
                         "forward failed: bad shape\nException raised from ... (80 "
                         "lines of backtrace)\nframe #0: ...");
  catalog.record_problem(run, "b.pt", std::string(5000, 'x'));
  const auto problems = catalog.run_problems(run);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].problem, "forward failed: bad shape");
  EXPECT_EQ(problems[1].problem.size(), 1000u);
}

TEST(Catalog, RefusesFilesFromANewerToolkit) {
  TemporaryFolder folder;
  {
    SQLite::Database db((folder / "new.db").string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec("PRAGMA user_version = 99");
  }
  try {
    Catalog catalog(folder / "new.db");
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_NE(error.problem().find("newer"), std::string::npos) << error.what();
  }
}

TEST(Catalog, RefusesAnotherProgramsDatabaseAndWritesNothingToIt) {
  TemporaryFolder folder;
  const std::filesystem::path path = folder / "photos.db";
  {
    SQLite::Database other(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    other.exec("CREATE TABLE photos (id INTEGER PRIMARY KEY, file TEXT)");
    other.exec("INSERT INTO photos (file) VALUES ('a.jpg')");
  }
  const std::string before = testing::read_bytes(path);
  try {
    Catalog catalog(path);
    ADD_FAILURE() << "another program's database was opened as a catalog";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(
        std::string(error.what()).find("not a rose catalog (it holds tables of its own: photos)"),
        std::string::npos)
        << error.what();
  }
  EXPECT_EQ(testing::read_bytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(folder / "photos.db-wal"));
  // With a user_version of its own it is as foreign, for a command that only reads too.
  {
    SQLite::Database other(path.string(), SQLite::OPEN_READWRITE);
    other.exec("PRAGMA user_version = 7");
  }
  const std::string versioned = testing::read_bytes(path);
  for (const CatalogAccess access : {CatalogAccess::kReadWrite, CatalogAccess::kReadOnly}) {
    try {
      Catalog catalog(path, access);
      ADD_FAILURE() << "another program's versioned database was opened as a catalog";
    } catch (const core::FileError& error) {
      EXPECT_NE(std::string(error.what()).find("not a rose catalog"), std::string::npos)
          << error.what();
    }
  }
  EXPECT_EQ(testing::read_bytes(path), versioned);
  // A table called samples without a schema version is no catalog either.
  const std::filesystem::path other_samples = folder / "other-samples.db";
  {
    SQLite::Database other(other_samples.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    other.exec("CREATE TABLE samples (id INTEGER PRIMARY KEY, name TEXT)");
  }
  const std::string unversioned = testing::read_bytes(other_samples);
  EXPECT_THROW(Catalog catalog(other_samples), core::FileError);
  EXPECT_EQ(testing::read_bytes(other_samples), unversioned);
  EXPECT_FALSE(std::filesystem::exists(folder / "other-samples.db-wal"));
}

TEST(Catalog, TransactionsRollBackOnError) {
  TemporaryFolder folder;
  Catalog catalog(folder / "c.db");
  const auto dataset = catalog.ensure_dataset("kitti2015", folder.path());
  EXPECT_THROW(catalog.write_transaction([&] {
    catalog.upsert_sample(dataset, testing::kitti2015_sample("a"), 1);
    throw std::runtime_error("interrupted");
  }),
               std::runtime_error);
  EXPECT_EQ(catalog.sample_count(), 0);
}

}  // namespace
}  // namespace rose::catalog
