// report.html: one self-contained page (inline CSS, SVG and PNG data URIs; no network).

#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <map>
#include <sstream>

#include "rose/data/image_io.h"
#include "rose/data/version.h"
#include "rose/eval/disparity_colors.h"
#include "rose/eval/report_writers.h"
#include "rose/eval/summary_table.h"
#include "svg_charts.h"

namespace rose::eval {

namespace {

constexpr const char* kStyle = R"css(
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1400px; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 14px; }
th, td { padding: 4px 10px; text-align: right; border-bottom: 1px solid #ddd; }
th:first-child, td:first-child { text-align: left; }
thead tr:first-child th { border-bottom: 1px solid #888; }
tr.published td { color: #666; font-style: italic; }
.charts { display: flex; flex-wrap: wrap; gap: 12px; }
.panel { margin: 1em 0; }
.panel figure { display: inline-block; margin: 0 6px 6px 0; }
.panel img { display: block; image-rendering: pixelated; }
figcaption { font-size: 12px; color: #555; }
#runs td { text-align: left; max-width: 360px; overflow-wrap: anywhere; }
.legends figure { margin-right: 24px; }
.legends img { width: 240px; height: 10px; }
figcaption.scale { display: flex; justify-content: space-between; width: 240px; }
.note { color: #a33; }
)css";

// After loading, the page says on <body> whether every picture decoded and every chart is present,
// so a headless browser (and the test suite) can check that it rendered.
constexpr const char* kRenderCheck = R"js(
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var decoded = images.every(function (image) { return image.complete && image.naturalWidth > 0; });
  var charts = document.querySelectorAll('svg.chart').length;
  document.body.setAttribute('data-images', String(images.length));
  document.body.setAttribute('data-charts', String(charts));
  document.body.setAttribute('data-rendered', decoded && charts > 0 ? 'ok' : 'broken');
});
)js";

std::string png_data_uri(const std::string& png) {
  return "data:image/png;base64," + OIIO::Strutil::base64_encode(png);
}

// One block of the summary: its heading, hardware and protocol line above its own table.
void summary_html(std::ostringstream& out, const SummaryTable& table) {
  out << "<section class=\"summary\"><h3>" << xml_escape(table.heading)
      << "</h3><p class=\"hardware\">" << xml_escape(table.hardware) << "</p><p class=\"protocol\">"
      << xml_escape(table.protocol + " " + table.sources) << "</p>";
  out << "<table><caption>" << xml_escape(table.caption)
      << "</caption><thead><tr><th rowspan=\"2\">Run</th>";
  for (const SuiteColumn& column : table.columns)
    out << "<th colspan=\"2\">" << xml_escape(column.title) << "</th>";
  out << "<th>Mem.</th><th>Time</th></tr><tr>";
  for (const SuiteColumn& column : table.columns)
    out << "<th>EPE</th><th>" << xml_escape(error_heading(column)) << "</th>";
  out << "<th>(GB)</th><th>(s)</th></tr></thead><tbody>";
  for (const SummaryRow& row : table.rows) {
    out << "<tr" << (row.published ? " class=\"published\"" : "") << "><td>" << xml_escape(row.name)
        << "</td>";
    for (const SummaryCell& cell : row.cells)
      out << "<td>" << format_number(cell.epe, 2) << (cell.seen ? "†" : "") << "</td><td>"
          << format_number(cell.error, 2) << "</td>";
    out << "<td>" << format_number(row.memory_gb, 2) << "</td><td>" << format_number(row.time_s, 3)
        << "</td></tr>";
  }
  out << "</tbody></table></section>";
}

void runs_html(std::ostringstream& out, const ReportModel& model) {
  out << "<h2>Runs</h2><table id=\"runs\"><thead><tr><th>Run</th><th>Predictor</th>"
         "<th>Version</th><th>Parameters</th><th>Scoring</th><th>Pairs</th><th>Failed</th>"
         "<th>Recorded</th></tr></thead><tbody>";
  for (const RunDescription& run : run_descriptions(model))
    out << "<tr><td>" << xml_escape(run.name) << "</td><td><code>" << xml_escape(run.predictor)
        << "</code></td><td>" << xml_escape(run.predictor_id + " " + run.predictor_version)
        << "</td><td>" << xml_escape(run.parameters) << "</td><td>" << xml_escape(run.scoring)
        << "</td><td>" << run.scored << "</td><td>" << run.failed << "</td><td>"
        << xml_escape(run.recorded_at) << "</td></tr>";
  out << "</tbody></table>";
}

void metrics_html(std::ostringstream& out, const ReportModel& model) {
  out << "<h2>Every metric per split</h2><p>" << aggregation_name(model.aggregation) << ", region "
      << region_name(model.region) << ". " << kMetricLegend
      << "</p><table id=\"metrics\"><thead><tr><th>Run</th><th>Split</th><th>Pairs</th>"
         "<th>Failed</th><th>EPE</th>";
  for (const double threshold : kErrorThresholds)
    out << "<th>Bad " << format_number(threshold, threshold < 1 ? 1 : 0) << "</th>";
  out << "<th>D1</th><th>Density</th><th>est. EPE</th><th>est. Bad 3</th></tr></thead><tbody>";
  for (const SplitMetricsRow& row : split_metrics_rows(model)) {
    out << "<tr><td>" << xml_escape(row.run) << "</td><td>" << xml_escape(row.split) << "</td><td>"
        << row.pairs << "</td><td>" << row.failed << "</td><td>"
        << format_number(row.metrics.epe, 3) << "</td>";
    for (const double bad : row.metrics.bad) out << "<td>" << format_number(bad, 2) << "</td>";
    out << "<td>" << format_number(row.metrics.d1, 2) << "</td><td>"
        << format_number(row.density, 1) << "</td><td>" << format_number(row.est_metrics.epe, 3)
        << "</td><td>" << format_number(row.est_metrics.bad[3], 2) << "</td></tr>";
  }
  out << "</tbody></table>";
}

// One series per run: `metric` of each of `labels` (none where the run scored no pair of it).
std::vector<ChartSeries> metric_series(const ReportModel& model,
                                       const std::vector<std::string>& labels,
                                       const std::string& metric) {
  std::vector<ChartSeries> series;
  for (const RunResults& run : model.runs) {
    ChartSeries one{run.benchmark.name, {}};
    for (const std::string& label : labels) {
      const auto split = run.splits.find(label);
      if (split == run.splits.end() || split->second.images.empty())
        one.values.push_back(std::nullopt);
      else
        one.values.push_back(split->second.metrics(model.aggregation).value(metric));
    }
    series.push_back(std::move(one));
  }
  return series;
}

void charts_html(std::ostringstream& out, const ReportModel& model) {
  std::vector<std::string> groups;
  for (const SuiteColumn& column : model.columns) groups.push_back(column.title);
  const auto per_split = [&](const std::string& metric) {
    std::vector<std::string> labels;
    for (const SuiteColumn& column : model.columns) labels.push_back(column.key());
    return metric_series(model, labels, metric);
  };
  out << "<h2>Per split</h2><div class=\"charts\">"
      << grouped_bar_chart("EPE per split", "EPE (px)", groups, per_split("epe"))
      << grouped_bar_chart("Bad 3.0 per split", "pixels with error > 3 px (%)", groups,
                           per_split("bad3"))
      << "</div><h2>Error curves</h2><p>Percent of pixels whose error exceeds t, for each "
         "threshold t of the benchmark, on one y axis for every split.</p><div class=\"charts\">";
  const std::vector<double> thresholds(kErrorThresholds.begin(), kErrorThresholds.end());
  std::vector<std::pair<std::string, std::vector<ChartSeries>>> curves;
  double largest = 0.0;
  for (const SuiteColumn& column : model.columns) {
    std::vector<ChartSeries> series;
    for (const RunResults& run : model.runs) {
      const auto split = run.splits.find(column.key());
      if (split == run.splits.end() || split->second.images.empty()) continue;
      const Metrics metrics = split->second.metrics(model.aggregation);
      ChartSeries one{run.benchmark.name, {}};
      for (const double bad : metrics.bad) one.values.push_back(bad);
      series.push_back(std::move(one));
    }
    if (series.empty()) continue;
    largest = std::max(largest, largest_value(series));
    curves.emplace_back(column.title, std::move(series));
  }
  for (const auto& [title, series] : curves)
    out << line_chart(title, "threshold t (px)", "error > t (%)", thresholds, series, largest);
  out << "</div>";
}

// Per weather and rig corruption scored at two severities or more: EPE, Bad 3.0 and D1 of every
// run against the physical value each severity stands for, one y axis per metric.
void robustness_html(std::ostringstream& out, const ReportModel& model) {
  if (model.robustness.empty()) return;
  out << "<h2>Robustness curves</h2><p>Each metric of each weather and rig corruption scored at "
         "several severities, against the physical value of each severity in the unit of its "
         "preset (the value its renditions were made with).</p><div class=\"charts\">";
  static const std::pair<const char*, const char*> kCurveMetrics[] = {
      {"epe", "EPE (px)"}, {"bad3", "Bad 3.0 (%)"}, {"d1", "D1 (%)"}};
  for (const auto& [metric, y_label] : kCurveMetrics) {
    std::vector<std::pair<const RobustnessFamily*, std::vector<ChartSeries>>> charts;
    double largest = 0.0;
    for (const RobustnessFamily& family : model.robustness) {
      std::vector<std::string> labels;
      for (const RobustnessPoint& point : family.points) labels.push_back(point.label);
      std::vector<ChartSeries> series = metric_series(model, labels, metric);
      largest = std::max(largest, largest_value(series));
      charts.emplace_back(&family, std::move(series));
    }
    for (const auto& [family, series] : charts) {
      std::vector<double> xs;
      for (const RobustnessPoint& point : family->points) xs.push_back(point.value);
      const std::string name = family->weather == family->translator
                                   ? family->weather
                                   : family->weather + " (" + family->translator + ")";
      out << line_chart(name + ": " + y_label, family->axis_label, y_label, xs, series, largest);
    }
  }
  out << "</div>";
}

void training_html(std::ostringstream& out, const ReportModel& model) {
  if (model.training.empty()) return;
  out << "<h2>Training</h2><p>The rose-train runs that made the reported checkpoints: the loss "
         "of every logged step and the validation EPE per weather split.</p><div class=\"charts\">";
  for (const TrainingCurves& curves : model.training) {
    const std::string title = curves.run + " (" + curves.training.name + ", " +
                              curves.training.step_kind + ", checkpoint of step " +
                              std::to_string(curves.checkpoint_step) + ")";
    std::vector<double> steps;
    ChartSeries loss{"loss", {}};
    for (const catalog::LoggedStep& step : curves.steps) {
      steps.push_back(step.step);
      loss.values.push_back(step.loss);
    }
    if (!steps.empty()) out << line_chart(title + ": loss", "step", "loss", steps, {loss});
    std::vector<double> validated;
    std::map<std::string, ChartSeries> per_label;
    for (const auto& [step, scores] : curves.validations)
      for (const catalog::ValidationScore& score : scores)
        per_label[score.label].name = score.label;
    for (const auto& [step, scores] : curves.validations) {
      validated.push_back(step);
      for (auto& [label, one] : per_label) {
        std::optional<double> epe;
        for (const catalog::ValidationScore& score : scores)
          if (score.label == label) epe = score.epe;
        one.values.push_back(epe);
      }
    }
    std::vector<ChartSeries> series;
    for (auto& [label, one] : per_label) series.push_back(std::move(one));
    if (!validated.empty())
      out << line_chart(title + ": validation EPE", "step", "EPE (px)", validated, series);
  }
  out << "</div>";
}

void panels_html(std::ostringstream& out, const ReportModel& model, const PanelSet& panels) {
  out << "<h2>Best and worst pairs</h2><p>Left image, ground truth, prediction and error map "
         "(KITTI colours: blue well below the D1 outlier threshold, white at it, red beyond).</p>";
  for (const std::string& note : panels.notes)
    out << "<p class=\"note\">" << xml_escape(note) << "</p>";
  static const char* const kRoles[] = {"left image", "ground truth", "prediction", "error"};
  const std::string disparity_bar = png_data_uri(data::encode_png(disparity_colour_bar(240, 10)));
  const std::string error_bar = png_data_uri(data::encode_png(error_colour_bar(240, 10)));
  for (const SuiteColumn& column : model.columns) {
    for (const QualitativePanel& panel : panels.panels) {
      if (panel.label != column.label) continue;
      out << "<div class=\"panel\"><h3>" << xml_escape(column.title) << ", "
          << xml_escape(panel.run) << ": " << panel.rank << "</h3><p>" << xml_escape(panel.caption)
          << "</p>";
      for (std::size_t i = 0; i < panel.pngs.size(); ++i)
        out << "<figure><img alt=\"" << kRoles[i % 4] << "\" src=\"" << png_data_uri(panel.pngs[i])
            << "\"><figcaption>" << kRoles[i % 4] << "</figcaption></figure>";
      out << "<div class=\"legends\"><figure><img alt=\"disparity colours\" src=\"" << disparity_bar
          << "\"><figcaption class=\"scale\"><span>0</span><span>disparity (px)"
          << "</span><span>" << format_number(panel.max_disparity, 0)
          << "</span></figcaption></figure><figure><img alt=\"error colours\" src=\"" << error_bar
          << "\"><figcaption class=\"scale\"><span>1/32</span><span>error / D1 threshold (3 px or "
             "5 %)</span><span>32</span></figcaption></figure></div></div>";
    }
  }
}

}  // namespace

std::string html_report(const ReportModel& model, const PanelSet& panels) {
  std::ostringstream out;
  out << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Benchmark "
         "report</title><style>"
      << kStyle << "</style></head><body><h1>Benchmark report</h1><p>Catalog <code>"
      << xml_escape(model.catalog) << "</code>, written by rose-bench " << rose::version()
      << " (git " << rose::git_revision() << ").</p>";
  out << "<h2>Summary</h2>";
  for (const SummaryTable& table : summary_tables(model)) summary_html(out, table);
  runs_html(out, model);
  metrics_html(out, model);
  charts_html(out, model);
  robustness_html(out, model);
  training_html(out, model);
  panels_html(out, model, panels);
  out << "<script>" << kRenderCheck << "</script></body></html>\n";
  return out.str();
}

}  // namespace rose::eval
