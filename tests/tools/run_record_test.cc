// The run records rose-synth and rose-bench write into a catalog: what a reader of `runs` (a
// report, a user's query, a later session's comparison) finds there stays what it was before
// the options were declared in tables. The expected records are those the tools wrote at
// bd7148a, before the option tables, for the same commands.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rose_tool_commands.h"
#include "test_support.h"

namespace rose {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::bench;
using testing::run_command;
using testing::synth;
using testing::TemporaryFolder;

// The options of the catalog's runs of `tool`, oldest first.
std::vector<json> recorded_options(const fs::path& db, const std::string& tool) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
  SQLite::Statement query(database, "SELECT options_json FROM runs WHERE tool = ? ORDER BY id");
  query.bind(1, tool);
  std::vector<json> records;
  while (query.executeStep()) records.push_back(json::parse(query.getColumn(0).getString()));
  return records;
}

class RunRecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(testing::make_indexed_sample(sample_, db_, 2, "160x96"));
  }

  TemporaryFolder folder_;
  fs::path sample_ = folder_ / "sample";
  fs::path db_ = folder_ / "catalog.db";
};

// What the runs of `tool` recorded as their summaries, oldest first.
std::vector<json> recorded_summaries(const fs::path& db, const std::string& tool) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
  SQLite::Statement query(database, "SELECT summary_json FROM runs WHERE tool = ? ORDER BY id");
  query.bind(1, tool);
  std::vector<json> summaries;
  while (query.executeStep()) summaries.push_back(json::parse(query.getColumn(0).getString()));
  return summaries;
}

// The records and summaries are those the tools wrote at 9119084, before index's table.
TEST_F(RunRecordTest, RoseSynthIndexRecordsWhatItRecordedBeforeTheOptionTable) {
  const auto result =
      run_command(synth("index --quiet --db " + db_.string() + " --dataset kitti2015 --root " +
                        sample_.string() + " --split training --jobs 1"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<json> records = recorded_options(db_, "rose-synth index");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(
      records[0],
      json({{"dataset", "kitti2015"}, {"jobs", 0}, {"root", sample_.string()}, {"split", ""}}));
  EXPECT_EQ(records[1], json({{"dataset", "kitti2015"},
                              {"jobs", 1},
                              {"root", sample_.string()},
                              {"split", "training"}}));
  const std::vector<json> summaries = recorded_summaries(db_, "rose-synth index");
  ASSERT_EQ(summaries.size(), 2u);
  EXPECT_EQ(summaries[0], json::parse(R"({"added":2,"incomplete":false,"kept":0,"removed":0,
      "scanned":2,"skipped":0,"unchanged":0,"updated":0})"));
  EXPECT_EQ(summaries[1], json::parse(R"({"added":0,"incomplete":false,"kept":0,"removed":0,
      "scanned":2,"skipped":0,"unchanged":2,"updated":0})"));
}

TEST_F(RunRecordTest, RoseSynthRunRecordsWhatItRecordedBeforeTheOptionTable) {
  const fs::path fog = folder_ / "fog", night = folder_ / "night";
  auto result =
      run_command(synth("run --quiet --db " + db_.string() + " --out " + fog.string() +
                        " --weather fog,rain --depth gt --seed 7 --set camera_vignetting=0.2"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = run_command(synth("run --quiet --db " + db_.string() + " --out " + night.string() +
                             " --weather night --depth sgbm --depth-param num_disparities=64 "
                             "--severity 2 --format png --max-inconsistency 5 --shard 0/1 "
                             "--split training --jobs 1 --timeout 30"));
  ASSERT_EQ(result.exit_code, 0) << result.err;

  const std::vector<json> records = recorded_options(db_, "rose-synth run");
  ASSERT_EQ(records.size(), 2u);
  json expected = json::parse(R"({"batch":1,"dataset":"","depth":"gt","depth_params":[],
      "device":"auto","format":"","max_inconsistency":0.0,
      "overrides":{"camera_vignetting":0.2},"seed":7,
      "sequences":[],"severity":0,"shard":"","source_weather":"clear","split":"",
      "stereo_fuse":false,"translator":"physics","weather":["fog","rain"]})");
  expected["out"] = fog.string();
  EXPECT_EQ(records[0], expected) << records[0].dump();
  expected = json::parse(R"({"batch":1,"dataset":"","depth":"sgbm",
      "depth_params":["num_disparities=64"],"device":"auto","format":"png",
      "max_inconsistency":5.0,"overrides":{},"seed":0,"sequences":[],"severity":2,"shard":"0/1",
      "source_weather":"clear","split":"training","stereo_fuse":false,"translator":"physics",
      "weather":["night"]})");
  expected["out"] = night.string();
  EXPECT_EQ(records[1], expected) << records[1].dump();
}

TEST_F(RunRecordTest, RoseBenchRunRecordsWhatItRecordedBeforeTheOptionTable) {
  auto result = run_command(synth("run --quiet --db " + db_.string() + " --out " +
                                  (folder_ / "adverse").string() + " --weather night --depth gt"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result =
      run_command(bench("run --quiet --db " + db_.string() +
                        " --predictor sgbm --name s --param num_disparities=64 --max-disp 192"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = run_command(bench("run --quiet --db " + db_.string() +
                             " --predictor sgbm --name s2 --suite sample --weather clear,syn-night"
                             " --no-interpolate --jobs 1"));
  ASSERT_EQ(result.exit_code, 0) << result.err;

  const std::vector<json> records = recorded_options(db_, "rose-bench run");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0], json::parse(R"({"dataset":null,"interpolate":true,"jobs":0,"labels":[],
      "max_disp":192.0,"predictor_parameters":{"num_disparities":"64"},"splits":[]})"))
      << records[0].dump();
  EXPECT_EQ(records[1], json::parse(R"json({"dataset":"kitti2015","interpolate":false,"jobs":1,
      "labels":["clear","syn-night"],"max_disp":192.0,"predictor_parameters":{},
      "splits":["training"],"suite":{"columns":[
        {"label":"clear","splits":[],"title":"Clear"},
        {"label":"syn-fog","splits":[],"title":"Foggy (synthetic)"},
        {"label":"syn-rain","splits":[],"title":"Rainy (synthetic)"},
        {"label":"syn-night","splits":[],"title":"Night (synthetic)"}],
        "name":"sample","resolution":"","splits":["training"]}})json"))
      << records[1].dump();
}

}  // namespace
}  // namespace rose
