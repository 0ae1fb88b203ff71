#include "rose/eval/run_results.h"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "rose/core/error.h"
#include "rose/core/median.h"

namespace rose::eval {

namespace {

template <typename Value, typename Field>
std::vector<Value> collect(const std::vector<ScoredImage>& images, Field field) {
  std::vector<Value> values;
  values.reserve(images.size());
  for (const ScoredImage& image : images) values.push_back(image.*field);
  return values;
}

}  // namespace

Metrics SplitResults::metrics(Aggregation aggregation) const {
  return aggregate(collect<ErrorCounts>(images, &ScoredImage::counts), aggregation);
}

Metrics SplitResults::est_metrics(Aggregation aggregation) const {
  return aggregate(collect<ErrorCounts>(images, &ScoredImage::est_counts), aggregation);
}

double SplitResults::density(Aggregation aggregation) const {
  return aggregate_density(collect<Coverage>(images, &ScoredImage::coverage), aggregation);
}

std::optional<double> SplitResults::median_latency_ms() const {
  return core::median(collect<double>(images, &ScoredImage::latency_ms));
}

std::optional<double> RunResults::median_latency_ms() const {
  std::vector<double> latencies;
  for (const auto& [label, split] : splits)
    for (const ScoredImage& image : split.images) latencies.push_back(image.latency_ms);
  return core::median(std::move(latencies));
}

RunResults load_run_results(catalog::Catalog& catalog, const std::string& name, Region region) {
  catalog::BenchmarkStore store(catalog);
  const std::optional<catalog::BenchmarkRecord> benchmark = store.find(name);
  if (!benchmark) {
    std::string known;
    for (const catalog::BenchmarkRecord& record : store.all())
      known += (known.empty() ? "" : ", ") + record.name;
    throw core::UsageError("no benchmark named '" + name + "' in " + catalog.path().string() +
                           (known.empty() ? " (it has none)" : " (it has: " + known + ")"));
  }
  RunResults results;
  results.benchmark = *benchmark;
  results.interpolated = benchmark->scoring.interpolate;
  results.max_disparity = benchmark->scoring.max_disparity;
  const nlohmann::json options = nlohmann::json::parse(benchmark->options_json);
  if (options.contains("suite"))
    for (const auto& column : options["suite"]["columns"])
      results.suite_columns.push_back({column["label"].get<std::string>(),
                                       column["title"].get<std::string>(),
                                       column.value("splits", std::vector<std::string>{})});

  if (options.contains("seen_pairs"))
    results.seen_pairs = options["seen_pairs"].get<std::map<std::string, std::size_t>>();

  const Scope primary = results.interpolated ? Scope::kFilled : Scope::kEst;
  for (const auto& [key, item] : store.items(benchmark->id, /*with_counts=*/true)) {
    SplitResults& split = results.splits[item.split_label];
    split.label = item.split_label;
    if (item.status != catalog::ItemStatus::kDone) {
      ++split.failed;
      continue;
    }
    const std::optional<ErrorCounts>& counts = item.score.at(primary, region);
    if (!counts) continue;  // this sample's ground truth has no such region
    ScoredImage image;
    image.sample_id = item.sample_id;
    image.rendition_id = item.rendition_id;
    image.counts = *counts;
    image.est_counts = item.score.at(Scope::kEst, region).value_or(ErrorCounts{});
    image.coverage = {item.score.ground_truth_pixels, item.score.predicted_pixels};
    image.latency_ms = item.latency_ms.value_or(0.0);
    split.images.push_back(image);
  }
  return results;
}

std::vector<SuiteColumn> report_columns(const std::vector<RunResults>& runs) {
  std::set<std::string> present;
  for (const RunResults& run : runs)
    for (const auto& [label, split] : run.splits) present.insert(label);
  std::vector<SuiteColumn> columns;
  std::set<std::string> placed;
  if (!runs.empty())
    for (const SuiteColumn& column : runs.front().suite_columns)
      if (present.count(column.label) && placed.insert(column.label).second)
        columns.push_back(column);
  if (present.count("clear") && placed.insert("clear").second) columns.push_back({"clear", "clear", {}});
  for (const std::string& label : present)
    if (placed.insert(label).second) columns.push_back({label, label, {}});
  return columns;
}

}  // namespace rose::eval
