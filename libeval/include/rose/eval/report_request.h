#pragma once

// What `rose-bench report` is asked, declared once as an option table (rose/core/option_table.h):
// the command's flags and docs/benchmark.md's table come from it, and report_options() turns it
// into what write_report takes.

#include <filesystem>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/eval/report.h"

namespace rose::eval {

struct ReportRequest {
  std::string db;
  std::vector<std::string> runs;  // benchmark names, in row order
  std::string out;
  std::vector<std::string> formats = report_formats();
  Aggregation aggregation = Aggregation::kImageMean;
  Region region = Region::kAll;
  std::vector<std::string> published;  // names in manifests/published, or files
  bool no_panels = false;
  bool mixed_protocols = false;

  // The report asked for, its published tables loaded. Throws core::UsageError for a run or a
  // format listed twice, and what loading a published table throws.
  ReportOptions report_options() const;
  // Writes the report: the catalog opened for reading, `out` apart from every dataset it indexes.
  // Returns the files written.
  std::vector<std::filesystem::path> write() const;
};
const core::OptionTable<ReportRequest>& report_request_options();

}  // namespace rose::eval
