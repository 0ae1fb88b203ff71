// A report over two benchmark runs: every file, the results rows, and published comparison rows.

#include "rose/eval/report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/dataset_indexer.h"
#include "rose/catalog/rendition_store.h"
#include "rose/catalog/training_log.h"
#include "rose/core/error.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/street_scene.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/evaluation_protocol.h"
#include "rose/eval/predictor_registry.h"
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
hardware: NVIDIA A100
aggregation: image-mean
protocol: {max_disp: 128, iterations: 24, padding: 64, resolution: half-size images}
sources:
  clear: {translator: real weather}
  syn-night: {translator: learned (CycleGAN-Turbo), depth_source: none}
rows:
  - method: SGM
    time_s: 79
    values: {clear: {epe: 1.08, bad3: 7.75}, syn-night: {epe: 1.46, bad3: 11.0}}
)");
  }

  TemporaryFolder folder_;
  std::unique_ptr<catalog::Catalog> catalog_;
};

// SGBM under another name, with the weights hash (and the version) a network predictor reports.
class PredictorWithWeights final : public Predictor {
 public:
  explicit PredictorWithWeights(std::string weights_hash, std::string version = "")
      : sgbm_(make_predictor("sgbm")),
        weights_hash_(std::move(weights_hash)),
        version_(version.empty() ? "weights:" + weights_hash_ : std::move(version)) {}
  std::string id() const override { return "weighted"; }
  std::string version() const override { return version_; }
  std::string weights_hash() const override { return weights_hash_; }
  Prediction predict(const PredictionInput& input) override { return sgbm_->predict(input); }

 private:
  std::unique_ptr<Predictor> sgbm_;
  std::string weights_hash_, version_;
};

// The text of `document` from the line `heading` to the next heading of its level or above ("## "
// or "### "), empty when it has no such line.
std::string markdown_section(const std::string& document, const std::string& heading) {
  const std::size_t start = document.find("\n" + heading + "\n");
  if (start == std::string::npos) return "";
  const std::size_t body = start + heading.size() + 2;
  const std::size_t end = std::min(document.find("\n## ", body), document.find("\n### ", body));
  return document.substr(start + 1, end == std::string::npos ? std::string::npos : end - start);
}

TEST_F(ReportTest, ARunOfATrainedCheckpointShowsItsTrainingCurves) {
  // The catalog's record of a training whose step-2 checkpoint has the weights "a1b2", and a
  // benchmark of those weights from a file that lies elsewhere (copied, renamed).
  catalog::TrainingLog log(*catalog_);
  const fs::path out = fs::weakly_canonical(folder_ / "runs" / "self");
  const std::int64_t run = log.open_run(out, "sample-self", "self", nlohmann::json::object(), 0);
  log.record_steps(run, {{1, 0.9, 1e-4, 2.0, false, {}}, {2, 0.7, 1e-4, 2.0, false, {}}},
                   {{1, "0f0f"}, {2, "a1b2"}});
  log.record_validation(run, 2, {{"clear", 2, 1.5, 20.0}, {"syn-fog", 2, 2.5, 30.0}});
  for (const auto& [name, weights] :
       {std::pair<std::string, std::string>{"trained", "a1b2"}, {"other", "ffff"}}) {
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
  EXPECT_NE(html.find("trained (sample-self, self, checkpoint of step 2): loss"),
            std::string::npos);
  EXPECT_NE(html.find("trained (sample-self, self, checkpoint of step 2): validation EPE"),
            std::string::npos);
  EXPECT_NE(html.find("syn-fog"), std::string::npos);
  EXPECT_EQ(html.find("other (sample-self"), std::string::npos);  // weights no run wrote
  // A report without such runs has no training section.
  report.runs = {"sgbm5"};
  write_report(*catalog_, report);
  EXPECT_EQ(read_bytes(folder_ / "report/report.html").find("<h2>Training</h2>"),
            std::string::npos);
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
  EXPECT_EQ(tex.find("{\""), std::string::npos);  // no JSON anywhere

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

// Measured and published numbers never share a table: each block has its own header, saying
// what it was measured on, under which protocol and what each column's pairs are.
TEST_F(ReportTest, PublishedFiguresHaveABlockOfTheirOwn) {
  ReportOptions options;
  options.runs = {"sgbm5", "sgbm9"};
  options.output_folder = folder_ / "blocks";
  options.panels = false;
  options.published = {load_published_table(folder_ / "paper.yaml")};
  write_report(*catalog_, options);
  const nlohmann::json machine = nlohmann::json::parse(
      catalog::BenchmarkStore(*catalog_).find("sgbm5")->options_json)["hardware"];
  const std::string cpu = machine["cpu"].get<std::string>();
  const std::string threads = std::to_string(machine["threads"].get<int>());

  const std::string markdown = read_bytes(folder_ / "blocks/report.md");
  const std::string measured = markdown_section(markdown, "### Measured here");
  const std::string published =
      markdown_section(markdown, "### Published figures (not measured here): A paper, Table 1");
  ASSERT_FALSE(measured.empty()) << markdown;
  ASSERT_FALSE(published.empty()) << markdown;
  EXPECT_LT(markdown.find(measured), markdown.find(published));
  EXPECT_NE(measured.find("Hardware: CPU " + cpu + " (" + threads + " threads).\n"),
            std::string::npos)
      << measured;
  EXPECT_NE(measured.find("Protocol: no disparity cap, images as indexed. Columns: clear: real "
                          "weather.\n"),
            std::string::npos)
      << measured;
  EXPECT_NE(measured.find("| Run | clear EPE | clear Bad 3.0 | Mem. (GB) | Time (s) |\n"),
            std::string::npos)
      << measured;
  EXPECT_NE(measured.find("| sgbm5 |"), std::string::npos);
  EXPECT_EQ(measured.find("SGM"), std::string::npos) << measured;
  EXPECT_EQ(measured.find("A100"), std::string::npos) << measured;

  EXPECT_NE(published.find("Hardware: NVIDIA A100, as published.\n"), std::string::npos)
      << published;
  EXPECT_NE(published.find("Protocol: max disparity 128, 24 iterations, padded to a multiple of "
                           "64, half-size images. Columns: clear: real weather; syn-night: "
                           "learned (CycleGAN-Turbo), depth none.\n"),
            std::string::npos)
      << published;
  EXPECT_NE(published.find("(aggregation image-mean)"), std::string::npos) << published;
  EXPECT_NE(published.find("| Run | clear EPE | clear Bad 3.0 | syn-night EPE | syn-night Bad "
                           "3.0 | Mem. (GB) | Time (s) |\n"),
            std::string::npos)
      << published;
  EXPECT_NE(published.find("| SGM (published) | 1.08 | 7.75 | 1.46 | 11.00 | - | 79.000 |\n"),
            std::string::npos)
      << published;
  EXPECT_EQ(published.find("sgbm"), std::string::npos) << published;
  EXPECT_EQ(published.find(cpu), std::string::npos) << published;

  // table.tex: one table each, the published one after, its caption saying what it is.
  const std::string tex = read_bytes(folder_ / "blocks/table.tex");
  const std::size_t second = tex.find("\\begin{table*}", tex.find("\\end{table*}"));
  ASSERT_NE(second, std::string::npos) << tex;
  const std::string measured_tex = tex.substr(0, second), published_tex = tex.substr(second);
  EXPECT_NE(measured_tex.find("\\caption{Measured here. Hardware: CPU "), std::string::npos)
      << measured_tex;
  EXPECT_NE(measured_tex.find("    sgbm9 & "), std::string::npos);
  EXPECT_EQ(measured_tex.find("SGM"), std::string::npos) << measured_tex;
  EXPECT_NE(published_tex.find("\\caption{Published figures (not measured here): A paper, Table "
                               "1. Hardware: NVIDIA A100, as published. Protocol: max disparity "
                               "128, 24 iterations"),
            std::string::npos)
      << published_tex;
  EXPECT_NE(published_tex.find("    SGM (published) & 1.08 & 7.75 & 1.46 & 11.00 & - & 79.000"),
            std::string::npos)
      << published_tex;
  EXPECT_EQ(published_tex.find("sgbm"), std::string::npos) << published_tex;

  // report.html: a section each, likewise.
  const std::string html = read_bytes(folder_ / "blocks/report.html");
  const std::size_t first_section = html.find("<section class=\"summary\"><h3>Measured here</h3>");
  const std::size_t published_section = html.find(
      "<section class=\"summary\"><h3>Published figures (not measured here): A paper, Table "
      "1</h3><p class=\"hardware\">Hardware: NVIDIA A100, as published.</p>");
  ASSERT_NE(first_section, std::string::npos) << html.substr(0, 2000);
  ASSERT_NE(published_section, std::string::npos) << html.substr(0, 2000);
  const std::string measured_html = html.substr(first_section, published_section - first_section);
  EXPECT_NE(measured_html.find("<td>sgbm5</td>"), std::string::npos);
  EXPECT_EQ(measured_html.find("SGM"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"published\"><td>SGM (published)</td>", published_section),
            std::string::npos);
}

// What each run was measured on is what its run recorded; runs of other machines, or recorded
// before the machine was, are each named.
TEST_F(ReportTest, TheMeasuredBlockNamesTheMachineEachRunRecorded) {
  catalog::BenchmarkStore store(*catalog_);
  const nlohmann::json machine =
      nlohmann::json::parse(store.find("sgbm5")->options_json)["hardware"];
  EXPECT_FALSE(machine.value("cpu", std::string()).empty()) << machine;
  EXPECT_GT(machine.value("threads", 0), 0) << machine;
  EXPECT_EQ(machine["device"], "cpu");  // SGBM computes on the CPU
  EXPECT_FALSE(machine.contains("gpus"));

  catalog::BenchmarkRecord older = *store.find("sgbm9");
  nlohmann::json options = nlohmann::json::parse(older.options_json);
  options.erase("hardware");
  older.options_json = options.dump();
  store.save(older);
  ReportOptions report;
  report.runs = {"sgbm5", "sgbm9"};
  const SummaryTable table = summary_table(build_report_model(*catalog_, report));
  EXPECT_EQ(table.heading, "Measured here");
  EXPECT_EQ(table.hardware, "Hardware differs between the runs: sgbm5: CPU " +
                                machine["cpu"].get<std::string>() + " (" +
                                std::to_string(machine["threads"].get<int>()) +
                                " threads); sgbm9: not recorded (scored before rose-bench "
                                "recorded its machine).");
}

// Columns outside a suite go by weather, then severity as the renditions record it (whatever the
// preset's default: the label without -s<k>), each network's after its weather's severities; the
// protocol line says each column's translator family and depth source.
TEST_F(ReportTest, ColumnsGoByWeatherThenSeverityWithTheirTranslatorAndDepth) {
  struct Made {
    std::string weather;
    int severity;
    std::string label, translator, depth_source;
  };
  const std::vector<Made> made = {
      {"rig-vshift", 5, "rig-vshift-s5", "rig-vshift", "gt"},
      {"rig-vshift", 3, "rig-vshift", "rig-vshift", "gt"},
      {"rig-vshift", 1, "rig-vshift-s1", "rig-vshift", "gt"},
      {"night", 0, "syn-night-turbo", "torchscript", ""},
      {"night", 3, "syn-night", "night", "sgbm"},
      // A preset whose default severity is 2: syn-haze is severity 2, between -s1 and -s3.
      {"haze", 3, "syn-haze-s3", "haze", "gt"},
      {"haze", 2, "syn-haze", "haze", "gt"},
      {"haze", 1, "syn-haze-s1", "haze", "gt"},
  };
  catalog::RenditionStore renditions(*catalog_);
  for (const catalog::CatalogSample& row : catalog_->samples())
    for (const Made& one : made) {
      // The sample's own images stand in for the rendition's: the report reads only its record.
      catalog::RenditionRecord record;
      record.sample_id = row.sample.id;
      record.weather = one.weather;
      record.severity = one.severity;
      record.sample_revision = row.revision;
      record.sample_fingerprint = row.fingerprint;
      record.translator = one.translator;
      record.depth_source = one.depth_source;
      record.output_root = row.root.string();
      record.folder = one.label;
      record.split_label = one.label;
      record.left_path = row.sample.files.left;
      record.right_path = row.sample.files.right;
      record.left_hash = record.right_hash = "hash-" + one.label;
      renditions.record(record);
    }
  auto predictor = make_predictor("sgbm");
  BenchmarkOptions options;
  options.name = "severities";
  options.predictor_spec = "sgbm";
  run_benchmark(*catalog_, *predictor, options);

  ReportOptions report;
  report.runs = {"severities"};
  report.output_folder = folder_ / "severities";
  report.formats = {"md"};
  const ReportModel model = build_report_model(*catalog_, report);
  std::vector<std::string> labels;
  for (const SuiteColumn& column : model.columns) labels.push_back(column.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"clear", "syn-haze-s1", "syn-haze", "syn-haze-s3",
                                              "syn-night", "syn-night-turbo", "rig-vshift-s1",
                                              "rig-vshift", "rig-vshift-s5"}));
  EXPECT_EQ(model.sources.at("syn-haze").severity, 2);

  write_report(*catalog_, report);
  const std::string markdown = read_bytes(folder_ / "severities/report.md");
  EXPECT_NE(markdown.find("| Run | clear EPE | clear Bad 3.0 | syn-haze-s1 EPE | syn-haze-s1 Bad "
                          "3.0 | syn-haze EPE | syn-haze Bad 3.0 | syn-haze-s3 EPE |"),
            std::string::npos)
      << markdown;
  EXPECT_NE(markdown.find("Columns: clear: real weather; syn-haze-s1: physics, depth gt (ground "
                          "truth); syn-haze: physics, depth gt (ground truth); syn-haze-s3: "
                          "physics, depth gt (ground truth); syn-night: physics, depth sgbm "
                          "(estimated from the clear pair); syn-night-turbo: learned "
                          "(TorchScript), depth none; rig-vshift-s1: physics, "
                          "depth gt (ground truth);"),
            std::string::npos)
      << markdown;
}

// A predictor's settings read as key=value text in the Runs table, never as a JSON blob: SGBM's
// parameters, and a network's configuration with its nested maps as dotted keys.
TEST_F(ReportTest, TheRunsTableShowsSettingsAsKeyValueText) {
  PredictorWithWeights network(
      "ab12",
      "net.pth weights:ab12 iters:32 {\"raft\":{\"hidden_dims\":[128,128],"
      "\"corr_implementation\":\"reg\"},\"variant\":\"paper\"} foundation: initial");
  BenchmarkOptions options;
  options.name = "network";
  options.predictor_spec = "rose:" + (folder_ / "net.pth").string();
  options.predictor_parameters_json = nlohmann::json({{"iters", "32"}, {"pad", "64"}}).dump();
  run_benchmark(*catalog_, network, options);

  ReportOptions report;
  report.runs = {"sgbm5", "network"};
  report.output_folder = folder_ / "settings";
  report.formats = {"md", "html"};
  report.panels = false;
  report.mixed_protocols = true;
  write_report(*catalog_, report);
  const std::string markdown = read_bytes(folder_ / "settings/report.md");
  const std::string runs = markdown_section(markdown, "## Runs");
  EXPECT_NE(runs.find("(sgbm block_size=5 disp12_max_diff=1 mode=3way num_disparities=192 "
                      "opencv="),
            std::string::npos)
      << runs;
  EXPECT_NE(runs.find("parameters block_size=5;"), std::string::npos) << runs;
  EXPECT_NE(runs.find("(weighted net.pth weights:ab12 iters:32 raft.corr_implementation=reg "
                      "raft.hidden_dims=[128,128] variant=paper foundation: initial), "
                      "parameters iters=32, pad=64;"),
            std::string::npos)
      << runs;
  EXPECT_EQ(runs.find('{'), std::string::npos) << runs;
  const std::string html = read_bytes(folder_ / "settings/report.html");
  EXPECT_NE(html.find("<td>weighted net.pth weights:ab12 iters:32 raft.corr_implementation=reg "
                      "raft.hidden_dims=[128,128] variant=paper foundation: initial</td>"),
            std::string::npos);
  EXPECT_EQ(html.find("{&quot;"), std::string::npos);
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
  EXPECT_NE(
      markdown().find("Protocol: no disparity cap, 12 iterations, padded to a multiple of 32, "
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
