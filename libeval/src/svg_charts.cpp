#include "svg_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rose::eval {

namespace {

constexpr const char* kPalette[] = {"#4477aa", "#ee6677", "#228833", "#ccbb44",
                                    "#66ccee", "#aa3377", "#bbbbbb", "#000000"};
constexpr int kWidth = 640;
constexpr int kHeight = 300;
constexpr int kLeft = 56, kRight = 150, kTop = 30, kBottom = 48;
constexpr int kPlotWidth = kWidth - kLeft - kRight;
constexpr int kPlotHeight = kHeight - kTop - kBottom;

const char* color(std::size_t index) {
  return kPalette[index % (sizeof kPalette / sizeof *kPalette)];
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// A round upper bound for the y axis, and its ticks.
double axis_maximum(double largest) {
  if (!(largest > 0)) return 1.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(largest)));
  for (const double step : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (step * magnitude >= largest) return step * magnitude;
  return 10.0 * magnitude;
}

void frame(std::ostringstream& svg, const std::string& title, const std::string& y_label,
           double y_max) {
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" << kWidth
      << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
      << "\" role=\"img\"><title>" << xml_escape(title) << "</title>"
      << "<text x=\"" << kLeft << "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">"
      << xml_escape(title) << "</text>";
  for (int tick = 0; tick <= 4; ++tick) {
    const double value = y_max * tick / 4.0;
    const double y = kTop + kPlotHeight * (1.0 - tick / 4.0);
    svg << "<line x1=\"" << kLeft << "\" x2=\"" << kWidth - kRight << "\" y1=\"" << y << "\" y2=\""
        << y << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 6 << "\" y=\"" << y + 4
        << "\" font-size=\"11\" text-anchor=\"end\">" << number(value) << "</text>";
  }
  svg << "<text transform=\"translate(14," << kTop + kPlotHeight / 2
      << ") rotate(-90)\" font-size=\"11\" text-anchor=\"middle\">" << xml_escape(y_label)
      << "</text>";
}

void legend(std::ostringstream& svg, const std::vector<ChartSeries>& series) {
  for (std::size_t i = 0; i < series.size(); ++i) {
    const int y = kTop + 16 * static_cast<int>(i);
    svg << "<rect x=\"" << kWidth - kRight + 12 << "\" y=\"" << y
        << "\" width=\"10\" height=\"10\" "
        << "fill=\"" << color(i) << "\"/><text x=\"" << kWidth - kRight + 26 << "\" y=\"" << y + 9
        << "\" font-size=\"11\">" << xml_escape(series[i].name) << "</text>";
  }
}

}  // namespace

double largest_value(const std::vector<ChartSeries>& series) {
  double largest = 0.0;
  for (const ChartSeries& one : series)
    for (const auto& value : one.values)
      if (value && std::isfinite(*value)) largest = std::max(largest, *value);
  return largest;
}

std::string xml_escape(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string grouped_bar_chart(const std::string& title, const std::string& y_label,
                              const std::vector<std::string>& groups,
                              const std::vector<ChartSeries>& series) {
  std::ostringstream svg;
  const double y_max = axis_maximum(largest_value(series));
  frame(svg, title, y_label, y_max);
  const double group_width = static_cast<double>(kPlotWidth) /
                             static_cast<double>(std::max<std::size_t>(1, groups.size()));
  const double bar_width =
      0.8 * group_width / static_cast<double>(std::max<std::size_t>(1, series.size()));
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double slot = static_cast<double>(g);
    const double group_left = kLeft + slot * group_width + 0.1 * group_width;
    for (std::size_t s = 0; s < series.size(); ++s) {
      const auto& value = g < series[s].values.size() ? series[s].values[g] : std::nullopt;
      if (!value || !std::isfinite(*value)) continue;
      const double height = kPlotHeight * std::min(1.0, *value / y_max);
      svg << "<rect x=\"" << group_left + static_cast<double>(s) * bar_width << "\" y=\""
          << kTop + kPlotHeight - height << "\" width=\"" << bar_width * 0.92 << "\" height=\""
          << height << "\" fill=\"" << color(s) << "\"><title>"
          << xml_escape(series[s].name + ", " + groups[g] + ": " + number(*value))
          << "</title></rect>";
    }
    svg << "<text x=\"" << kLeft + (slot + 0.5) * group_width << "\" y=\"" << kHeight - kBottom + 16
        << "\" font-size=\"11\" text-anchor=\"middle\">" << xml_escape(groups[g]) << "</text>";
  }
  legend(svg, series);
  svg << "</svg>";
  return svg.str();
}

std::string line_chart(const std::string& title, const std::string& x_label,
                       const std::string& y_label, const std::vector<double>& xs,
                       const std::vector<ChartSeries>& series, std::optional<double> y_limit) {
  std::ostringstream svg;
  const double y_max = axis_maximum(y_limit.value_or(largest_value(series)));
  frame(svg, title, y_label, y_max);
  // From 0 (or the smallest x, when below it) to the largest.
  const double x_min = xs.empty() ? 0.0 : std::min(0.0, *std::min_element(xs.begin(), xs.end()));
  const double x_max = xs.empty() ? 1.0 : *std::max_element(xs.begin(), xs.end());
  const double x_span = x_max > x_min ? x_max - x_min : 1.0;
  const auto x_of = [&](double x) { return kLeft + kPlotWidth * (x - x_min) / x_span; };
  for (const double x : xs)
    svg << "<text x=\"" << x_of(x) << "\" y=\"" << kHeight - kBottom + 16
        << "\" font-size=\"11\" text-anchor=\"middle\">" << x << "</text>";
  svg << "<text x=\"" << kLeft + kPlotWidth / 2 << "\" y=\"" << kHeight - 8
      << "\" font-size=\"11\" text-anchor=\"middle\">" << xml_escape(x_label) << "</text>";
  for (std::size_t s = 0; s < series.size(); ++s) {
    svg << "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" << color(s) << "\" points=\"";
    for (std::size_t i = 0; i < xs.size() && i < series[s].values.size(); ++i) {
      const auto& value = series[s].values[i];
      if (!value || !std::isfinite(*value)) continue;
      svg << x_of(xs[i]) << "," << kTop + kPlotHeight * (1.0 - std::min(1.0, *value / y_max))
          << " ";
    }
    svg << "\"/>";
  }
  legend(svg, series);
  svg << "</svg>";
  return svg.str();
}

}  // namespace rose::eval
