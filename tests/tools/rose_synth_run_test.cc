// End-to-end synthesis with the rose-synth executable: a run killed with SIGKILL and restarted
// finishes the rest with no duplicate rows, no leftover temporary files and valid checksums.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>
#include <tuple>

#include "rose/catalog/path_safety.h"
#include "rose/core/hashing.h"
#include "rose/data/disparity_io.h"
#include "rose_tool_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::synth;
using testing::TemporaryFolder;

long rendition_rows(const fs::path& db) {
  try {
    SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
    return database.execAndGet("SELECT count(*) FROM renditions").getInt();
  } catch (const std::exception&) {
    return 0;  // not created yet
  }
}

class RoseSynthRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(testing::make_indexed_sample(sample_, db_, 30, "320x128"));
  }

  TemporaryFolder folder_;
  fs::path sample_ = folder_ / "sample";
  fs::path db_ = folder_ / "catalog.db";
  fs::path out_ = folder_ / "out";
};

TEST_F(RoseSynthRunTest, KilledRunResumesToACompleteConsistentResult) {
  const std::string run = "run --quiet --jobs 2 --depth gt --db " + db_.string() + " --out " +
                          out_.string() + " --weather night,fog,rain";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + synth(run) + " >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  // Kill as soon as the first batch is committed: mid-run, with items in flight.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (rendition_rows(db_) < 16 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  const long after_kill = rendition_rows(db_);
  EXPECT_LT(after_kill, 90);

  const auto resumed = run_command(synth(run));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(rendition_rows(db_), 90);  // 30 samples x 3 weathers, no duplicates
  for (const auto& entry : fs::recursive_directory_iterator(out_))
    EXPECT_EQ(entry.path().filename().string().find(".rose-tmp"), std::string::npos)
        << entry.path();
  const auto verify = run_command(synth("verify --db " + db_.string()));
  EXPECT_EQ(verify.exit_code, 0) << verify.err;
  EXPECT_NE(verify.out.find("180 files checked, 0 missing or changed"), std::string::npos)
      << verify.out;
  const auto status_json =
      nlohmann::json::parse(run_command(synth("status --json --db " + db_.string())).out);
  for (const char* weather : {"night", "fog", "rain"}) {
    EXPECT_EQ(status_json["renditions"][weather]["done"], 30) << weather;
    EXPECT_EQ(status_json["renditions"][weather]["pending"], 0) << weather;
    EXPECT_LE(status_json["renditions"][weather]["consistency_median"].get<double>(), 2.0);
  }
}

TEST_F(RoseSynthRunTest, VerifyExportAndPreview) {
  ASSERT_EQ(run_command(synth("run --quiet --depth gt --db " + db_.string() + " --out " +
                              out_.string() + " --weather fog --split training"))
                .exit_code,
            0);
  // Renditions are listed with --renditions; a weather filter that only renditions match says so.
  const auto samples_only = run_command(synth("list --db " + db_.string() + " --weather fog"));
  EXPECT_EQ(samples_only.exit_code, 0);
  EXPECT_NE(samples_only.err.find("30 renditions do: add --renditions"), std::string::npos)
      << samples_only.err;
  const auto listed =
      run_command(synth("list --db " + db_.string() + " --weather fog --renditions --json"));
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const auto renditions = nlohmann::json::parse(listed.out);
  ASSERT_EQ(renditions.size(), 30u);
  EXPECT_EQ(renditions[0]["weather"], "fog");
  EXPECT_EQ(renditions[0]["status"], "done");
  EXPECT_EQ(renditions[0]["translator"], "fog");  // the physics translator of that weather
  EXPECT_TRUE(renditions[0]["consistency"].is_number());
  EXPECT_EQ(renditions[0]["dataset"], "kitti2015");
  EXPECT_EQ(nlohmann::json::parse(run_command(synth("list --db " + db_.string() +
                                                    " --weather night --renditions --json"))
                                      .out)
                .size(),
            0u);
  const auto table = run_command(synth("list --db " + db_.string() + " --renditions"));
  EXPECT_NE(table.out.find("consistency"), std::string::npos) << table.out;
  EXPECT_NE(table.err.find("30 renditions"), std::string::npos) << table.err;

  const auto exported = run_command(synth("export --db " + db_.string() + " --format jsonl --out " +
                                          (folder_ / "r.jsonl").string()));
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const std::string lines = testing::read_bytes(folder_ / "r.jsonl");
  const auto first = nlohmann::json::parse(lines.substr(0, lines.find('\n')));
  for (const char* key : {"sample_id", "weather", "severity", "split_label", "left", "right",
                          "disparity", "clear_left", "clear_right"})
    EXPECT_TRUE(first.contains(key)) << key;
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 30);
  EXPECT_TRUE(fs::path(first["left"].get<std::string>()).is_absolute());

  ASSERT_EQ(run_command(synth("export --db " + db_.string() + " --format rose --out " +
                              (folder_ / "rose").string()))
                .exit_code,
            0);
  const std::string dataset = catalog::dataset_folder("kitti2015", sample_);
  EXPECT_TRUE(fs::exists(folder_ / "rose/fog" / dataset / "training/image_2/000000_10.png"));
  EXPECT_TRUE(fs::exists(folder_ / "rose/clear" / dataset / "training/image_2/000000_10.png"));

  const auto preview = run_command(synth("preview --db " + db_.string() + " --out " +
                                         (folder_ / "sheet.png").string() + " --samples 3"));
  ASSERT_EQ(preview.exit_code, 0) << preview.err;
  EXPECT_TRUE(fs::exists(folder_ / "sheet.png"));

  // A changed output is caught.
  testing::write_text(out_ / "fog" / dataset / "training/image_2/000003_10.png", "tampered");
  const auto verify = run_command(synth("verify --db " + db_.string()));
  EXPECT_EQ(verify.exit_code, 3);
  EXPECT_NE(verify.err.find("000003_10.png: checksum differs"), std::string::npos) << verify.err;
}

TEST_F(RoseSynthRunTest, UsageErrors) {
  EXPECT_EQ(run_command(synth("run --depth gt --db " + db_.string() + " --out x --weather hail"))
                .exit_code,
            2);
  EXPECT_EQ(
      run_command(synth("run --depth gt --db " + db_.string() + " --out x --severity 9")).exit_code,
      2);
  EXPECT_EQ(
      run_command(synth("run --depth gt --db " + db_.string() + " --out x --shard 3/2")).exit_code,
      2);
  EXPECT_EQ(
      run_command(synth("run --depth gt --db " + db_.string() + " --out x --set visibility_m"))
          .exit_code,
      2);
  EXPECT_EQ(run_command(synth("run --depth gt --db " + (folder_ / "none.db").string() + " --out x"))
                .exit_code,
            1);
}

// --depth PREDICTOR: the physics weathers take their depth from an estimate of the clear pair, so a
// dataset without ground truth gets weather and the images carry no label: with and without the
// ground-truth files the renditions are the same bytes. The depth source is listed, exported and
// part of the recipe (another estimate redoes the renditions); a damaged or poisoned depth cache
// is not used.
TEST(RoseSynthDepth, EstimatedDepthNeedsNoGroundTruthAndCarriesNone) {
  TemporaryFolder folder;
  const fs::path with = folder / "with", without = folder / "without";
  ASSERT_EQ(
      run_command(synth("sample --out " + with.string() + " --frames 2 --size 320x96")).exit_code,
      0);
  fs::copy(with, without, fs::copy_options::recursive);
  for (const char* part : {"disp_occ_0", "disp_noc_0", "obj_map"})
    fs::remove_all(without / "training" / part);
  for (const fs::path& root : {with, without})
    ASSERT_EQ(run_command(synth("index --quiet --db " + (root.string() + ".db") +
                                " --dataset kitti2015 --root " + root.string()))
                  .exit_code,
              0);
  const auto fog = [&](const fs::path& root, const std::string& more) {
    return run_command(synth("run --quiet --jobs 2 --weather fog --db " + root.string() + ".db" +
                             " --out " + root.string() + "-out" + more));
  };
  // No depth is taken unasked, the labels least of all.
  const auto unasked = fog(with, "");
  EXPECT_EQ(unasked.exit_code, 2);
  EXPECT_NE(unasked.err.find("--depth: fog need"), std::string::npos) << unasked.err;
  EXPECT_NE(unasked.err.find("--depth sgbm"), std::string::npos) << unasked.err;
  EXPECT_FALSE(fs::exists(with.string() + "-out"));
  const auto refused = fog(without, " --depth gt");
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("no ground-truth disparity"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--depth sgbm"), std::string::npos) << refused.err;
  for (const fs::path& root : {with, without}) {
    const auto made = fog(root, " --depth sgbm");
    ASSERT_EQ(made.exit_code, 0) << made.err;
    EXPECT_NE(made.out.find("synthesised 2 renditions"), std::string::npos) << made.out;
  }
  const std::string image = "training/image_2/000001_10.png";
  const auto rendition = [&](const fs::path& root) {
    for (const auto& entry : fs::recursive_directory_iterator(root.string() + "-out/fog"))
      if (entry.path().generic_string().find(image) != std::string::npos)
        return testing::read_bytes(entry.path());
    ADD_FAILURE() << "no fog rendition of " << image << " below " << root;
    return std::string();
  };
  EXPECT_EQ(rendition(with), rendition(without));
  EXPECT_EQ(fog(with, " --depth gt").exit_code, 0);  // made again, from the labels
  EXPECT_NE(rendition(with), rendition(without));

  const auto listed =
      run_command(synth("list --renditions --json --db " + without.string() + ".db"));
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  for (const auto& row : nlohmann::json::parse(listed.out)) EXPECT_EQ(row["depth_source"], "sgbm");
  const auto exported = run_command(synth("export --format jsonl --db " + without.string() +
                                          ".db --out " + (folder / "x.jsonl").string()));
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_NE(testing::read_bytes(folder / "x.jsonl").find("\"depth_source\":\"sgbm\""),
            std::string::npos);
  // The same estimate again: nothing to do; another one: every rendition redone.
  EXPECT_NE(fog(without, " --depth sgbm").out.find("2 already done"), std::string::npos);
  // The depth cache is an input like any other: a map no pair of this width can have (1e30
  // everywhere, its hash beside it made to match) and a file cut short are estimated again, so a
  // forced run makes the same bytes as before.
  const std::string before = rendition(without);
  std::vector<fs::path> caches;
  for (const auto& entry : fs::recursive_directory_iterator(without.string() + "-out/.depth"))
    if (entry.path().extension() == ".pfm") caches.push_back(entry.path());
  ASSERT_EQ(caches.size(), 2u);
  data::write_disparity(caches[0], cv::Mat1f(96, 320, 1e30f));
  testing::write_text(caches[0].string() + ".xxh3",
                      core::hash_to_hex(core::hash_file(caches[0])) + "\n");
  const std::string cut = testing::read_bytes(caches[1]);
  testing::write_bytes(caches[1], cut.substr(0, cut.size() / 3));
  const auto forced = fog(without, " --depth sgbm --force");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(rendition(without), before);
  EXPECT_EQ(testing::read_bytes(caches[1]), cut);
  const auto other = fog(without, " --depth sgbm --depth-param num_disparities=32");
  EXPECT_NE(other.out.find("synthesised 2 renditions"), std::string::npos) << other.out;
  EXPECT_EQ(fog(without, " --depth gt --depth-param num_disparities=32").exit_code,
            2);  // gt takes none
}

// preview --out and export --out (jsonl, filelist) replace only an earlier file of their own,
// and only with --force: never the catalog, a dataset's image or another program's file.
TEST_F(RoseSynthRunTest, PreviewAndExportNeverReplaceAFileTheyDidNotMake) {
  ASSERT_EQ(run_command(synth("run --quiet --depth gt --db " + db_.string() + " --out " +
                              out_.string() + " --weather fog"))
                .exit_code,
            0);
  const std::string preview = "preview --samples 2 --db " + db_.string() + " --out ";
  const std::string jsonl = "export --format jsonl --db " + db_.string() + " --out ";
  const std::string filelist = "export --format filelist --db " + db_.string() + " --out ";
  for (const auto& [command, out] :
       {std::pair{preview, folder_ / "sheet.png"}, std::pair{jsonl, folder_ / "r.jsonl"},
        std::pair{filelist, folder_ / "r.txt"}}) {
    ASSERT_EQ(run_command(synth(command + out.string())).exit_code, 0) << command;
    const auto again = run_command(synth(command + out.string()));
    EXPECT_EQ(again.exit_code, 2) << again.err;
    EXPECT_NE(again.err.find("--out " + out.string() + " exists ("), std::string::npos)
        << again.err;
    const auto forced = run_command(synth(command + out.string() + " --force"));
    EXPECT_EQ(forced.exit_code, 0) << forced.err;
  }
  const fs::path image = sample_ / "training/image_2/000000_10.png";
  testing::write_text(folder_ / "notes.txt", "a user's notes\n");
  for (const auto& [command, out, words] :
       std::vector<std::tuple<std::string, fs::path, std::string>>{
           {preview, image, "the kitti2015 layout"},
           {preview, db_, "is an SQLite database"},
           {preview, folder_ / "r.jsonl", "no 8-bit colour picture this toolkit reads"},
           {jsonl, db_, "is an SQLite database"},
           {jsonl, folder_ / "notes.txt", "another program's file"},
           {filelist, folder_ / "r.jsonl", "another program's file"},
           {filelist, image, "another program's file"}}) {
    const std::string before = testing::read_bytes(out);
    const auto result = run_command(synth(command + out.string() + " --force"));
    EXPECT_EQ(result.exit_code, 2) << command << out;
    EXPECT_NE(result.err.find(words), std::string::npos) << command << out << "\n" << result.err;
    EXPECT_EQ(testing::read_bytes(out), before) << out;
  }
}

}  // namespace
}  // namespace rose
