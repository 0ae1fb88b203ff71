// report.md and table.tex.

#include <nlohmann/json.hpp>
#include <sstream>

#include "rose/data/version.h"
#include "rose/eval/report_writers.h"
#include "rose/eval/summary_table.h"

namespace rose::eval {

namespace {

std::string latex_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '_':
      case '&':
      case '%':
      case '#':
      case '$':
      case '{':
      case '}':
        escaped += '\\';
        escaped += c;
        break;
      case '~':
        escaped += "\\textasciitilde{}";
        break;
      case '^':
        escaped += "\\textasciicircum{}";
        break;
      case '\\':
        escaped += "\\textbackslash{}";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string markdown_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

// One block of the summary: its heading, hardware, protocol line and caption above its table.
void markdown_summary(std::ostringstream& out, const SummaryTable& table) {
  out << "### " << markdown_escape(table.heading) << "\n\n"
      << markdown_escape(table.hardware) << "\n\n"
      << markdown_escape(table.protocol + " " + table.sources) << "\n\n"
      << table.caption << "\n\n| Run |";
  for (const SuiteColumn& column : table.columns)
    out << " " << markdown_escape(column.title) << " EPE | " << markdown_escape(column.title) << " "
        << error_heading(column) << " |";
  out << " Mem. (GB) | Time (s) |\n|---|";
  for (std::size_t i = 0; i < table.columns.size(); ++i) out << "---:|---:|";
  out << "---:|---:|\n";
  for (const SummaryRow& row : table.rows) {
    out << "| " << markdown_escape(row.name) << " |";
    for (const SummaryCell& cell : row.cells)
      out << " " << format_number(cell.epe, 2) << (cell.seen ? "†" : "") << " | "
          << format_number(cell.error, 2) << " |";
    out << " " << format_number(row.memory_gb, 2) << " | " << format_number(row.time_s, 3)
        << " |\n";
  }
  out << "\n";
}

// One block of the summary as a booktabs table of its own, described by its caption.
void latex_summary(std::ostringstream& out, const SummaryTable& table) {
  out << "\\begin{table*}[t]\n  \\centering\n  \\caption{"
      << latex_escape(table.heading + ". " + table.hardware + " " + table.protocol + " " +
                      table.sources + " " + table.caption)
      << "}\n  \\begin{tabular}{l";
  for (std::size_t i = 0; i < table.columns.size(); ++i) out << "cc";
  out << "cc}\n    \\toprule\n   ";
  for (const SuiteColumn& column : table.columns)
    out << " & \\multicolumn{2}{c}{" << latex_escape(column.title) << "}";
  out << " & Mem. & Time \\\\\n   ";
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    out << " \\cmidrule(lr){" << 2 + 2 * i << "-" << 3 + 2 * i << "}";
  out << "\n    Method";
  for (const SuiteColumn& column : table.columns)
    out << " & EPE & " << latex_escape(error_heading(column));
  out << " & (GB) & (s) \\\\\n    \\midrule\n";
  for (const SummaryRow& row : table.rows) {
    out << "    " << latex_escape(row.name);
    for (const SummaryCell& cell : row.cells)
      out << " & " << format_number(cell.epe, 2) << (cell.seen ? "$^\\dagger$" : "") << " & "
          << format_number(cell.error, 2);
    out << " & " << format_number(row.memory_gb, 2) << " & " << format_number(row.time_s, 3)
        << " \\\\\n";
  }
  out << "    \\bottomrule\n  \\end{tabular}\n\\end{table*}\n";
}

}  // namespace

std::string markdown_report(const ReportModel& model) {
  std::ostringstream out;
  out << "# Benchmark report\n\n"
      << "Catalog `" << model.catalog << "`, written by rose-bench " << rose::version() << " (git "
      << rose::git_revision() << ").\n\n## Summary\n\n";
  for (const SummaryTable& table : summary_tables(model)) markdown_summary(out, table);

  out << "## Runs\n\n";
  for (const RunDescription& run : run_descriptions(model))
    out << "- **" << markdown_escape(run.name) << "**: predictor `" << run.predictor << "` ("
        << run.predictor_id << " " << markdown_escape(run.predictor_version) << "), parameters "
        << markdown_escape(run.parameters) << "; " << run.scoring << "; " << run.scored
        << " pairs scored, " << run.failed << " failed; recorded " << run.recorded_at << ".\n";

  out << "\n## Every metric per split (" << aggregation_name(model.aggregation) << ", region "
      << region_name(model.region) << ")\n\n"
      << "| Run | Split | Pairs | Failed | EPE | Bad 0.5 | Bad 1 | Bad 2 | Bad 3 | Bad 4 | Bad 5 "
         "| D1 | Density | est. EPE | est. Bad 3 |\n"
      << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SplitMetricsRow& row : split_metrics_rows(model)) {
    out << "| " << markdown_escape(row.run) << " | " << markdown_escape(row.split) << " | "
        << row.pairs << " | " << row.failed << " | " << format_number(row.metrics.epe, 3);
    for (const double bad : row.metrics.bad) out << " | " << format_number(bad, 2);
    out << " | " << format_number(row.metrics.d1, 2) << " | " << format_number(row.density, 1)
        << " | " << format_number(row.est_metrics.epe, 3) << " | "
        << format_number(row.est_metrics.bad[3], 2) << " |\n";
  }
  out << "\n" << kMetricLegend << "\n";
  return out.str();
}

std::string latex_table(const ReportModel& model) {
  std::ostringstream out;
  out << "% Written by rose-bench " << rose::version() << " (git " << rose::git_revision()
      << "). Needs \\usepackage{booktabs}.\n";
  for (const SummaryTable& table : summary_tables(model)) latex_summary(out, table);
  return out.str();
}

}  // namespace rose::eval
