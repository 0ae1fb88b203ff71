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
};

SummaryTable summary_table(const ReportModel& model);

// "1.23" with `decimals` places, "-" for none or NaN.
std::string format_number(std::optional<double> value, int decimals);

}  // namespace rose::eval
