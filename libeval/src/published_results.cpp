#include "rose/eval/published_results.h"

#include "rose/data/dataset_manifest.h"
#include "rose/core/error.h"
#include "rose/data/yaml_file.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

std::optional<double> optional_number(const YAML::Node& node) {
  if (!node || node.IsNull()) return std::nullopt;
  return node.as<double>();
}

}  // namespace

PublishedTable load_published_table(const fs::path& path) {
  const YAML::Node root = data::load_yaml_map(path, "a table of published results");
  PublishedTable table;
  table.name = path.stem().string();
  try {
    table.source = root["source"] ? root["source"].as<std::string>() : "";
    table.suite = root["suite"] ? root["suite"].as<std::string>() : "";
    if (root["aggregation"]) table.aggregation = root["aggregation"].as<std::string>();
    if (!root["rows"] || !root["rows"].IsSequence())
      throw core::FileError(path, "needs a list 'rows'");
    for (const YAML::Node& node : root["rows"]) {
      PublishedRow row;
      if (!node["method"]) throw core::FileError(path, "a row has no 'method'");
      row.method = node["method"].as<std::string>();
      row.memory_gb = optional_number(node["memory_gb"]);
      row.time_s = optional_number(node["time_s"]);
      if (node["values"])
        for (const auto& split : node["values"])
          for (const auto& metric : split.second)
            if (!metric.second.IsNull())
              row.values[data::yaml_key_text(path, split.first, "values")]
                        [data::yaml_key_text(path, metric.first, "values")] =
                  metric.second.as<double>();
      table.rows.push_back(std::move(row));
    }
  } catch (const YAML::Exception& error) {
    throw core::FileError(path, std::string("malformed published results: ") + error.what());
  }
  return table;
}

fs::path find_published_table(const std::string& name_or_path) {
  return data::find_manifest("published", name_or_path, "published results");
}

}  // namespace rose::eval
