#pragma once

// What a benchmark scores: a dataset and the splits it draws from and, per column of its table, a
// split label and the splits that column takes its samples from.
//
// Split labels: a sample's own weather label for real data ("clear", "foggy", "rainy", "night",
// DrivingStereo's "sunny" and "cloudy"), and "syn-<weather>" for a rendition at its preset's
// default severity ("syn-<weather>-s<k>" at another severity).
//
// Suites live in manifests/bench/<name>.yaml:
//   name: kitti2015
//   description: KITTI 2015 training set, clear and synthetic adverse weather
//   dataset: kitti2015          # optional
//   splits: [training]          # optional (or split: training): the only splits scored
//   max_disp: 192               # optional
//   protocol:                   # optional: how network predictors run, what the images are
//     iterations: 24
//     padding: 64
//     resolution: half-size images
//   columns:                    # table order; title is what the report prints
//     - {label: clear, title: Clear}
//     - {label: syn-night, title: Night (synthetic), splits: [training]}
// A column's splits (default: the suite's) must be among the suite's: a test table never takes
// a training frame because a catalog also holds training frames under the same label.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rose::eval {

struct SuiteColumn {
  std::string label;
  std::string title;
  std::vector<std::string> splits;  // empty: the suite's
};

struct BenchmarkSuite {
  std::string name;
  std::string description;
  std::optional<std::string> dataset;
  std::vector<std::string> splits;  // empty: every split of the dataset
  std::optional<double> max_disparity;
  // The rest of its protocol (evaluation_protocol.h): network predictors' iterations and padding,
  // given to them unless the command line says otherwise, and the resolution, printed.
  std::optional<int> iterations, padding;
  std::string resolution;
  std::vector<SuiteColumn> columns;
};

// Throws FileError naming the file for anything malformed, and for a column that names a split the
// suite does not list.
BenchmarkSuite load_benchmark_suite(const std::filesystem::path& path);

// A suite by name from manifests/bench/ (the folder beside the dataset manifests), or by path when
// `name_or_path` names a file.
std::filesystem::path find_benchmark_suite(const std::string& name_or_path);

}  // namespace rose::eval
