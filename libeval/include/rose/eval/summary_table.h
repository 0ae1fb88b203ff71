#pragma once

// The report's main table in a neutral form that the Markdown, LaTeX and HTML writers render:
// one row per run (then the published rows), per column EPE and Bad 3.0, then memory and time.

#include <optional>
#include <string>
#include <vector>

#include "rose/eval/report.h"

namespace rose::eval {

struct SummaryCell {
  std::optional<double> epe;
  std::optional<double> bad3;
  bool seen = false;  // some of its pairs are of frames the network was trained on (marked †)
};

struct SummaryRow {
  std::string name;
  bool published = false;          // a paper's figure, not measured here
  std::vector<SummaryCell> cells;  // one per column
  std::optional<double> memory_gb;
  std::optional<double> time_s;    // median seconds per pair
};

struct SummaryTable {
  std::vector<SuiteColumn> columns;
  std::vector<SummaryRow> rows;
  std::string caption;             // says the aggregation, region and what the extra columns are
  // "Protocol: max disparity 128, 24 iterations, ..." or, for mixed runs, each run's.
  std::string protocol;
};

SummaryTable summary_table(const ReportModel& model);

// What each run is: its predictor and settings, how it was scored and how many pairs it has.
struct RunDescription {
  std::string name;
  std::string predictor;  // the spec as given
  std::string predictor_id;
  std::string predictor_version;
  std::string parameters;  // "iters=12, ..." or "none"
  std::string scoring;     // hole filling and the disparity limit, in words
  std::size_t scored = 0;  // pairs, over every split
  std::size_t failed = 0;
  std::string recorded_at;
};
std::vector<RunDescription> run_descriptions(const ReportModel& model);

// The full table: every metric of every run on every reported split.
struct SplitMetricsRow {
  std::string run;
  std::string split;  // the column's title
  std::size_t pairs = 0;
  std::size_t failed = 0;
  Metrics metrics;
  Metrics est_metrics;   // predicted pixels only
  double density = 0.0;  // percent of ground-truth pixels predicted
};
std::vector<SplitMetricsRow> split_metrics_rows(const ReportModel& model);

// What the full table's columns mean, for every writer.
inline constexpr const char* kMetricLegend =
    "Bad t: percent of pixels with error > t px; D1: error > 3 px and > 5% of the true "
    "disparity; density: percent of ground-truth pixels the prediction covered; est.: only "
    "those pixels.";

// "1.23" with `decimals` places, "-" for none or NaN.
std::string format_number(std::optional<double> value, int decimals);

}  // namespace rose::eval
