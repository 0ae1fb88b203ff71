// rose-bench end to end: metrics on one pair, a run over the built-in sample and its renditions,
// the report rendered in headless Chromium, a run sharded over processes and merged, and the exit
// codes and messages of bad inputs.

#include <SQLiteCpp/SQLiteCpp.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thread>

#include "rose/data/disparity_io.h"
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

std::string find_chromium() {
  for (const char* candidate : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(candidate)) return candidate;
  return "";
}

TEST(RoseBench, MetricsOfOnePairAsJson) {
  TemporaryFolder folder;
  const cv::Mat1f truth = (cv::Mat1f(1, 4) << 10, 10, 10, 100);
  const cv::Mat1f prediction = (cv::Mat1f(1, 4) << 10, 14, NAN, 104);
  data::write_disparity(folder / "gt.png", truth);
  data::write_disparity(folder / "pred.pfm", prediction);
  const auto result = run_command(bench("metrics --json --gt " + (folder / "gt.png").string() +
                                        " --pred " + (folder / "pred.pfm").string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json json = nlohmann::json::parse(result.out);
  for (const char* key :
       {"epe", "bad0.5", "bad1", "bad2", "bad3", "bad4", "bad5", "d1", "valid", "density", "est"})
    EXPECT_TRUE(json.contains(key)) << key;
  // The hole takes min(14, 104) = 14: errors 0, 4, 4, 4.
  EXPECT_EQ(json["valid"], 4);
  EXPECT_DOUBLE_EQ(json["epe"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(json["bad3"].get<double>(), 75.0);
  EXPECT_DOUBLE_EQ(json["d1"].get<double>(), 50.0);  // 4 px on 100 is not > 5%
  EXPECT_DOUBLE_EQ(json["density"].get<double>(), 75.0);
  EXPECT_EQ(json["est"]["valid"], 3);
  EXPECT_NEAR(json["est"]["epe"].get<double>(), 8.0 / 3, 1e-12);
}

// Pairs as users have them: grey or 16-bit images are matched as 8-bit RGB, a pair of two sizes
// and an output format the colour map cannot have are refused before predicting.
TEST(RoseBench, PredictTakesGreyAndSixteenBitPairsAndRefusesMismatches) {
  testing::TemporaryFolder folder;
  const cv::Mat rgb = testing::make_rgb_image(96, 48, 1);
  cv::Mat grey, wide;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  grey.convertTo(wide, CV_16U, 257.0);
  data::write_image(folder / "rgb.png", rgb);
  data::write_image(folder / "grey.png", grey);
  data::write_image(folder / "wide.png", wide);
  data::write_image(folder / "small.png", testing::make_rgb_image(64, 48, 2));
  // Each pair writes d.pfm again: an earlier map, which --force replaces.
  const auto predict = [&](const std::string& left, const std::string& right,
                           const std::string& more = "") {
    return run_command(bench("predict --predictor sgbm --left " + (folder / left).string() +
                             " --right " + (folder / right).string() + " --out " +
                             (folder / "d.pfm").string() + " --force" + more));
  };
  for (const auto& [left, right] : std::vector<std::pair<std::string, std::string>>{
           {"rgb.png", "grey.png"}, {"wide.png", "wide.png"}, {"grey.png", "wide.png"}}) {
    const auto result = predict(left, right);
    EXPECT_EQ(result.exit_code, 0) << left << " " << right << "\n" << result.err;
  }
  const auto sizes = predict("rgb.png", "small.png");
  EXPECT_EQ(sizes.exit_code, 1);
  EXPECT_NE(sizes.err.find((folder / "small.png").string() + ": is 64x48, the left image 96x48"),
            std::string::npos)
      << sizes.err;
  const auto color = predict("rgb.png", "grey.png", " --color " + (folder / "c.pfm").string());
  EXPECT_EQ(color.exit_code, 2);
  EXPECT_NE(color.err.find("give a .png name"), std::string::npos) << color.err;
}

TEST(RoseBench, MetricsBadInputsNameTheFile) {
  TemporaryFolder folder;
  data::write_disparity(folder / "gt.png", cv::Mat1f(4, 6, 5.0f));
  data::write_disparity(folder / "small.png", cv::Mat1f(4, 5, 5.0f));
  auto result = run_command(bench("metrics --gt " + (folder / "gt.png").string() + " --pred " +
                                  (folder / "small.png").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find((folder / "small.png").string()), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("5x4"), std::string::npos) << result.err;
  result = run_command(bench("metrics --gt " + (folder / "gt.png").string() + " --pred " +
                             (folder / "missing.png").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find((folder / "missing.png").string()), std::string::npos) << result.err;
  EXPECT_EQ(run_command(bench("metrics --gt x.png")).exit_code, 2);
}

class RoseBenchRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(testing::make_indexed_sample(sample_, db_, 3, "320x128"));
  }

  TemporaryFolder folder_;
  fs::path sample_ = folder_ / "sample";
  fs::path db_ = folder_ / "catalog.db";
};

TEST_F(RoseBenchRunTest, SampleToReportRendersInChromium) {
  ASSERT_EQ(run_command(synth("run --quiet --depth gt --db " + db_.string() + " --out " +
                              (folder_ / "adverse").string() + " --weather night,fog,rain"))
                .exit_code,
            0);
  auto result = run_command(
      bench("run --quiet --db " + db_.string() + " --predictor sgbm --name sgbm --suite sample"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("scored 12 pairs"), std::string::npos) << result.out;
  // Rerunning the same command finds everything done.
  result = run_command(
      bench("run --quiet --db " + db_.string() + " --predictor sgbm --name sgbm --suite sample"));
  EXPECT_NE(result.out.find("0 pairs, 0 failed, 12 already done"), std::string::npos) << result.out;

  const fs::path report = folder_ / "report";
  result = run_command(bench("report --db " + db_.string() + " --runs sgbm --out " +
                             report.string() + " --published drivingstereo"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"report.md", "report.html", "results.csv", "results.json", "table.tex"})
    EXPECT_TRUE(fs::exists(report / file)) << file;
  const std::string markdown = testing::read_bytes(report / "report.md");
  EXPECT_NE(markdown.find("Night (synthetic)"), std::string::npos);

  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup installs it)";
  result = run_command(chromium +
                       " --headless --no-sandbox --disable-gpu --virtual-time-budget=10000 "
                       "--dump-dom file://" +
                       (report / "report.html").string() + " 2>/dev/null");
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("data-rendered=\"ok\""), std::string::npos)
      << result.out.substr(0, 400);
  EXPECT_NE(result.out.find("data-charts=\"6\""), std::string::npos);
  EXPECT_EQ(result.out.find("data-images=\"0\""), std::string::npos);
}

// A weather and a rig corruption scored at several severities: report.html draws each metric of
// each run against the physical value of the severities (the presets' axes), and renders.
TEST_F(RoseBenchRunTest, SeveritiesScoredDrawRobustnessCurvesInTheirPhysicalUnits) {
  const std::string out = (folder_ / "adverse").string();
  for (const std::string weather : {"fog", "rig-vshift"})
    for (const char* severity : {"1", "3", "5"}) {
      const auto made =
          run_command(synth("run --quiet --depth gt --db " + db_.string() + " --out " + out +
                            " --weather " + weather + " --severity " + severity));
      ASSERT_EQ(made.exit_code, 0) << made.err;
    }
  for (const char* name : {"sgbm", "sgbm-small"}) {
    const auto scored = run_command(
        bench("run --quiet --db " + db_.string() + " --name " + name + " --predictor sgbm" +
              (std::string(name) == "sgbm" ? "" : " --param block_size=3")));
    ASSERT_EQ(scored.exit_code, 0) << scored.err;
  }
  const fs::path report = folder_ / "report";
  const auto written = run_command(
      bench("report --db " + db_.string() + " --runs sgbm,sgbm-small --out " + report.string()));
  ASSERT_EQ(written.exit_code, 0) << written.err;
  const std::string html = testing::read_bytes(report / "report.html");
  ASSERT_NE(html.find("Robustness curves"), std::string::npos);
  for (const char* text : {"fog: EPE (px)", "rig-vshift: D1 (%)", ">visibility (m)<",
                           ">vertical misalignment (px)<", ">30<", ">300<", ">0.5<"})
    EXPECT_NE(html.find(text), std::string::npos) << text;
  // The tables keep their columns: one per label, none per family.
  const std::string markdown = testing::read_bytes(report / "report.md");
  EXPECT_EQ(markdown.find("Robustness"), std::string::npos);

  const std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (scripts/setup installs it)";
  const auto dom = run_command(chromium +
                               " --headless --no-sandbox --disable-gpu --virtual-time-budget=10000 "
                               "--dump-dom file://" +
                               (report / "report.html").string() + " 2>/dev/null");
  ASSERT_EQ(dom.exit_code, 0);
  EXPECT_NE(dom.out.find("data-rendered=\"ok\""), std::string::npos) << dom.out.substr(0, 400);
  // 2 bar charts, 7 error curves (clear and 6 renditions), 3 metrics x 2 families.
  EXPECT_NE(dom.out.find("data-charts=\"15\""), std::string::npos);
}

// Rows of a query as text, one line each, for comparing what two catalogs hold.
std::string query_rows(const fs::path& db, const std::string& sql) {
  SQLite::Database database(db.string(), SQLite::OPEN_READONLY);
  SQLite::Statement query(database, sql);
  std::ostringstream rows;
  while (query.executeStep()) {
    for (int c = 0; c < query.getColumnCount(); ++c) rows << query.getColumn(c).getString() << '|';
    rows << '\n';
  }
  return rows.str();
}

// table.tex without its last two columns, the peak memory and the time per pair, which measure
// the machine rather than the predictor.
std::string table_without_machine_columns(const fs::path& report) {
  std::istringstream table(testing::read_bytes(report / "table.tex"));
  std::string kept, line;
  while (std::getline(table, line)) {
    if (line.rfind("    sgbm &", 0) == 0)
      for (int column = 0; column < 2; ++column) line.erase(line.rfind(" & "));
    kept += line + '\n';
  }
  return kept;
}

TEST_F(RoseBenchRunTest, ThreeShardsMergedEqualOneRun) {
  ASSERT_EQ(run_command(synth("run --quiet --depth gt --db " + db_.string() + " --out " +
                              (folder_ / "adverse").string() + " --weather night,fog,rain"))
                .exit_code,
            0);
  const fs::path single = folder_ / "single.db";
  fs::copy_file(db_, single);
  std::vector<fs::path> shards;
  for (int i = 0; i < 3; ++i) {
    shards.push_back(folder_ / ("shard-" + std::to_string(i) + ".db"));
    fs::copy_file(db_, shards.back());
  }
  const std::string run = " --predictor sgbm --name sgbm --suite sample";
  auto result = run_command(bench("run --quiet --db " + single.string() + run));
  ASSERT_EQ(result.exit_code, 0) << result.err;

  // The shards as a Slurm array runs them: at the same time, each on its own copy.
  std::vector<testing::CommandResult> shard_results(shards.size());
  std::vector<std::thread> processes;
  for (std::size_t i = 0; i < shards.size(); ++i)
    processes.emplace_back([&, i] {
      shard_results[i] = run_command(bench("run --quiet --db " + shards[i].string() + run +
                                           " --shard " + std::to_string(i) + "/3"));
    });
  for (std::thread& process : processes) process.join();
  std::size_t scored = 0;
  for (const testing::CommandResult& shard : shard_results) {
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
    std::size_t pairs = 0;
    ASSERT_EQ(std::sscanf(shard.out.c_str(), "benchmark sgbm: scored %zu pairs", &pairs), 1)
        << shard.out;
    EXPECT_LT(pairs, 12u) << "one shard scored everything";
    scored += pairs;
  }
  EXPECT_EQ(scored, 12u);  // every pair once
  EXPECT_NE(query_rows(shards[0], "SELECT options_json FROM benchmarks").find("\"shard\":\"0/3\""),
            std::string::npos);

  std::string merge = "merge --db " + db_.string();
  for (const fs::path& shard : shards) merge += " " + shard.string();
  result = run_command(bench(merge));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("merged 12 items of 1 benchmarks from 3 shard catalogs"),
            std::string::npos)
      << result.out;

  // The same items with the same counts, the same pictures kept, named as every catalog names
  // them (dataset, left image, rendition folder).
  const std::string pair =
      "s.left_path, coalesce((SELECT folder FROM renditions r WHERE r.id = i.rendition_id), '')";
  const std::string items =
      "SELECT " + pair +
      ", i.split_label, i.status, i.sample_revision, i.input_hash, "
      "i.ground_truth_pixels, i.predicted_pixels, coalesce(i.problem, ''), c.region, c.scope, "
      "c.valid, c.abs_error_sum, c.over_0_5, c.over_1, c.over_2, c.over_3, c.over_4, c.over_5, "
      "c.d1 FROM benchmark_items i JOIN samples s ON s.id = i.sample_id "
      "LEFT JOIN benchmark_counts c ON c.item_id = i.id ORDER BY 1, 2, c.region, c.scope";
  const std::string one_run = query_rows(single, items);
  EXPECT_GT(std::count(one_run.begin(), one_run.end(), '\n'), 12);  // 12 items, counts each
  EXPECT_EQ(query_rows(db_, items), one_run);
  const std::string panels =
      "SELECT p.split_label, p.rank, " + pair +
      ", p.epe, p.disparity_scale, "
      "hex(p.prediction_png) FROM benchmark_panels p JOIN benchmark_items i ON i.id = p.item_id "
      "JOIN samples s ON s.id = i.sample_id ORDER BY 1, 2";
  EXPECT_FALSE(query_rows(single, panels).empty());
  EXPECT_EQ(query_rows(db_, panels), query_rows(single, panels));
  EXPECT_NE(query_rows(db_, "SELECT peak_memory_bytes FROM benchmarks"), "|\n");

  // The same report, but for what measures the machine.
  for (const auto& [db, out] :
       {std::pair{db_, folder_ / "merged-report"}, std::pair{single, folder_ / "single-report"}}) {
    result =
        run_command(bench("report --db " + db.string() + " --runs sgbm --out " + out.string()));
    ASSERT_EQ(result.exit_code, 0) << result.err;
  }
  for (const char* file : {"results.json", "results.csv"})
    EXPECT_EQ(testing::read_bytes(folder_ / "merged-report" / file),
              testing::read_bytes(folder_ / "single-report" / file))
        << file;
  EXPECT_EQ(table_without_machine_columns(folder_ / "merged-report"),
            table_without_machine_columns(folder_ / "single-report"));
  EXPECT_NE(table_without_machine_columns(folder_ / "merged-report").find("sgbm & "),
            std::string::npos);

  // A share that is not one is a usage error.
  for (const char* shard : {"3/3", "0/0", "1"}) {
    result =
        run_command(bench("run --quiet --db " + shards[0].string() + run + " --shard " + shard));
    EXPECT_EQ(result.exit_code, 2) << shard << "\n" << result.err;
  }
}

TEST_F(RoseBenchRunTest, MissingPredictionsAreRecordedAndExitThree) {
  const fs::path predictions = folder_ / "predictions";
  fs::create_directories(predictions / "training/image_2");
  data::write_disparity(predictions / "training/image_2/000000_10.png", cv::Mat1f(128, 320, 5.0f));
  data::write_disparity(predictions / "training/image_2/000001_10.png", cv::Mat1f(10, 10, 5.0f));
  const auto result = run_command(bench("run --quiet --db " + db_.string() + " --predictor dir:" +
                                        predictions.string() + " --name external"));
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.out.find("scored 1 pairs, 2 failed"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("000002_10.png: no prediction file"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("000001_10.png: the prediction is 10x10"), std::string::npos)
      << result.err;
}

TEST_F(RoseBenchRunTest, UsageErrors) {
  EXPECT_EQ(run_command(bench("run --db " + db_.string() + " --predictor raft --name x")).exit_code,
            2);
  EXPECT_EQ(run_command(bench("run --db " + db_.string() +
                              " --predictor sgbm --name x --param "
                              "speed=fast"))
                .exit_code,
            2);
  EXPECT_EQ(run_command(bench("report --db " + db_.string() + " --runs nope --out " +
                              (folder_ / "r").string()))
                .exit_code,
            2);
  // An unknown suite name lists the suites there are; a suite file that does not exist is named.
  testing::CommandResult result =
      run_command(bench("run --db " + db_.string() + " --predictor sgbm --name x --suite kitti"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("'kitti'"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("kitti2015"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("sample"), std::string::npos) << result.err;
  const fs::path missing = folder_ / "suites" / "mine.yaml";
  result = run_command(
      bench("run --db " + db_.string() + " --predictor sgbm --name x --suite " + missing.string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find(missing.string()), std::string::npos) << result.err;
  EXPECT_EQ(run_command(bench("--version")).exit_code, 0);
}

}  // namespace
}  // namespace rose
