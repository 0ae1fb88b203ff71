#include "rose/eval/benchmark_suite.h"

#include <algorithm>

#include "rose/data/dataset_manifest.h"
#include "rose/core/error.h"
#include "rose/data/yaml_file.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split_list(const fs::path& path, const YAML::Node& node,
                                    const std::string& where) {
  std::vector<std::string> splits;
  if (node.IsScalar()) splits.push_back(node.as<std::string>());
  else if (node.IsSequence() && node.size() > 0)
    for (const YAML::Node& split : node) splits.push_back(split.as<std::string>());
  else throw core::FileError(path, where + ": a split name or a non-empty list of them");
  return splits;
}

}  // namespace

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
      if (!protocol.IsMap()) throw core::FileError(path, "protocol: a map of iterations, padding, resolution");
      for (const auto& entry : protocol) {
        const std::string key = entry.first.as<std::string>();
        if (key == "iterations") suite.iterations = entry.second.as<int>();
        else if (key == "padding") suite.padding = entry.second.as<int>();
        else if (key == "resolution") suite.resolution = entry.second.as<std::string>();
        else throw core::FileError(path, "protocol: unknown key '" + key + "' (iterations, padding, resolution)");
      }
      if ((suite.iterations && (*suite.iterations < 1 || *suite.iterations > 1000)) ||
          (suite.padding && (*suite.padding < 32 || *suite.padding % 32 != 0)))
        throw core::FileError(path, "protocol: iterations 1 to 1000, padding a multiple of 32");
    }
    if (!root["columns"] || !root["columns"].IsSequence() || root["columns"].size() == 0)
      throw core::FileError(path, "needs a non-empty list 'columns' of {label, title}");
    for (const YAML::Node& column : root["columns"]) {
      SuiteColumn entry;
      if (column.IsScalar()) {
        entry.label = entry.title = column.as<std::string>();
      } else {
        if (!column["label"]) throw core::FileError(path, "a column has no 'label'");
        entry.label = column["label"].as<std::string>();
        entry.title = column["title"] ? column["title"].as<std::string>() : entry.label;
        if (column["splits"])
          entry.splits = split_list(path, column["splits"], "column " + entry.label + " splits");
      }
      for (const std::string& split : entry.splits)
        if (!suite.splits.empty() &&
            std::find(suite.splits.begin(), suite.splits.end(), split) == suite.splits.end())
          throw core::FileError(path, "column " + entry.label + " draws from split '" + split +
                                          "', which the suite does not list in 'splits'");
      suite.columns.push_back(std::move(entry));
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
