// rose-bench under bad input, change and concurrency, through the executables: forced reruns
// start from nothing, unknown splits are usage errors that record nothing, ground truth follows
// the devkit's validity rule, changed files fail by name, and a benchmark can run while a
// synthesis writes to the same catalog.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "rose/data/disparity_io.h"
#include "rose_tool_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::bench;
using testing::run_command;
using testing::synth;
using testing::TemporaryFolder;

long query_number(const fs::path& db, const std::string& sql) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
  return database.execAndGet(sql).getInt();
}

class RoseBenchIntegrityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(testing::make_indexed_sample(sample_, db_, 3, "128x64"));
    ASSERT_EQ(run_command(synth("run --quiet --depth gt --db " + db_.string() + " --out " +
                                out_.string() + " --weather fog"))
                  .exit_code,
              0);
  }
  testing::CommandResult run(const std::string& extra) const {
    return run_command(bench("run --quiet --db " + db_.string() + " --predictor sgbm " + extra));
  }

  TemporaryFolder folder_;
  fs::path sample_ = folder_ / "sample";
  fs::path db_ = folder_ / "c.db";
  fs::path out_ = folder_ / "out";
};

TEST_F(RoseBenchIntegrityTest, ForceStartsTheBenchmarkFromNothing) {
  ASSERT_EQ(run("--name a").exit_code, 0);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM benchmark_items"), 6);
  const auto forced = run("--name a --force --weather clear");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM benchmark_items"), 3);
  EXPECT_EQ(query_number(db_, "SELECT count(DISTINCT split_label) FROM benchmark_items"), 1);
}

TEST_F(RoseBenchIntegrityTest, AnUnknownSplitIsAUsageErrorThatRecordsNothing) {
  const auto result = run("--name x --weather fog");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("clear, syn-fog"), std::string::npos) << result.err;
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM benchmarks"), 0);
  const auto listed = run_command(bench("list --db " + db_.string()));
  EXPECT_EQ(listed.out.find(" x "), std::string::npos) << listed.out;
}

TEST_F(RoseBenchIntegrityTest, FilesChangedAfterIndexingFailByName) {
  data::write_disparity(sample_ / "training/disp_occ_0/000001_10.png", cv::Mat1f(64, 128, 9.0f));
  const auto result = run("--name a");
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("000001_10.png"), std::string::npos) << result.err;
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM benchmark_items WHERE status = 'done'"), 4);
}

TEST_F(RoseBenchIntegrityTest, GroundTruthAtOrBelowZeroIsNotScored) {
  const cv::Mat1f truth = (cv::Mat1f(1, 4) << 10, -5, 0, 20);
  const cv::Mat1f prediction = (cv::Mat1f(1, 4) << 10, 30, 30, 20);
  data::write_disparity(folder_ / "gt.pfm", truth);
  data::write_disparity(folder_ / "pred.pfm", prediction);
  const auto result = run_command(bench("metrics --json --gt " + (folder_ / "gt.pfm").string() +
                                        " --pred " + (folder_ / "pred.pfm").string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["valid"], 2) << result.out;
  EXPECT_EQ(json["epe"], 0.0) << result.out;
  for (const char* scale : {"--gt-scale -1", "--pred-scale 0", "--gt-scale nan"}) {
    const auto bad = run_command(bench("metrics --gt " + (folder_ / "gt.pfm").string() +
                                       " --pred " + (folder_ / "pred.pfm").string() + " " + scale));
    EXPECT_EQ(bad.exit_code, 2) << scale;
    EXPECT_LT(bad.err.size(), 300u) << bad.err;
  }
}

TEST_F(RoseBenchIntegrityTest, ABenchmarkRunsWhileASynthesisWrites) {
  ASSERT_EQ(run_command(synth("sample --out " + (folder_ / "more").string() +
                              " --frames 16 --size 128x64 --seed 4"))
                .exit_code,
            0);
  ASSERT_EQ(run_command(synth("index --quiet --db " + db_.string() +
                              " --dataset kitti2015 --root " + (folder_ / "more").string()))
                .exit_code,
            0);
  const pid_t child = fork();
  if (child == 0) {
    const std::string command = "exec " +
                                synth("run --quiet --depth gt --jobs 1 --db " + db_.string() +
                                      " --out " + out_.string() + " --weather night,rain") +
                                " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    _exit(127);
  }
  const auto result = run("--name during --weather clear --jobs 1");
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find("locked"), std::string::npos) << result.err;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(query_number(db_, "SELECT count(*) FROM renditions WHERE status = 'done'"), 3 + 2 * 19);
}

TEST_F(RoseBenchIntegrityTest, AReadOnlyCatalogIsExitOneWithThePath) {
  if (!testing::enforce_file_permissions()) GTEST_SKIP() << "file permissions are not enforced";
  fs::permissions(db_, fs::perms::owner_read);
  const auto result = run("--name a");
  fs::permissions(db_, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find(db_.string()), std::string::npos) << result.err;
}

TEST_F(RoseBenchIntegrityTest, APredictionOnAFullDiskIsAnErrorAndLeavesNoFile) {
  // A 640x320 map takes 40-800 kB in every format; a 20 kB file size limit acts as a full disk.
  const fs::path wide = folder_ / "wide";
  ASSERT_EQ(
      run_command(synth("sample --out " + wide.string() + " --frames 1 --size 640x320")).exit_code,
      0);
  const std::string pair = " --left " + (wide / "training/image_2/000000_10.png").string() +
                           " --right " + (wide / "training/image_3/000000_10.png").string();
  const fs::path maps = folder_ / "maps";
  fs::create_directories(maps);
  for (const std::string name : {"d.png", "d.pfm", "d.npy"}) {
    testing::CommandResult result;
    {
      testing::FileSizeLimit disk(20'000);
      result = run_command(
          bench("predict --predictor sgbm" + pair + " --out " + (maps / name).string()));
    }
    EXPECT_EQ(result.exit_code, 1) << name << "\n" << result.err;
    EXPECT_NE(result.err.find((maps / name).string() + ": cannot write"), std::string::npos)
        << result.err;
    EXPECT_TRUE(fs::is_empty(maps)) << name << " left a file behind";
  }
}

TEST_F(RoseBenchIntegrityTest, SuitesAndPublishedTablesThatAreNotMapsAreNamed) {
  const fs::path list = folder_ / "list.yaml";
  testing::write_text(list, "- a\n- b\n");
  const auto suite = run_command(bench("run --quiet --db " + db_.string() +
                                       " --name s --predictor sgbm --suite " + list.string()));
  EXPECT_EQ(suite.exit_code, 1) << suite.err;
  EXPECT_NE(suite.err.find(list.string() + ": a benchmark suite must be a map"), std::string::npos)
      << suite.err;
  ASSERT_EQ(run("--name a").exit_code, 0);
  const auto report =
      run_command(bench("report --db " + db_.string() + " --runs a --out " +
                        (folder_ / "report").string() + " --published " + list.string()));
  EXPECT_EQ(report.exit_code, 1) << report.err;
  EXPECT_NE(report.err.find(list.string() + ": a table of published results must be a map"),
            std::string::npos)
      << report.err;
}

// A shard is data anyone may have edited: options nested 100,000 deep (a segfault once) and
// counts no scoring gives refuse it by name, and the catalog keeps nothing of it.
TEST_F(RoseBenchIntegrityTest, AShardWithDeeplyNestedOptionsOrImpossibleCountsIsRefusedByName) {
  const fs::path shard = folder_ / "shard.db";
  fs::copy_file(db_, shard);
  ASSERT_EQ(run_command(bench("run --quiet --db " + shard.string() +
                              " --predictor sgbm --name s --shard 0/2"))
                .exit_code,
            0);
  const auto merge = [&](const std::string& sql, const std::string& problem) {
    const fs::path edited = folder_ / "edited.db";
    fs::copy_file(shard, edited, fs::copy_options::overwrite_existing);
    SQLite::Database(edited.string(), SQLite::OPEN_READWRITE).exec(sql);
    const auto result = run_command(bench("merge --db " + db_.string() + " " + edited.string()));
    EXPECT_EQ(result.exit_code, 1) << result.err;
    EXPECT_NE(result.err.find(edited.string() + ": benchmark 's'"), std::string::npos)
        << result.err;
    EXPECT_NE(result.err.find(problem), std::string::npos) << result.err;
    EXPECT_EQ(query_number(db_, "SELECT count(*) FROM benchmarks"), 0);
  };
  merge("UPDATE benchmarks SET options_json = '{\"shard\": \"0/2\", \"x\": " +
            std::string(100'000, '[') + std::string(100'000, ']') + "}'",
        "options: JSON nested deeper than 64 levels");
  merge("UPDATE benchmark_counts SET abs_error_sum = -1e300", "a sum of errors of -1e+300");
  merge("UPDATE benchmark_counts SET over_3 = 10 * valid + 1", "pixels over 3 px");
  merge("UPDATE benchmark_items SET predicted_pixels = ground_truth_pixels + 1", "predicted of");
  // As scored, it merges.
  const auto merged = run_command(bench("merge --db " + db_.string() + " " + shard.string()));
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
}

// `predict --out` replaces only an earlier prediction, and only with --force: never a dataset's
// ground truth (which reads as a prediction does), a catalog, an image, a link or a device.
TEST_F(RoseBenchIntegrityTest, APredictionNeverReplacesAFileItDidNotMake) {
  const fs::path image = sample_ / "training/image_2/000000_10.png";
  const std::string pair = " --left " + image.string() + " --right " +
                           (sample_ / "training/image_3/000000_10.png").string();
  const auto predict = [&](const fs::path& out, const std::string& more = "") {
    return run_command(bench("predict --predictor sgbm" + pair + " --out " + out.string() + more));
  };
  const fs::path map = folder_ / "d.pfm";
  ASSERT_EQ(predict(map).exit_code, 0);
  const auto again = predict(map);
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("--out " + map.string() +
                           " exists (an earlier disparity map); give "
                           "--force"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(predict(map, " --force").exit_code, 0);

  const fs::path truth = sample_ / "training/disp_occ_0/000000_10.png";
  const fs::path link = folder_ / "link.png";
  fs::create_symlink(folder_ / "elsewhere.png", link);
  for (const auto& [out, words] : std::vector<std::pair<fs::path, std::string>>{
           {truth, "a file where a dataset keeps its own (the kitti2015 layout)"},
           {db_, "is an SQLite database"},
           {sample_ / "training/obj_map/000000_10.png", "the kitti2015 layout"},
           {folder_ / "notes.npy", "no disparity map this toolkit reads"},
           {link, "is a symbolic link"}}) {
    if (out.filename() == "notes.npy") testing::write_text(out, "a user's notes");
    const std::string before = fs::is_symlink(out) ? "" : testing::read_bytes(out);
    const auto result = predict(out, " --force");
    EXPECT_EQ(result.exit_code, 2) << out;
    EXPECT_NE(result.err.find(words), std::string::npos) << out << "\n" << result.err;
    if (!fs::is_symlink(out)) {
      EXPECT_EQ(testing::read_bytes(out), before) << out;
    }
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(folder_ / "elsewhere.png"));
  // The coloured picture follows the same rule: never a dataset's image.
  const fs::path other = sample_ / "training/image_2/000001_10.png";
  const std::string before = testing::read_bytes(other);
  const auto colour = predict(folder_ / "e.pfm", " --force --color " + other.string());
  EXPECT_EQ(colour.exit_code, 2) << colour.err;
  EXPECT_NE(colour.err.find("--color " + other.string()), std::string::npos) << colour.err;
  EXPECT_EQ(testing::read_bytes(other), before);
}

}  // namespace
}  // namespace rose
