#include "rose/eval/benchmark_suite.h"

#include "rose/data/dataset_manifest.h"
#include "rose/data/error.h"
#include "rose/data/yaml_file.h"

namespace rose::eval {

namespace fs = std::filesystem;

BenchmarkSuite load_benchmark_suite(const fs::path& path) {
  const YAML::Node root = data::load_yaml_file(path);
  BenchmarkSuite suite;
  try {
    suite.name = root["name"] ? root["name"].as<std::string>() : path.stem().string();
    if (root["description"]) suite.description = root["description"].as<std::string>();
    if (root["dataset"]) suite.dataset = root["dataset"].as<std::string>();
    if (root["split"]) suite.split = root["split"].as<std::string>();
    if (root["max_disp"]) suite.max_disparity = root["max_disp"].as<double>();
    if (!root["columns"] || !root["columns"].IsSequence() || root["columns"].size() == 0)
      throw data::FileError(path, "needs a non-empty list 'columns' of {label, title}");
    for (const YAML::Node& column : root["columns"]) {
      SuiteColumn entry;
      if (column.IsScalar()) {
        entry.label = entry.title = column.as<std::string>();
      } else {
        if (!column["label"]) throw data::FileError(path, "a column has no 'label'");
        entry.label = column["label"].as<std::string>();
        entry.title = column["title"] ? column["title"].as<std::string>() : entry.label;
      }
      suite.columns.push_back(std::move(entry));
    }
  } catch (const YAML::Exception& error) {
    throw data::FileError(path, std::string("malformed benchmark suite: ") + error.what());
  }
  return suite;
}

fs::path find_benchmark_suite(const std::string& name_or_path) {
  return data::find_manifest("bench", name_or_path, "benchmark suite");
}

}  // namespace rose::eval
