// A report over two benchmark runs: every file, the results rows, and published comparison rows.

#include "rose/eval/report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rose/catalog/dataset_indexer.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/core/error.h"
#include "rose/data/street_scene.h"
#include "rose/catalog/training_log.h"
#include "rose/eval/benchmark_run.h"
#include "rose/catalog/benchmark_store.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/predictor_registry.h"
#include "rose/eval/evaluation_protocol.h"
#include "rose/eval/summary_table.h"
#include "test_support.h"

namespace rose::eval {
namespace {

namespace fs = std::filesystem;
using testing::read_bytes;
using testing::TemporaryFolder;

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    catalog_ = testing::index_street_scene(folder_.path(), 2);
    for (const auto& [name, block_size] : {std::pair<std::string, int>{"sgbm5", 5}, {"sgbm9", 9}}) {
      PredictorOptions predictor_options;
      predictor_options.parameters["block_size"] = std::to_string(block_size);
      auto predictor = make_predictor("sgbm", predictor_options);
      BenchmarkOptions options;
      options.name = name;
      options.predictor_spec = "sgbm";
      options.predictor_parameters_json = nlohmann::json(predictor_options.parameters).dump();
      run_benchmark(*catalog_, *predictor, options);
    }
    testing::write_text(folder_ / "paper.yaml", R"(
source: A paper, Table 1
aggregation: image-mean
rows:
  - method: SGM
    time_s: 79
    values: {clear: {epe: 1.08, bad3: 7.75}}
)");
  }

  TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
};

// SGBM under another name, with the weights hash a network predictor reports.
class PredictorWithWeights final : public Predictor {
 public:
  explicit PredictorWithWeights(std::string weights_hash)
      : sgbm_(make_predictor("sgbm")), weights_hash_(std::move(weights_hash)) {}
  std::string id() const override { return "weighted"; }
  std::string version() const override { return "weights:" + weights_hash_; }
  std::string weights_hash() const override { return weights_hash_; }
  Prediction predict(const PredictionInput& input) override { return sgbm_->predict(input); }

 private:
  std::unique_ptr<Predictor> sgbm_;
  std::string weights_hash_;
};

TEST_F(ReportTest, ARunOfATrainedCheckpointShowsItsTrainingCurves) {
  // The catalog's record of a training whose step-2 checkpoint has the weights "a1b2", and a
  // benchmark of those weights from a file that lies elsewhere (copied, renamed).
  catalog::TrainingLog log(*catalog_);
  const fs::path out = fs::weakly_canonical(folder_ / "runs" / "self");
  const std::int64_t run = log.open_run(out, "sample-self", "self", nlohmann::json::object(), 0);
  log.record_steps(run, {{1, 0.9, 1e-4, 2.0, false, {}}, {2, 0.7, 1e-4, 2.0, false, {}}},
                   {{1, "0f0f"}, {2, "a1b2"}});
  log.record_validation(run, 2, {{"clear", 2, 1.5, 20.0}, {"syn-fog", 2, 2.5, 30.0}});
  for (const auto& [name, weights] : {std::pair<std::string, std::string>{"trained", "a1b2"},
                                      {"other", "ffff"}}) {
    PredictorWithWeights predictor(weights);
    BenchmarkOptions options;
    options.name = name;
    options.predictor_spec = "rose:" + (folder_ / "elsewhere" / (name + ".ckpt")).string();
    run_benchmark(*catalog_, predictor, options);
    ASSERT_EQ(catalog::BenchmarkStore(*catalog_).find(name)->weights_hash, weights);
  }

  ReportOptions report;
  report.runs = {"sgbm5", "trained", "other"};
  report.output_folder = folder_ / "report";
  report.formats = {"html"};
  report.panels = false;
  write_report(*catalog_, report);
  const std::string html = read_bytes(folder_ / "report/report.html");
  EXPECT_NE(html.find("<h2>Training</h2>"), std::string::npos);
  EXPECT_NE(html.find("trained (sample-self, self, checkpoint of step 2): loss"), std::string::npos);
  EXPECT_NE(html.find("trained (sample-self, self, checkpoint of step 2): validation EPE"),
            std::string::npos);
  EXPECT_NE(html.find("syn-fog"), std::string::npos);
  EXPECT_EQ(html.find("other (sample-self"), std::string::npos);  // weights no run wrote
  // A report without such runs has no training section.
  report.runs = {"sgbm5"};
  write_report(*catalog_, report);
  EXPECT_EQ(read_bytes(folder_ / "report/report.html").find("<h2>Training</h2>"), std::string::npos);
}

TEST_F(ReportTest, WritesEveryFormat) {
  ReportOptions options;
  options.runs = {"sgbm5", "sgbm9"};
  options.output_folder = folder_ / "report";
  options.published = {load_published_table(folder_ / "paper.yaml")};
  const auto written = write_report(*catalog_, options);
  EXPECT_EQ(written.size(), 5u);

  const std::string markdown = read_bytes(folder_ / "report/report.md");
  EXPECT_NE(markdown.find("mean of per-image values"), std::string::npos);
  EXPECT_NE(markdown.find("| sgbm9 |"), std::string::npos);
  EXPECT_NE(markdown.find("SGM (published)"), std::string::npos);
  EXPECT_NE(markdown.find("| 1.08 | 7.75 |"), std::string::npos);

  const std::string tex = read_bytes(folder_ / "report/table.tex");
  EXPECT_NE(tex.find("\\toprule"), std::string::npos);
  EXPECT_NE(tex.find("\\bottomrule"), std::string::npos);
  EXPECT_NE(tex.find("SGM (published)"), std::string::npos);

  const std::string csv = read_bytes(folder_ / "report/results.csv");
  EXPECT_EQ(csv.rfind("run,weather,metric,value,aggregation\n", 0), 0u);

  const nlohmann::json rows = nlohmann::json::parse(read_bytes(folder_ / "report/results.json"));
  ASSERT_TRUE(rows.is_array());
  // 2 runs x 1 split x (8 metrics + density) x 2 aggregations.
  EXPECT_EQ(rows.size(), 2u * 9u * 2u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.size(), 5u);
    for (const char* key : {"run", "weather", "metric", "value", "aggregation"})
      EXPECT_TRUE(row.contains(key)) << key;
  }
  const auto& first = rows.front();
  EXPECT_EQ(first["run"], "sgbm5");
  EXPECT_EQ(first["weather"], "clear");
  EXPECT_EQ(first["metric"], "epe");
  EXPECT_EQ(first["aggregation"], "image-mean");

  const std::string html = read_bytes(folder_ / "report/report.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // no external link
}

TEST_F(ReportTest, TablesSayWhichAggregationTheyShow) {
  ReportOptions options;
  options.runs = {"sgbm5"};
  options.aggregation = Aggregation::kPixelWeighted;
  const ReportModel model = build_report_model(*catalog_, options);
  const SummaryTable table = summary_table(model);
  EXPECT_NE(table.caption.find("pixel-weighted"), std::string::npos);
  ASSERT_EQ(table.rows.size(), 1u);
  ASSERT_EQ(table.columns.size(), 1u);
  EXPECT_TRUE(table.rows[0].cells[0].epe.has_value());
  EXPECT_TRUE(table.rows[0].time_s.has_value());
  EXPECT_TRUE(table.rows[0].memory_gb.has_value());
}

// A table holds runs scored alike and says how above it; runs scored otherwise (another cap,
// other iterations) share one only with --mixed-protocols, each with its protocol.
TEST_F(ReportTest, RunsScoredUnderDifferentProtocolsShareATableOnlyWhenAsked) {
  auto predictor = make_predictor("sgbm");
  BenchmarkOptions capped;
  capped.name = "capped";
  capped.predictor_spec = "sgbm";
  capped.scoring.max_disparity = 64;
  run_benchmark(*catalog_, *predictor, capped);
  // Two network runs, recorded with 12 and 24 iterations.
  for (const std::string iterations : {"12", "24"}) {
    BenchmarkOptions network;
    network.name = "net" + iterations;
    network.predictor_spec = "rose:" + (folder_ / "x.ckpt").string();
    network.predictor_parameters_json = nlohmann::json({{"iters", iterations}}).dump();
    run_benchmark(*catalog_, *predictor, network);
  }
  ReportOptions report;
  report.output_folder = folder_ / "protocol";
  report.formats = {"md"};
  report.panels = false;
  const auto markdown = [&] { return read_bytes(folder_ / "protocol" / "report.md"); };

  report.runs = {"sgbm5", "net12"};  // SGBM has no iterations: alike
  write_report(*catalog_, report);
  EXPECT_NE(markdown().find("Protocol: no disparity cap, 12 iterations, padded to a multiple of 32, "
                            "images as indexed."),
            std::string::npos)
      << markdown();
  for (const std::vector<std::string>& runs :
       {std::vector<std::string>{"sgbm5", "capped"}, std::vector<std::string>{"net12", "net24"}}) {
    report.runs = runs;
    report.mixed_protocols = false;
    try {
      write_report(*catalog_, report);
      ADD_FAILURE() << runs[0] << " and " << runs[1] << " were put in one table";
    } catch (const core::UsageError& error) {
      EXPECT_NE(std::string(error.what()).find("different protocols"), std::string::npos);
      EXPECT_NE(std::string(error.what()).find("--mixed-protocols"), std::string::npos);
    }
    report.mixed_protocols = true;
    write_report(*catalog_, report);
    EXPECT_NE(markdown().find("Protocols differ between the runs (--mixed-protocols): " + runs[0]),
              std::string::npos)
        << markdown();
  }
  EXPECT_NE(markdown().find("net24: no disparity cap, 24 iterations"), std::string::npos);
}

TEST(BenchmarkSuiteProtocol, ThePaperSuitesCarryTheirProtocolToNetworkPredictors) {
  const BenchmarkSuite suite = load_benchmark_suite(find_benchmark_suite("drivingstereo"));
  EXPECT_EQ(suite.max_disparity, 128.0);
  EXPECT_EQ(suite.iterations, 24);
  EXPECT_EQ(suite.padding, 64);
  EvaluationProtocol protocol;
  protocol.iterations = suite.iterations;
  protocol.padding = suite.padding;
  std::map<std::string, std::string> parameters = {{"iters", "12"}};
  apply_protocol(protocol, "rose:x.ckpt", parameters);
  EXPECT_EQ(parameters, (std::map<std::string, std::string>{{"iters", "12"}, {"pad", "64"}}));
  std::map<std::string, std::string> sgbm;
  apply_protocol(protocol, "sgbm", sgbm);
  EXPECT_TRUE(sgbm.empty());
}

TEST_F(ReportTest, UnknownRunsAndFormatsAreUsageErrors) {
  ReportOptions options;
  options.output_folder = folder_ / "r";
  options.runs = {"nope"};
  EXPECT_THROW(write_report(*catalog_, options), core::UsageError);
  options.runs = {"sgbm5"};
  options.formats = {"pdf"};
  EXPECT_THROW(write_report(*catalog_, options), core::UsageError);
}

}  // namespace
}  // namespace rose::eval
