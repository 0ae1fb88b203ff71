#include "rose/eval/run_results.h"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "recorded_options.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"
#include "rose/core/median.h"
#include "rose/eval/benchmark_inputs.h"

namespace rose::eval {

namespace {

template <typename Value, typename Field>
std::vector<Value> collect(const std::vector<ScoredImage>& images, Field field) {
  std::vector<Value> values;
  values.reserve(images.size());
  for (const ScoredImage& image : images) values.push_back(image.*field);
  return values;
}

// One recorded pair into `split`: its counts in `region`, or a failure.
void add_item(SplitResults& split, const catalog::BenchmarkItem& item, Scope primary,
              Region region) {
  split.label = item.split_label;
  if (item.status != catalog::ItemStatus::kDone) {
    ++split.failed;
    return;
  }
  const std::optional<ErrorCounts>& counts = item.score.at(primary, region);
  if (!counts) return;  // this sample's ground truth has no such region
  ScoredImage image;
  image.sample_id = item.sample_id;
  image.rendition_id = item.rendition_id;
  image.counts = *counts;
  image.est_counts = item.score.at(Scope::kEst, region).value_or(ErrorCounts{});
  image.coverage = {item.score.ground_truth_pixels, item.score.predicted_pixels};
  image.latency_ms = item.latency_ms.value_or(0.0);
  split.images.push_back(image);
}

// The column of a label no suite column names: titled by its label.
SuiteColumn label_column(const std::string& label) {
  SuiteColumn column;
  column.label = column.title = label;
  return column;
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

std::vector<const SplitResults*> RunResults::label_splits() const {
  std::vector<const SplitResults*> by_label;
  for (const auto& [key, split] : splits)
    if (key == split.label) by_label.push_back(&split);
  return by_label;
}

std::optional<double> RunResults::median_latency_ms() const {
  std::vector<double> latencies;
  for (const SplitResults* split : label_splits())
    for (const ScoredImage& image : split->images) latencies.push_back(image.latency_ms);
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
  const nlohmann::json options =
      core::parse_json(benchmark->options_json, catalog.path(), "benchmark '" + name + "' options");
  results.suite_columns = recorded::suite_columns(options);
  results.seen_pairs = recorded::seen_pairs(options);

  const Scope primary = results.interpolated ? Scope::kFilled : Scope::kEst;
  const auto items = store.items(benchmark->id, /*with_counts=*/true);
  for (const auto& [key, item] : items)
    add_item(results.splits[item.split_label], item, primary, region);

  // The columns of a suite that gather their own pairs: by dataset and split, in their own
  // region, under their key (which replaces the label's pairs where the two are the same).
  std::map<std::int64_t, data::StereoSample> samples;
  for (const SuiteColumn& column : results.suite_columns) {
    if (!column.selects_own_pairs()) continue;
    if (samples.empty())
      for (catalog::CatalogSample& row : catalog.samples())
        samples.emplace(row.sample.id, std::move(row.sample));
    SplitResults split;
    const LabelSource source{column.label, column.dataset, column.splits};
    for (const auto& [key, item] : items) {
      const auto sample = samples.find(item.sample_id);
      if (sample != samples.end() && source.takes(sample->second, item.split_label))
        add_item(split, item, primary, column.region.value_or(region));
    }
    if (split.label.empty())
      results.splits.erase(column.key());  // no pair of its own
    else
      results.splits[column.key()] = std::move(split);
  }
  return results;
}

std::vector<SuiteColumn> report_columns(const std::vector<RunResults>& runs,
                                        const std::vector<std::string>& label_order) {
  std::set<std::string> present;
  for (const RunResults& run : runs)
    for (const auto& [label, split] : run.splits) present.insert(label);
  std::vector<SuiteColumn> columns;
  std::set<std::string> placed;
  if (!runs.empty()) {
    for (const SuiteColumn& column : runs.front().suite_columns)
      if (present.count(column.key()) && placed.insert(column.key()).second)
        columns.push_back(column);
    // A label whose pairs the suite's columns gather by dataset is no column of its own.
    for (const SuiteColumn& column : runs.front().suite_columns) placed.insert(column.label);
  }
  for (const std::string& label : label_order)
    if (present.count(label) && placed.insert(label).second) columns.push_back(label_column(label));
  for (const std::string& label : present)
    if (placed.insert(label).second) columns.push_back(label_column(label));
  return columns;
}

}  // namespace rose::eval
