#include "rose/eval/summary_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "machine_description.h"
#include "readable_settings.h"
#include "recorded_options.h"
#include "rose/core/json_text.h"

namespace rose::eval {

namespace {

std::optional<double> finite(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

// What the runs were measured on: the one machine, or each run's where they differ.
std::string measured_hardware(const std::vector<RunResults>& runs) {
  std::vector<std::string> machines;
  for (const RunResults& run : runs) {
    machines.push_back(
        machine_text(recorded::hardware(recorded::parse(run.benchmark.options_json))));
  }
  bool alike = true;
  for (const std::string& machine : machines) alike = alike && machine == machines.front();
  if (alike && !machines.empty()) return "Hardware: " + machines.front() + ".";
  std::string text = "Hardware differs between the runs:";
  for (std::size_t i = 0; i < runs.size(); ++i)
    text += " " + runs[i].benchmark.name + ": " + machines[i] + (i + 1 < runs.size() ? ";" : ".");
  return text;
}

// " Middlebury: half resolution (MiddEval3 trainingH)." for the columns with a resolution of
// their own, printed after the protocol.
std::string column_resolutions(const std::vector<SuiteColumn>& columns) {
  std::string text;
  for (const SuiteColumn& column : columns)
    if (!column.resolution.empty()) text += " " + column.title + ": " + column.resolution + ".";
  return text;
}

}  // namespace

std::string error_metric(const SuiteColumn& column) { return column.metric.value_or("bad3"); }

std::string error_heading(const SuiteColumn& column) {
  const std::string metric = error_metric(column);
  std::string heading = metric == "epe" ? "EPE" : metric == "d1" ? "D1" : "";
  for (std::size_t i = 0; heading.empty() && i < kErrorThresholds.size(); ++i)
    if (metric == error_metric_names()[i + 1])
      heading = "Bad " + format_number(kErrorThresholds[i], 1);
  if (column.region) heading += std::string(" (") + region_name(*column.region) + ")";
  return heading;
}

std::string metrics_phrase(const std::vector<SuiteColumn>& columns) {
  const bool own = std::any_of(columns.begin(), columns.end(), [](const SuiteColumn& column) {
    return column.metric || column.region;
  });
  return own ? "EPE in pixels and, second in each column, the metric its header names (Bad t "
               "and D1 in percent; in the region it names, where it names one)"
             : "EPE in pixels and Bad 3.0 in percent";
}

std::string format_number(std::optional<double> value, int decimals) {
  if (!value || !std::isfinite(*value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *value);
  return text;
}

SummaryTable summary_table(const ReportModel& model) {
  SummaryTable table;
  table.heading = "Measured here";
  table.hardware = measured_hardware(model.runs);
  table.columns = model.columns;
  table.sources = columns_line(model.columns, model.sources);
  bool any_seen = false;
  for (const RunResults& run : model.runs) {
    SummaryRow row;
    row.name = run.benchmark.name;
    for (const SuiteColumn& column : model.columns) {
      SummaryCell cell;
      const auto split = run.splits.find(column.key());
      if (split != run.splits.end() && !split->second.images.empty()) {
        const Metrics metrics = split->second.metrics(model.aggregation);
        cell.epe = finite(metrics.epe);
        cell.error = finite(metrics.value(error_metric(column)));
        cell.seen = run.seen_pairs.count(column.label) > 0;
        any_seen = any_seen || cell.seen;
      }
      row.cells.push_back(cell);
    }
    if (run.benchmark.peak_memory_bytes)
      row.memory_gb = static_cast<double>(*run.benchmark.peak_memory_bytes) / (1 << 30);
    if (const auto latency = run.median_latency_ms()) row.time_s = *latency / 1000.0;
    table.rows.push_back(std::move(row));
  }
  table.caption = metrics_phrase(model.columns) + ", " +
                  (model.aggregation == Aggregation::kImageMean
                       ? "mean of per-image values"
                       : "pixel-weighted (counts summed over images)") +
                  ", region '" + region_name(model.region) +
                  "'. Mem.: peak memory of the run (GB); Time: median seconds per pair.";
  bool alike = true;
  for (const EvaluationProtocol& protocol : model.protocols)
    alike = alike && scored_alike(model.protocols.front(), protocol);
  if (alike && !model.protocols.empty()) {
    // The networks' settings, where any run has them.
    EvaluationProtocol shown = model.protocols.front();
    for (const EvaluationProtocol& protocol : model.protocols) {
      if (!shown.iterations) shown.iterations = protocol.iterations;
      if (!shown.padding) shown.padding = protocol.padding;
    }
    table.protocol = "Protocol: " + shown.describe() + "." + column_resolutions(model.columns);
  } else {
    table.protocol = "Protocols differ between the runs (--mixed-protocols):";
    for (std::size_t i = 0; i < model.protocols.size(); ++i)
      table.protocol += " " + model.runs[i].benchmark.name + ": " + model.protocols[i].describe() +
                        (i + 1 < model.protocols.size() ? ";" : ".");
  }
  if (any_seen)
    table.caption +=
        " † Scored on frames the network was trained on (rose-bench run "
        "--allow-seen): not a measure of how it does on frames it never saw.";
  return table;
}

std::vector<SummaryTable> summary_tables(const ReportModel& model) {
  std::vector<SummaryTable> tables = {summary_table(model)};
  for (SummaryTable& published : published_summary_tables(model))
    tables.push_back(std::move(published));
  return tables;
}

std::vector<RunDescription> run_descriptions(const ReportModel& model) {
  std::vector<RunDescription> descriptions;
  for (const RunResults& run : model.runs) {
    RunDescription description;
    description.name = run.benchmark.name;
    description.predictor = run.benchmark.predictor;
    description.predictor_id = run.benchmark.predictor_id;
    description.predictor_version = readable_version(run.benchmark.predictor_version);
    description.parameters = key_value_text(
        recorded::predictor_parameters(recorded::parse(run.benchmark.options_json)), ", ");
    if (description.parameters.empty()) description.parameters = "none";
    description.scoring =
        std::string(run.interpolated ? "holes filled by the KITTI background interpolation"
                                     : "only predicted pixels scored") +
        ", max disparity " + format_number(run.max_disparity, 0);
    for (const SplitResults* split : run.label_splits()) {
      description.scored += split->images.size();
      description.failed += split->failed;
    }
    description.recorded_at = run.benchmark.created_at;
    descriptions.push_back(std::move(description));
  }
  return descriptions;
}

std::vector<SplitMetricsRow> split_metrics_rows(const ReportModel& model) {
  std::vector<SplitMetricsRow> rows;
  for (const RunResults& run : model.runs) {
    for (const SuiteColumn& column : model.columns) {
      const auto found = run.splits.find(column.key());
      if (found == run.splits.end()) continue;
      const SplitResults& split = found->second;
      // A column scored in its own region says so: the table's heading names the report's.
      const std::string title =
          column.region ? column.title + " (" + region_name(*column.region) + ")" : column.title;
      rows.push_back({run.benchmark.name, title, split.images.size(), split.failed,
                      split.metrics(model.aggregation), split.est_metrics(model.aggregation),
                      split.density(model.aggregation)});
    }
  }
  return rows;
}

}  // namespace rose::eval
