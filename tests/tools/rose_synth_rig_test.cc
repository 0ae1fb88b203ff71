// The stereo-rig corruptions end to end, as a user runs them: rose-synth makes them from the
// built-in sample under their rig-* labels, the same seed gives the same bytes, the left view
// stays the clear one, rose-bench scores them like any rendition, and a dataset that cannot
// render a later instant is refused by name.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "rose/data/image_io.h"
#include "rose_tool_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using testing::bench;
using testing::run_command;
using testing::synth;
using testing::TemporaryFolder;

const char* const kRigCorruptions =
    "rig-vshift,rig-rotation,rig-exposure,rig-white-balance,rig-defocus,rig-delay";

struct RenditionRow {
  std::string label, status, left_path, right_path, hashes;
  bool has_consistency = false, has_pair_consistency = false;
};

// weather -> its rendition of the sample's first frame, from renditions made into `out`.
std::map<std::string, RenditionRow> renditions(const fs::path& db, const fs::path& out) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
  SQLite::Statement query(database,
                          "SELECT r.weather, r.split_label, r.status, r.left_path, r.right_path, "
                          "r.left_hash || r.right_hash, r.consistency IS NOT NULL, "
                          "r.pair_consistency IS NOT NULL FROM renditions r JOIN samples s ON "
                          "s.id = r.sample_id WHERE r.output_root = ? AND s.left_path LIKE "
                          "'%000000_10.png'");
  query.bind(1, fs::absolute(out).lexically_normal().generic_string());
  std::map<std::string, RenditionRow> rows;
  while (query.executeStep())
    rows[query.getColumn(0).getString()] = {
        query.getColumn(1).getString(),  query.getColumn(2).getString(),
        query.getColumn(3).getString(),  query.getColumn(4).getString(),
        query.getColumn(5).getString(),  query.getColumn(6).getInt() != 0,
        query.getColumn(7).getInt() != 0};
  return rows;
}

class RoseSynthRigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(testing::make_indexed_sample(sample_, db_, 2, "320x96"));
  }

  testing::CommandResult run(const fs::path& out, const std::string& more = "") {
    return run_command(synth("run --quiet --depth gt --seed 4 --db " + db_.string() + " --out " +
                             out.string() + " --weather " + kRigCorruptions + more));
  }

  TemporaryFolder folder_;
  fs::path sample_ = folder_ / "sample";
  fs::path db_ = folder_ / "catalog.db";
};

TEST_F(RoseSynthRigTest, EveryCorruptionIsMadeFromTheSampleAndScoredUnderItsLabel) {
  const fs::path out = folder_ / "rig";
  auto result = run(out);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("synthesised 12 renditions, 0 rejected, 0 failed"), std::string::npos)
      << result.out;
  const auto rows = renditions(db_, out);
  ASSERT_EQ(rows.size(), 6u);
  const cv::Mat clear_left = data::read_image(sample_ / "training/image_2/000000_10.png");
  const cv::Mat clear_right = data::read_image(sample_ / "training/image_3/000000_10.png");
  // Corruptions that move the right view off its labels have no consistency score; those of the
  // right camera alone keep the scene's and have one.
  const std::set<std::string> misaligned = {"rig-vshift", "rig-rotation", "rig-delay"};
  for (const auto& [weather, row] : rows) {
    EXPECT_EQ(row.label, weather) << "labelled as named, at the default severity";
    EXPECT_EQ(row.status, "done") << weather;
    EXPECT_EQ(row.has_consistency, misaligned.count(weather) == 0) << weather;
    EXPECT_TRUE(row.has_pair_consistency) << weather;
    EXPECT_EQ(cv::norm(data::read_image(out / row.left_path), clear_left, cv::NORM_INF), 0.0)
        << weather << ": the left view and its labels are the clear pair's";
    EXPECT_GT(cv::norm(data::read_image(out / row.right_path), clear_right, cv::NORM_L1), 0.0)
        << weather;
  }

  // The same command into another folder: the same bytes.
  const fs::path again = folder_ / "again";
  ASSERT_EQ(run(again).exit_code, 0);
  const auto repeated = renditions(db_, again);
  for (const auto& [weather, row] : rows)
    EXPECT_EQ(repeated.at(weather).hashes, row.hashes) << weather;

  // Another severity is another split.
  ASSERT_EQ(run(folder_ / "s5", " --severity 5").exit_code, 0);
  EXPECT_EQ(renditions(db_, folder_ / "s5").at("rig-delay").label, "rig-delay-s5");

  // rose-bench scores them like any rendition, per label.
  result = run_command(bench("run --quiet --db " + db_.string() +
                             " --predictor sgbm --name sgbm --weather clear,rig-vshift,rig-delay,"
                             "rig-exposure-s5"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  SQLite::Database database(db_.string(), SQLite::OPEN_READONLY);
  SQLite::Statement labels(
      database,
      "SELECT split_label, count(*) FROM benchmark_items WHERE status = 'done' "
      "GROUP BY split_label ORDER BY split_label");
  std::map<std::string, int> scored;
  while (labels.executeStep())
    scored[labels.getColumn(0).getString()] = labels.getColumn(1).getInt();
  // Both samples under each label asked for, and no other label.
  const std::map<std::string, int> expected = {
      {"clear", 2}, {"rig-delay", 2}, {"rig-exposure-s5", 2}, {"rig-vshift", 2}};
  EXPECT_EQ(scored, expected);
}

TEST_F(RoseSynthRigTest, ADatasetThatCannotRenderALaterInstantIsAUsageError) {
  // The same pairs without the sample's marker: a KITTI 2015 folder like any other.
  const fs::path kitti = folder_ / "kitti";
  fs::copy(sample_, kitti, fs::copy_options::recursive);
  fs::remove(kitti / "rose-sample.json");
  const fs::path db = folder_ / "kitti.db";
  ASSERT_EQ(run_command(synth("index --quiet --db " + db.string() + " --dataset kitti2015 --root " +
                              kitti.string()))
                .exit_code,
            0);
  const auto result = run_command(synth("run --quiet --depth gt --db " + db.string() + " --out " +
                                        (folder_ / "out").string() + " --weather rig-delay"));
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("rig-delay"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("kitti2015"), std::string::npos) << result.err;
  // The other corruptions need no later instant and are made from any dataset.
  EXPECT_EQ(run_command(synth("run --quiet --depth gt --db " + db.string() + " --out " +
                              (folder_ / "out").string() + " --weather rig-vshift,rig-defocus"))
                .exit_code,
            0);
  // With the sample beside it, the run goes on: the delay for the sample's pairs, the KITTI copy
  // left out of it (and counted), and every other corruption for both.
  ASSERT_EQ(run_command(synth("index --quiet --db " + db.string() + " --dataset kitti2015 --root " +
                              sample_.string()))
                .exit_code,
            0);
  const auto mixed =
      run_command(synth("run --quiet --depth gt --db " + db.string() + " --out " +
                        (folder_ / "mixed").string() + " --weather rig-delay,rig-exposure"));
  ASSERT_EQ(mixed.exit_code, 0) << mixed.err;
  EXPECT_NE(mixed.err.find("warning: 2 pairs left out of the corruptions that render a later "
                           "instant"),
            std::string::npos)
      << mixed.err;
  EXPECT_NE(mixed.out.find("synthesised 6 renditions"), std::string::npos) << mixed.out;
}

}  // namespace
}  // namespace rose
