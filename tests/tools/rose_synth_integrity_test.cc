// rose-synth under bad input, change and concurrency, through the executable: it never crashes,
// never writes into a dataset, never reports stale renditions as done, and every bad input gets a
// clear message and the documented exit code.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "rose/catalog/path_safety.h"
#include "rose/core/hashing.h"
#include "rose/data/disparity_io.h"
#include "rose_tool_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;
using testing::synth;
using testing::TemporaryFolder;

// Every file below `folder` with its content hash.
std::map<std::string, std::uint64_t> tree_hashes(const fs::path& folder) {
  std::map<std::string, std::uint64_t> hashes;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file())
      hashes[entry.path().lexically_relative(folder).string()] = core::hash_file(entry.path());
  return hashes;
}

// Waits a while for a writer's lock (a run starting or killed beside it), as the tools do.
long query_number(const fs::path& db, const std::string& sql) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY, 5000);
  return database.execAndGet(sql).getInt();
}

std::set<std::string> rendition_hashes(const fs::path& db) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
  SQLite::Statement query(database,
                          "SELECT left_hash || right_hash FROM renditions "
                          "WHERE status = 'done'");
  std::set<std::string> hashes;
  while (query.executeStep()) hashes.insert(query.getColumn(0).getString());
  return hashes;
}

class RoseSynthIntegrityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    make_sample(sample_, 1);
    index(db_, sample_);
  }

  static void make_sample(const fs::path& folder, int seed, int frames = 3) {
    const auto made =
        run_command(synth("sample --out " + folder.string() + " --frames " +
                          std::to_string(frames) + " --size 96x48 --seed " + std::to_string(seed)));
    ASSERT_EQ(made.exit_code, 0) << made.err;
  }
  static CommandResult index(const fs::path& db, const fs::path& root) {
    return run_command(synth("index --quiet --db " + db.string() + " --dataset kitti2015 --root " +
                             root.string()));
  }
  CommandResult run(const std::string& extra, const fs::path& out) const {
    return run(extra, out.string());
  }
  CommandResult run(const std::string& extra, const std::string& out) const {
    return run_command(synth("run --quiet --depth gt --jobs 2 --db " + db_.string() + " --out " +
                             out + " " + extra));
  }
  std::string dataset_folder() const { return catalog::dataset_folder("kitti2015", sample_); }

  TemporaryFolder folder_;
  fs::path sample_ = folder_ / "sample";
  fs::path db_ = folder_ / "c.db";
  fs::path out_ = folder_ / "out";
};

TEST_F(RoseSynthIntegrityTest, FilesChangedAfterIndexingFailTheirItemsByName) {
  // A smaller disparity map: the old build read past its edge and crashed.
  const fs::path changed = sample_ / "training/disp_occ_0/000001_10.png";
  data::write_disparity(changed, cv::Mat1f(20, 40, 8.0f));
  const auto result = run("--weather fog,rain", out_);
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("000001_10.png"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("since it was indexed"), std::string::npos) << result.err;
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM renditions WHERE status = 'done'"), 4);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM runs WHERE status = 'running'"), 0);

  // Re-indexed, the sample has its new size; a map of the wrong size is then refused at index.
  EXPECT_EQ(index(db_, sample_).exit_code, 3);
  // A map replaced with the same size but not re-indexed: still caught by the fingerprint.
  data::write_disparity(changed, cv::Mat1f(48, 96, 8.0f));
  EXPECT_EQ(index(db_, sample_).exit_code, 0);
  data::write_disparity(sample_ / "training/disp_occ_0/000002_10.png", cv::Mat1f(48, 97, 8.0f));
  const auto again = run("--weather night", out_);
  EXPECT_EQ(again.exit_code, 3) << again.err;
  EXPECT_NE(again.err.find("000002_10.png"), std::string::npos) << again.err;
}

TEST_F(RoseSynthIntegrityTest, OverridesAreCheckedBeforeAnyWork) {
  for (const char* bad :
       {"--weather fog --set visibility_m=nan", "--weather fog --set guided_eps=nan",
        "--weather night --set darkness=inf", "--weather fog --set visibility_m=-5",
        "--weather fog --set visiblity_m=300", "--weather rain --set near_m=50"}) {
    const auto result = run(bad, out_);
    EXPECT_EQ(result.exit_code, 2) << bad << "\n" << result.err;
    EXPECT_EQ(result.err.find("terminate"), std::string::npos) << result.err;
  }
  EXPECT_NE(run("--weather fog --set visiblity_m=300", out_).err.find("fog: camera_adc_bits"),
            std::string::npos);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM renditions"), 0);
  // A parameter of one of the weathers asked for applies to that weather only.
  EXPECT_EQ(run("--weather fog,rain --set visibility_m=100", out_).exit_code, 0);
}

TEST_F(RoseSynthIntegrityTest, CatalogErrorsAreExitOneWithThePath) {
  // Root ignores file modes unless it gives up the capability to; CI runs as root.
  if (!testing::enforce_file_permissions()) GTEST_SKIP() << "file permissions are not enforced";
  fs::permissions(db_, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  for (const std::string& command : {synth("run --quiet --depth gt --db " + db_.string() +
                                           " --out " + out_.string() + " --weather fog"),
                                     synth("index --quiet --db " + db_.string() +
                                           " --dataset kitti2015 --root " + sample_.string())}) {
    const auto result = run_command(command);
    EXPECT_EQ(result.exit_code, 1) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(db_.string()), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("read-only"), std::string::npos) << result.err;
  }
  EXPECT_EQ(run_command(synth("status --db " + db_.string())).exit_code, 0);  // reading works
  fs::permissions(db_, fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(RoseSynthIntegrityTest, ACorruptedCatalogIsExitOneNotAnAbort) {
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  {
    SQLite::Database database(db_.string(), SQLite::OPEN_READWRITE);
    database.exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  std::string bytes = testing::read_bytes(db_);
  ASSERT_GT(bytes.size(), 8192u);
  for (std::size_t i = 4096; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
  testing::write_bytes(db_, bytes);
  for (const std::string& command : {"status --db " + db_.string(), "verify --db " + db_.string(),
                                     "run --quiet --depth gt --db " + db_.string() + " --out " +
                                         out_.string() + " --weather rain"}) {
    const auto result = run_command(synth(command));
    EXPECT_EQ(result.exit_code, 1) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(db_.string()), std::string::npos) << result.err;
  }
}

TEST_F(RoseSynthIntegrityTest, EmptyFilesAndBadShardsChangeNothing) {
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  // An empty file is not a catalog, and reading it does not make it one.
  const fs::path empty = folder_ / "empty.db";
  testing::write_bytes(empty, "");
  for (const std::string& command : {"status --db " + empty.string(), "list --db " + empty.string(),
                                     "merge --db " + db_.string() + " " + empty.string()}) {
    const auto result = run_command(synth(command));
    EXPECT_EQ(result.exit_code, 1) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(empty.string() + ": an empty file"), std::string::npos) << result.err;
  }
  EXPECT_EQ(fs::file_size(empty), 0u);
  // A bad shard after a good one: nothing is merged.
  const fs::path shard = folder_ / "shard.db";
  ASSERT_EQ(index(shard, sample_).exit_code, 0);
  ASSERT_EQ(run_command(synth("run --quiet --depth gt --db " + shard.string() + " --out " +
                              out_.string() + " --weather rain"))
                .exit_code,
            0);
  testing::write_bytes(folder_ / "text.db", "not a catalog");
  auto result = run_command(synth("merge --db " + db_.string() + " " + shard.string() + " " +
                                  (folder_ / "text.db").string()));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("text.db"), std::string::npos) << result.err;
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM renditions"), 3);
  // The catalog itself is no shard of its own.
  result = run_command(synth("merge --db " + db_.string() + " " + db_.string()));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("is the catalog it would be merged into"), std::string::npos)
      << result.err;
  // A status the schema refuses, written with its checks off, names the catalog and the row.
  {
    SQLite::Database database(db_.string(), SQLite::OPEN_READWRITE);
    database.exec(
        "PRAGMA ignore_check_constraints = ON; "
        "UPDATE renditions SET status = 'weird' WHERE id = (SELECT min(id) FROM renditions)");
  }
  result = run_command(synth("status --db " + db_.string()));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find(db_.string() + ": rendition "), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("'weird'"), std::string::npos) << result.err;
}

TEST_F(RoseSynthIntegrityTest, ABusyCatalogIsExitOneWithThePath) {
  SQLite::Database holder(db_.string(), SQLite::OPEN_READWRITE);
  holder.exec("BEGIN EXCLUSIVE");
  const auto result = run_command("ROSE_CATALOG_BUSY_TIMEOUT_MS=300 " +
                                  synth("run --quiet --depth gt --db " + db_.string() + " --out " +
                                        out_.string() + " --weather fog"));
  holder.exec("ROLLBACK");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find(db_.string()), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("locked"), std::string::npos) << result.err;
}

TEST_F(RoseSynthIntegrityTest, NoOutputEverLandsInADataset) {
  const auto clear = tree_hashes(sample_);
  // Weather names become folders: no escaping --out.
  EXPECT_EQ(run("--weather ../../x", out_).exit_code, 2);
  // An output folder that is (or links to) a dataset root.
  const fs::path fog_root = folder_ / "data/fog";
  fs::create_directories(fog_root.parent_path());
  fs::copy(sample_, fog_root, fs::copy_options::recursive);
  ASSERT_EQ(index(db_, fog_root).exit_code, 0);
  const auto fog_clear = tree_hashes(fog_root);
  const auto into_root = run("--weather fog", folder_ / "data");
  EXPECT_EQ(into_root.exit_code, 2) << into_root.err;
  EXPECT_NE(into_root.err.find("indexed dataset"), std::string::npos) << into_root.err;
  EXPECT_EQ(run("--weather fog", sample_ / "training").exit_code, 2);
  fs::create_directories(out_);
  fs::create_directory_symlink(sample_, out_ / "fog");
  EXPECT_EQ(run("--weather fog", out_).exit_code, 2);
  fs::remove(out_ / "fog");
  // A link deeper down: the items fail, nothing is written through it.
  fs::create_directories(out_ / "rain");
  fs::create_directory_symlink(sample_, out_ / "rain" / dataset_folder());
  const auto linked = run("--weather rain", out_);
  EXPECT_EQ(linked.exit_code, 3) << linked.err;
  EXPECT_NE(linked.err.find("refusing to write"), std::string::npos) << linked.err;
  fs::remove(out_ / "rain" / dataset_folder());
  // Exports never replace a dataset's files.
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  EXPECT_EQ(
      run_command(synth("export --db " + db_.string() + " --format rose --out " + sample_.string()))
          .exit_code,
      2);
  EXPECT_EQ(run_command(synth("export --db " + db_.string() + " --format rose --out " +
                              folder_.path().string()))
                .exit_code,
            2);
  // Two weathers of each sample, exported twice into the same folder: the clear links placed for
  // the first are replaced, never followed into the dataset.
  ASSERT_EQ(run("--weather rain", out_).exit_code, 0);
  for (int round = 0; round < 2; ++round) {
    const auto exported = run_command(synth(
        "export --db " + db_.string() + " --format rose --out " + (folder_ / "export").string()));
    EXPECT_EQ(exported.exit_code, 0) << exported.err;
  }
  EXPECT_TRUE(fs::is_symlink(folder_ / "export/clear" / dataset_folder() /
                             "training/image_2/000000_10.png"));
  EXPECT_EQ(tree_hashes(sample_), clear);
  EXPECT_EQ(tree_hashes(fog_root), fog_clear);
}

TEST_F(RoseSynthIntegrityTest, ReindexingNeverDropsWhatItCannotRead) {
  if (!testing::enforce_file_permissions()) GTEST_SKIP() << "file permissions are not enforced";
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  const auto status = [&] {
    return nlohmann::json::parse(run_command(synth("status --json --db " + db_.string())).out);
  };
  ASSERT_EQ(status()["renditions"]["fog"]["done"], 3);
  const fs::path ground_truth = sample_ / "training/disp_occ_0";
  fs::permissions(ground_truth, fs::perms::none);
  const auto folder = index(db_, sample_);
  fs::permissions(ground_truth, fs::perms::owner_all);
  EXPECT_EQ(folder.exit_code, 3) << folder.err;
  EXPECT_NE(folder.err.find("disp_occ_0"), std::string::npos) << folder.err;
  EXPECT_EQ(status()["renditions"]["fog"]["done"], 3);

  // Unreadable and changed since (a stat alone cannot tell it is unchanged).
  const fs::path file = sample_ / "training/image_3/000001_10.png";
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(5));
  fs::permissions(file, fs::perms::none);
  const auto one = index(db_, sample_);
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(one.exit_code, 3) << one.err;
  EXPECT_NE(one.out.find("0 removed"), std::string::npos) << one.out;
  EXPECT_NE(one.out.find("1 kept as they were"), std::string::npos) << one.out;
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM samples"), 3);
  EXPECT_EQ(status()["renditions"]["fog"]["done"], 3);
}

TEST_F(RoseSynthIntegrityTest, TwoRootsOfOneLayoutKeepTheirRenditionsApart) {
  const fs::path second = folder_ / "second";
  make_sample(second, 2);
  ASSERT_EQ(index(db_, second).exit_code, 0);
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  SQLite::Database database(db_.string(), SQLite::OPEN_READONLY);
  EXPECT_EQ(database.execAndGet("SELECT count(DISTINCT left_path) FROM renditions").getInt(), 6);
  EXPECT_EQ(run_command(synth("verify --db " + db_.string())).exit_code, 0);
}

TEST_F(RoseSynthIntegrityTest, ARenditionIsRedoneWhenAnythingThatMakesItChanges) {
  const auto done = [&](const std::string& extra, const fs::path& out) {
    const auto result = run(extra, out);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return result.out.substr(0, result.out.find(" renditions"));
  };
  EXPECT_EQ(done("--weather fog", out_), "synthesised 3");
  EXPECT_EQ(done("--weather fog", out_), "synthesised 0");
  EXPECT_EQ(done("--weather fog --set visibility_m=120", out_), "synthesised 3");
  EXPECT_EQ(done("--weather fog --set visibility_m=120", out_), "synthesised 0");
  EXPECT_EQ(done("--weather fog --set visibility_m=120 --seed 7", out_), "synthesised 3");
  EXPECT_EQ(done("--weather fog --set visibility_m=120 --seed 7", folder_ / "other"),
            "synthesised 3");
  EXPECT_EQ(done("--weather fog --set visibility_m=120 --seed 7 --format jpg", folder_ / "other"),
            "synthesised 3");
  EXPECT_EQ(done("--weather fog --set visibility_m=120 --seed 7 --format jpg "
                 "--max-inconsistency 50",
                 folder_ / "other"),
            "synthesised 3");
}

TEST_F(RoseSynthIntegrityTest, BytesAndShardsDependOnTheSampleNotTheCatalog) {
  // Catalog B holds another dataset first, so the same images get other row ids there.
  const fs::path other = folder_ / "other";
  make_sample(other, 5, 4);
  const fs::path db_b = folder_ / "b.db";
  ASSERT_EQ(index(db_b, other).exit_code, 0);
  ASSERT_EQ(index(db_b, sample_).exit_code, 0);
  const auto run_on = [&](const fs::path& db, const std::string& extra) {
    const auto result = run_command(synth("run --quiet --depth gt --db " + db.string() + " --out " +
                                          out_.string() + " --dataset kitti2015 " + extra));
    EXPECT_EQ(result.exit_code, 0) << result.err;
  };
  // Shard 0 on catalog A, shard 1 on catalog B (restricted to the same root by a fresh catalog).
  const fs::path db_c = folder_ / "c2.db";
  ASSERT_EQ(index(db_c, sample_).exit_code, 0);
  run_on(db_, "--weather fog,rain --shard 0/2");
  run_on(db_c, "--weather fog,rain --shard 1/2");
  const long first = query_number(db_, "SELECT count(*) FROM renditions");
  const long second = query_number(db_c, "SELECT count(*) FROM renditions");
  EXPECT_EQ(first + second, 6);
  EXPECT_EQ(run_command(synth("merge --db " + db_.string() + " " + db_c.string())).exit_code, 0);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM renditions"), 6);
  const auto status =
      nlohmann::json::parse(run_command(synth("status --json --db " + db_.string())).out);
  EXPECT_EQ(status["renditions"]["fog"]["done"], 3);
  EXPECT_EQ(status["renditions"]["rain"]["done"], 3);
  // Catalog B renders the same images to the same bytes.
  run_on(db_b, "--weather fog,rain");
  const auto merged = rendition_hashes(db_);
  for (const std::string& hash : merged) EXPECT_TRUE(rendition_hashes(db_b).count(hash));
}

TEST_F(RoseSynthIntegrityTest, StatusCountsWhatTheBenchmarkWouldUsePerSeverity) {
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  ASSERT_EQ(run("--weather fog --severity 5", out_).exit_code, 0);
  auto status = nlohmann::json::parse(run_command(synth("status --json --db " + db_.string())).out);
  EXPECT_EQ(status["renditions"]["fog"]["done"], 3);
  EXPECT_EQ(status["renditions"]["fog_s5"]["done"], 3);
  EXPECT_EQ(status["renditions"]["fog_s5"]["severity"], 5);
  // The dataset is written again (new modification times) and re-indexed: nothing is current.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  fs::remove(sample_ / "rose-sample.json");
  fs::remove_all(sample_ / "training");
  make_sample(sample_, 1);
  ASSERT_EQ(index(db_, sample_).exit_code, 0);
  status = nlohmann::json::parse(run_command(synth("status --json --db " + db_.string())).out);
  EXPECT_EQ(status["renditions"]["fog"]["done"], 0);
  EXPECT_EQ(status["renditions"]["fog"]["stale"], 3);
  EXPECT_EQ(status["renditions"]["fog"]["pending"], 3);
}

TEST_F(RoseSynthIntegrityTest, ConcurrentRunsKeepEachOthersTemporaries) {
  // A temporary file of a live writer (this test's process) survives a run's clean-up; one of a
  // writer that is gone is removed.
  const fs::path live = out_ / ("fog/.x." + std::to_string(::getpid()) + "-0.rose-tmp.png");
  const pid_t gone = fork();
  if (gone == 0) _exit(0);
  waitpid(gone, nullptr, 0);
  const fs::path stale = out_ / ("fog/.y." + std::to_string(gone) + "-0.rose-tmp.png");
  testing::write_text(live, "live");
  testing::write_text(stale, "stale");
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  EXPECT_TRUE(fs::exists(live));
  EXPECT_FALSE(fs::exists(stale));
}

TEST_F(RoseSynthIntegrityTest, AKilledRunIsMarkedInterrupted) {
  make_sample(folder_ / "big", 3, 12);
  ASSERT_EQ(index(db_, folder_ / "big").exit_code, 0);
  const pid_t child = fork();
  if (child == 0) {
    const std::string command = "exec " +
                                synth("run --quiet --depth gt --jobs 1 --db " + db_.string() +
                                      " --out " + out_.string() + " --weather night,fog,rain") +
                                " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (query_number(db_, "SELECT count(*) FROM runs WHERE status = 'running'") == 0 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM runs WHERE status = 'running'"), 1);
  ASSERT_EQ(run("--weather night,fog,rain", out_).exit_code, 0);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM runs WHERE status = 'running'"), 0);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM runs WHERE status = 'interrupted'"), 1);
}

TEST_F(RoseSynthIntegrityTest, BadValuesGetShortClearMessages) {
  const std::string run_base =
      "run --depth gt --db " + db_.string() + " --out " + out_.string() + " --weather fog ";
  for (const std::string& extra :
       {std::string("--shard 99999999999/2"), std::string("--batch 0"), std::string("--jobs -1"),
        std::string("--seed -1"), std::string("--weather fog,fog")}) {
    const auto result = run_command(synth(run_base + extra));
    EXPECT_EQ(result.exit_code, 2) << extra << "\n" << result.err;
    EXPECT_EQ(result.err.find("stoi"), std::string::npos) << result.err;
    EXPECT_LT(result.err.size(), 400u) << result.err;
  }
  const auto size =
      run_command(synth("sample --out " + (folder_ / "s").string() + " --size 99999999999x32"));
  EXPECT_EQ(size.exit_code, 2);
  EXPECT_EQ(size.err.find("stoi"), std::string::npos) << size.err;
  const auto mistyped = run_command(synth("runn --db x"));
  EXPECT_EQ(mistyped.exit_code, 2);
  EXPECT_NE(mistyped.err.find("'runn'"), std::string::npos) << mistyped.err;
}

TEST_F(RoseSynthIntegrityTest, AFullDiskFailsItsItemsByNameAndLeavesNoDamagedFile) {
  // Renditions of 960x480 frames are PNGs of about 700 kB; the catalog stays near 110 kB. Under a
  // 400 kB file size limit (as a full disk does) every rendition write fails and the catalog still
  // records it.
  const fs::path big = folder_ / "big";
  const fs::path db = folder_ / "big.db";
  const fs::path out = folder_ / "big-out";
  ASSERT_EQ(
      run_command(synth("sample --out " + big.string() + " --frames 2 --size 960x480")).exit_code,
      0);
  ASSERT_EQ(index(db, big).exit_code, 0);
  const std::string run_big = synth("run --quiet --depth gt --jobs 2 --db " + db.string() +
                                    " --out " + out.string() + " --weather fog,night");
  testing::CommandResult full;
  {
    testing::FileSizeLimit disk(400'000);
    full = run_command(run_big);
  }
  EXPECT_EQ(full.exit_code, 3) << full.err;
  EXPECT_NE(full.err.find("cannot write"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find(".png"), std::string::npos) << full.err;
  EXPECT_EQ(query_number(db, "SELECT count(*) FROM renditions WHERE status = 'done'"), 0);
  EXPECT_EQ(query_number(db,
                         "SELECT count(*) FROM renditions WHERE status = 'failed' AND "
                         "problem LIKE '%.png: cannot write%'"),
            4);
  if (fs::exists(out)) {
    for (const auto& entry : fs::recursive_directory_iterator(out))
      EXPECT_FALSE(entry.is_regular_file()) << entry.path() << " was left behind";
  }
  const auto verified = run_command(synth("verify --db " + db.string()));
  EXPECT_EQ(verified.exit_code, 0) << verified.err;
  // With room again, the same command finishes them.
  const auto again = run_command(run_big);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(query_number(db, "SELECT count(*) FROM renditions WHERE status = 'done'"), 4);
  EXPECT_NE(run_command(synth("verify --db " + db.string())).out.find("8 files checked, 0 missing"),
            std::string::npos);
}

// Done means on disk: a rendition whose file was deleted or cut short after it was recorded is
// counted as missing by status and made again by the next run, without --force; a rendition that
// fails leaves no file (here its right view cannot be written: a folder holds its name).
TEST_F(RoseSynthIntegrityTest, ARenditionIsDoneOnlyWhileItsFilesAreOnDisk) {
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  const fs::path images = out_ / "fog" / dataset_folder() / "training";
  fs::remove(images / "image_2/000000_10.png");
  const fs::path cut = images / "image_3/000001_10.png";
  const std::string bytes = testing::read_bytes(cut);
  testing::write_bytes(cut, bytes.substr(0, bytes.size() / 2));
  const nlohmann::json status =
      nlohmann::json::parse(run_command(synth("status --json --db " + db_.string())).out);
  EXPECT_EQ(status["renditions"]["fog"]["done"], 1);
  EXPECT_EQ(status["renditions"]["fog"]["missing"], 2);
  EXPECT_EQ(status["renditions"]["fog"]["pending"], 2);
  const auto again = run_command(synth("run --depth gt --jobs 2 --db " + db_.string() + " --out " +
                                       out_.string() + " --weather fog"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("synthesised 2 renditions"), std::string::npos) << again.out;
  EXPECT_NE(again.err.find("2 renditions recorded as done had lost a file"), std::string::npos)
      << again.err;
  EXPECT_EQ(testing::read_bytes(cut), bytes);
  EXPECT_TRUE(fs::exists(images / "image_2/000000_10.png"));
  EXPECT_EQ(run_command(synth("verify --db " + db_.string())).exit_code, 0);

  const fs::path night = out_ / "night" / dataset_folder() / "training";
  fs::create_directories(night / "image_3/000002_10.png");
  const auto failed = run("--weather night", out_);
  EXPECT_EQ(failed.exit_code, 3) << failed.err;
  EXPECT_EQ(query_number(db_,
                         "SELECT count(*) FROM renditions WHERE weather = 'night' AND "
                         "status = 'failed'"),
            1);
  EXPECT_FALSE(fs::exists(night / "image_2/000002_10.png")) << "half a pair was left behind";
  EXPECT_TRUE(fs::is_directory(night / "image_3/000002_10.png"));
  EXPECT_TRUE(fs::exists(night / "image_2/000001_10.png"));
}

TEST_F(RoseSynthIntegrityTest, SampleNeverOverwritesOtherData) {
  const fs::path foreign = folder_ / "foreign";
  testing::write_text(foreign / "mine.txt", "keep me");
  EXPECT_EQ(
      run_command(synth("sample --out " + foreign.string() + " --frames 1 --size 64x32")).exit_code,
      2);
  EXPECT_EQ(testing::read_bytes(foreign / "mine.txt"), "keep me");
  // The same sample again writes nothing, so a catalog indexing it stays current.
  ASSERT_EQ(run("--weather fog", out_).exit_code, 0);
  const auto again =
      run_command(synth("sample --out " + sample_.string() + " --frames 3 --size 96x48 --seed 1"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("nothing written"), std::string::npos) << again.out;
  EXPECT_NE(index(db_, sample_).out.find("3 unchanged"), std::string::npos);
}

TEST_F(RoseSynthIntegrityTest, ExportsQuoteAndPreviewsSurviveBadImages) {
  const fs::path spaced = folder_ / "with space";
  ASSERT_EQ(run("--weather fog", "'" + spaced.string() + "'").exit_code, 0);
  const fs::path list = folder_ / "list.txt";
  ASSERT_EQ(run_command(
                synth("export --db " + db_.string() + " --format filelist --out " + list.string()))
                .exit_code,
            0);
  const std::string text = testing::read_bytes(list);
  EXPECT_EQ(text.rfind("\"" + spaced.string(), 0), 0u) << text;
  // One undecodable rendition: the sheet is still drawn, the problem named, exit 3.
  SQLite::Database database(db_.string(), SQLite::OPEN_READONLY);
  const std::string broken =
      database.execAndGet("SELECT left_path FROM renditions LIMIT 1").getString();
  testing::write_text(spaced / broken, "not a png");
  const auto preview = run_command(
      synth("preview --db " + db_.string() + " --out " + (folder_ / "sheet.png").string()));
  EXPECT_EQ(preview.exit_code, 3) << preview.err;
  EXPECT_TRUE(fs::exists(folder_ / "sheet.png"));
  EXPECT_NE(preview.err.find(fs::path(broken).filename().string()), std::string::npos)
      << preview.err;
  EXPECT_EQ(preview.err.find("libpng"), std::string::npos) << preview.err;  // our message only
  EXPECT_EQ(preview.err.find("PNG read error"), std::string::npos) << preview.err;
}

}  // namespace
}  // namespace rose
