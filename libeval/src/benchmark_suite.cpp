#include "rose/eval/benchmark_suite.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "rose/core/error.h"
#include "rose/core/text_list.h"
#include "rose/data/dataset_manifest.h"
#include "rose/data/dataset_registry.h"
#include "rose/data/yaml_file.h"
#include "rose/eval/metrics.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_list(const fs::path& path, const YAML::Node& node,
                                    const std::string& where) {
  std::vector<std::string> splits;
  if (node.IsScalar())
    splits.push_back(node.as<std::string>());
  else if (node.IsSequence() && node.size() > 0)
    for (const YAML::Node& split : node) splits.push_back(split.as<std::string>());
  else
    throw core::FileError(path, where + ": a split name or a non-empty list of them");
  return splits;
}

// "bad-1.0" for the threshold of metric "bad1": how suites spell the paper's "Bad 1.0".
std::string threshold_spelling(double threshold) {
  char text[32];
  std::snprintf(text, sizeof text, "bad-%.1f", threshold);
  return text;
}

// The metric a column names, as metrics.h names it ("bad1"), from either spelling.
std::string column_metric(const fs::path& path, const std::string& where, const std::string& text) {
  if (text == "epe" || text == "d1") return text;
  std::vector<std::string> spellings = {"epe", "d1"};
  for (std::size_t i = 0; i < kErrorThresholds.size(); ++i) {
    const std::string name = error_metric_names()[i + 1];
    if (text == name || text == threshold_spelling(kErrorThresholds[i])) return name;
    spellings.push_back(threshold_spelling(kErrorThresholds[i]));
  }
  throw core::FileError(path,
                        where + ": metric '" + text + "' is not one of " + core::joined(spellings));
}

Region column_region(const fs::path& path, const std::string& where, const std::string& text) {
  if (const std::optional<Region> region = region_from_name(text)) return *region;
  std::vector<std::string> names;
  for (int r = 0; r < kRegionCount; ++r) names.push_back(region_name(static_cast<Region>(r)));
  throw core::FileError(path,
                        where + ": region '" + text + "' is not one of " + core::joined(names));
}

std::string column_dataset(const fs::path& path, const std::string& where, const std::string& text,
                           const std::optional<std::string>& suite_dataset) {
  const std::vector<std::string> known = data::dataset_adapter_names();
  if (std::find(known.begin(), known.end(), text) == known.end())
    throw core::FileError(path,
                          where + ": dataset '" + text + "' is not one of " + core::joined(known));
  if (suite_dataset && *suite_dataset != text)
    throw core::FileError(path, where + ": takes dataset '" + text +
                                    "' but the suite scores only '" + *suite_dataset +
                                    "'; leave the suite's 'dataset' out to score several");
  return text;
}

SuiteColumn read_column(const fs::path& path, const YAML::Node& node, const BenchmarkSuite& suite) {
  SuiteColumn column;
  if (node.IsScalar()) {
    column.label = column.title = node.as<std::string>();
    return column;
  }
  if (!node.IsMap() || !node["label"]) throw core::FileError(path, "a column has no 'label'");
  column.label = node["label"].as<std::string>();
  column.title = node["title"] ? node["title"].as<std::string>() : column.label;
  const std::string where = "column " + column.title;
  for (const auto& entry : node) {
    const std::string key = data::yaml_key_text(path, entry.first, where);
    const YAML::Node& value = entry.second;
    if (key == "label" || key == "title") continue;
    if (key == "splits")
      column.splits = split_list(path, value, where + " splits");
    else if (key == "dataset")
      column.dataset = column_dataset(path, where, value.as<std::string>(), suite.dataset);
    else if (key == "metric")
      column.metric = column_metric(path, where, value.as<std::string>());
    else if (key == "region")
      column.region = column_region(path, where, value.as<std::string>());
    else if (key == "resolution")
      column.resolution = value.as<std::string>();
    else
      throw core::FileError(path,
                            where + ": unknown key '" + key +
                                "' (label, title, splits, dataset, metric, region, resolution)");
  }
  for (const std::string& split : column.splits)
    if (!suite.splits.empty() &&
        std::find(suite.splits.begin(), suite.splits.end(), split) == suite.splits.end())
      throw core::FileError(path, "column " + column.label + " draws from split '" + split +
                                      "', which the suite does not list in 'splits'");
  return column;
}

}  // namespace

std::string SuiteColumn::key() const { return dataset ? *dataset + "/" + label : label; }

nlohmann::json column_record(const SuiteColumn& column) {
  nlohmann::json record = {
      {"label", column.label}, {"title", column.title}, {"splits", column.splits}};
  if (column.dataset) record["dataset"] = *column.dataset;
  if (column.metric) record["metric"] = *column.metric;
  if (column.region) record["region"] = region_name(*column.region);
  if (!column.resolution.empty()) record["resolution"] = column.resolution;
  return record;
}

SuiteColumn column_from_record(const nlohmann::json& record) {
  SuiteColumn column;
  column.label = record.at("label").get<std::string>();
  column.title = record.at("title").get<std::string>();
  column.splits = record.value("splits", std::vector<std::string>{});
  if (record.contains("dataset")) column.dataset = record["dataset"].get<std::string>();
  if (record.contains("metric")) column.metric = record["metric"].get<std::string>();
  if (record.contains("region"))
    column.region = region_from_name(record["region"].get<std::string>());
  column.resolution = record.value("resolution", std::string());
  return column;
}

BenchmarkSuite load_benchmark_suite(const fs::path& path) {
  const YAML::Node root = data::load_yaml_map(path, "a benchmark suite");
  BenchmarkSuite suite;
  try {
    suite.name = root["name"] ? root["name"].as<std::string>() : path.stem().string();
    if (root["description"]) suite.description = root["description"].as<std::string>();
    if (root["dataset"]) suite.dataset = root["dataset"].as<std::string>();
    if (root["split"] && root["splits"])
      throw core::FileError(path, "give 'splits' or 'split', not both");
    if (root["split"]) suite.splits = split_list(path, root["split"], "split");
    if (root["splits"]) suite.splits = split_list(path, root["splits"], "splits");
    if (root["max_disp"]) suite.max_disparity = root["max_disp"].as<double>();
    if (const YAML::Node protocol = root["protocol"]) {
      if (!protocol.IsMap())
        throw core::FileError(path, "protocol: a map of iterations, padding, resolution");
      for (const auto& entry : protocol) {
        const std::string key = entry.first.as<std::string>();
        if (key == "iterations")
          suite.iterations = entry.second.as<int>();
        else if (key == "padding")
          suite.padding = entry.second.as<int>();
        else if (key == "resolution")
          suite.resolution = entry.second.as<std::string>();
        else
          throw core::FileError(
              path, "protocol: unknown key '" + key + "' (iterations, padding, resolution)");
      }
      if ((suite.iterations && (*suite.iterations < 1 || *suite.iterations > 1000)) ||
          (suite.padding && (*suite.padding < 32 || *suite.padding % 32 != 0)))
        throw core::FileError(path, "protocol: iterations 1 to 1000, padding a multiple of 32");
    }
    if (!root["columns"] || !root["columns"].IsSequence() || root["columns"].size() == 0)
      throw core::FileError(path, "needs a non-empty list 'columns' of {label, title}");
    std::set<std::string> keys;
    for (const YAML::Node& node : root["columns"]) {
      SuiteColumn column = read_column(path, node, suite);
      if (!keys.insert(column.key()).second)
        throw core::FileError(
            path, "two columns take the " + column.label + " pairs of " +
                      (column.dataset ? "dataset " + *column.dataset : std::string("the suite")) +
                      "; give each its own label or 'dataset'");
      suite.columns.push_back(std::move(column));
    }
  } catch (const YAML::Exception& error) {
    throw core::FileError(path, std::string("malformed benchmark suite: ") + error.what());
  }
  return suite;
}

fs::path find_benchmark_suite(const std::string& name_or_path) {
  return data::find_manifest("bench", name_or_path, "benchmark suite");
}

}  // namespace rose::eval
