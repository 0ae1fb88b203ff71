#pragma once

// Figures from papers, for comparison rows in reports (manifests/published/<name>.yaml):
//
//   source: RoSe (TPAMI), Table 4, DrivingStereo validation weather set
//   suite: drivingstereo         # the suite whose column labels the values use
//   aggregation: image-mean      # how the paper aggregated
//   rows:
//     - method: SGM
//       memory_gb: null
//       time_s: 79
//       values: {clear: {epe: 1.08, bad3: 7.75}, foggy: {epe: 1.89, bad3: 12.7}}
//
// Reports mark these rows as published figures: they were not measured by this toolkit.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rose::eval {

struct PublishedRow {
  std::string method;
  std::map<std::string, std::map<std::string, double>> values;  // label -> metric -> value
  std::optional<double> memory_gb;
  std::optional<double> time_s;
};

struct PublishedTable {
  std::string name;
  std::string source;
  std::string suite;
  std::string aggregation = "image-mean";
  std::vector<PublishedRow> rows;
};

// Throws FileError naming the file for anything malformed.
PublishedTable load_published_table(const std::filesystem::path& path);

// By name from manifests/published/, or a path to a file.
std::filesystem::path find_published_table(const std::string& name_or_path);

}  // namespace rose::eval
