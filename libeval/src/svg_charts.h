#pragma once

// Small inline SVG charts for report.html: no script, no external file, readable in any browser.

#include <optional>
#include <string>
#include <vector>

namespace rose::eval {

struct ChartSeries {
  std::string name;
  std::vector<std::optional<double>> values;  // one per group (bars) or per x (lines)
};

// Bars grouped by `groups`, one bar per series in each group, with a legend.
std::string grouped_bar_chart(const std::string& title, const std::string& y_label,
                              const std::vector<std::string>& groups,
                              const std::vector<ChartSeries>& series);

// One polyline per series over the common `xs`. The y axis ends at `y_max` when given (charts
// meant to be compared side by side share one), else just above the largest value.
std::string line_chart(const std::string& title, const std::string& x_label,
                       const std::string& y_label, const std::vector<double>& xs,
                       const std::vector<ChartSeries>& series,
                       std::optional<double> y_max = std::nullopt);

// The largest finite value of any series (0 when none).
double largest_value(const std::vector<ChartSeries>& series);

// Escapes &, <, >, " for HTML and SVG text.
std::string xml_escape(const std::string& text);

}  // namespace rose::eval
