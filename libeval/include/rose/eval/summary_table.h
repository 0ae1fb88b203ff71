#pragma once

// The report's summary tables in a neutral form that the Markdown, LaTeX and HTML writers render:
// one block of the runs measured here (one row per run), then one per table of published figures
// (one row per published method), each with its own columns and header, so that a published
// figure never stands under a measured one's header. Per column EPE and Bad 3.0, then memory and
// time.

#include <optional>
#include <string>
#include <vector>

#include "rose/eval/report.h"

namespace rose::eval {

struct SummaryCell {
  std::optional<double> epe;
  // The column's error metric: Bad 3.0, or the one its suite names (SuiteColumn::metric).
  std::optional<double> error;
  bool seen = false;  // some of its pairs are of frames the network was trained on (marked †)
};

struct SummaryRow {
  std::string name;
  bool published = false;          // a paper's figure, not measured here (a published block's)
  std::vector<SummaryCell> cells;  // one per column
  std::optional<double> memory_gb;
  std::optional<double> time_s;  // median seconds per pair
};

struct SummaryTable {
  // "Measured here", or "Published figures (not measured here): <source>".
  std::string heading;
  // "Hardware: CPU ... (16 threads)." the runs were measured on (each run's where they differ),
  // or the published source's.
  std::string hardware;
  std::vector<SuiteColumn> columns;
  std::vector<SummaryRow> rows;
  std::string caption;  // says the aggregation, region and what the extra columns are
  // "Protocol: max disparity 128, 24 iterations, ..." or, for mixed runs, each run's.
  std::string protocol;
  // "Columns: ..." what each column's pairs are: translator family and depth source
  // (column_sources.h); printed on the protocol's line.
  std::string sources;
};

// The runs measured here.
SummaryTable summary_table(const ReportModel& model);
// One per published table of the model, with its own columns (published_results.h).
std::vector<SummaryTable> published_summary_tables(const ReportModel& model);
// Every block a report prints: the measured one, then the published ones.
std::vector<SummaryTable> summary_tables(const ReportModel& model);

// What each run is: its predictor and settings, how it was scored and how many pairs it has.
struct RunDescription {
  std::string name;
  std::string predictor;  // the spec as given
  std::string predictor_id;
  std::string predictor_version;  // as recorded, its JSON maps as key=value text
  std::string parameters;         // "iters=12, ..." or "none"
  std::string scoring;            // hole filling and the disparity limit, in words
  std::size_t scored = 0;         // pairs, over every split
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

// The name of a column's error metric (metrics.h): "bad3" unless the column names another.
std::string error_metric(const SuiteColumn& column);
// What the writers print above a column's error values: "Bad 3.0", "Bad 1.0 (noc)", "D1".
std::string error_heading(const SuiteColumn& column);
// The start of a caption: "EPE in pixels and Bad 3.0 in percent", or, where columns name their
// own metric or region, that each header says which.
std::string metrics_phrase(const std::vector<SuiteColumn>& columns);

// "1.23" with `decimals` places, "-" for none or NaN.
std::string format_number(std::optional<double> value, int decimals);

}  // namespace rose::eval
