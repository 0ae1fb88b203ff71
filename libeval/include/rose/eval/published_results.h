#pragma once

// Figures from papers, for comparison rows in reports (manifests/published/<name>.yaml):
//
//   source: RoSe (TPAMI), Table 4, DrivingStereo validation weather set
//   hardware: NVIDIA A100        # optional: what its times and memory were measured on
//   suite: drivingstereo         # the suite whose column labels (and titles) the values use
//   aggregation: image-mean      # how the paper aggregated
//   protocol: {max_disp: 128, iterations: 24, padding: 64, resolution: half-size images}
//   sources:                     # optional: how the pairs of each label were made there
//     sunny: {translator: real weather}
//     syn-night: {translator: learned (CycleGAN-Turbo), depth_source: none}
//   rows:
//     - method: SGM
//       memory_gb: null
//       time_s: 79
//       values: {clear: {epe: 1.08, bad3: 7.75}, foggy: {epe: 1.89, bad3: 12.7}}
//
// Reports give these rows a table of their own, headed by the source, its hardware, protocol and
// sources: they were not measured by this toolkit, and never share a column with a measured run.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rose/eval/benchmark_suite.h"
#include "rose/eval/column_sources.h"
#include "rose/eval/evaluation_protocol.h"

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
  std::string hardware;  // "" where the file does not say
  std::string suite;
  std::string aggregation = "image-mean";
  std::optional<EvaluationProtocol> protocol;   // none where the file does not say
  std::map<std::string, ColumnSource> sources;  // by label, where the file says
  // Its table's columns: the suite's that it has values of, in the suite's order and with its
  // titles, then its other labels in the order the file first gives them.
  std::vector<SuiteColumn> columns;
  std::vector<PublishedRow> rows;
};

// Throws FileError naming the file for anything malformed, and for a suite that cannot be read.
PublishedTable load_published_table(const std::filesystem::path& path);

// By name from manifests/published/, or a path to a file.
std::filesystem::path find_published_table(const std::string& name_or_path);

}  // namespace rose::eval
