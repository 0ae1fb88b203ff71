#include "rose/eval/summary_table.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace rose::eval {

namespace {

std::optional<double> finite(double value) {
  return std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
}

}  // namespace

std::string format_number(std::optional<double> value, int decimals) {
  if (!value || !std::isfinite(*value)) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *value);
  return text;
}

SummaryTable summary_table(const ReportModel& model) {
  SummaryTable table;
  table.columns = model.columns;
  bool any_seen = false;
  for (const RunResults& run : model.runs) {
    SummaryRow row;
    row.name = run.benchmark.name;
    for (const SuiteColumn& column : model.columns) {
      SummaryCell cell;
      const auto split = run.splits.find(column.label);
      if (split != run.splits.end() && !split->second.images.empty()) {
        const Metrics metrics = split->second.metrics(model.aggregation);
        cell.epe = finite(metrics.epe);
        cell.bad3 = finite(metrics.bad[3]);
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
  for (const PublishedTable& published : model.published) {
    for (const PublishedRow& source : published.rows) {
      SummaryRow row;
      row.name = source.method + " (published)";
      row.published = true;
      for (const SuiteColumn& column : model.columns) {
        SummaryCell cell;
        const auto split = source.values.find(column.label);
        if (split != source.values.end()) {
          if (split->second.count("epe")) cell.epe = split->second.at("epe");
          if (split->second.count("bad3")) cell.bad3 = split->second.at("bad3");
        }
        row.cells.push_back(cell);
      }
      row.memory_gb = source.memory_gb;
      row.time_s = source.time_s;
      table.rows.push_back(std::move(row));
    }
  }
  table.caption = std::string("EPE in pixels and Bad 3.0 in percent, ") +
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
    table.protocol = "Protocol: " + shown.describe() + ".";
  } else {
    table.protocol = "Protocols differ between the runs (--mixed-protocols):";
    for (std::size_t i = 0; i < model.protocols.size(); ++i)
      table.protocol += " " + model.runs[i].benchmark.name + ": " + model.protocols[i].describe() +
                        (i + 1 < model.protocols.size() ? ";" : ".");
  }
  if (any_seen)
    table.caption += " † Scored on frames the network was trained on (rose-bench run "
                     "--allow-seen): not a measure of how it does on frames it never saw.";
  for (const PublishedTable& published : model.published) {
    table.caption += " Rows marked (published) are figures from " +
                     (published.source.empty() ? published.name : published.source) + " (" +
                     published.aggregation + "), not measured here.";
  }
  return table;
}

std::vector<RunDescription> run_descriptions(const ReportModel& model) {
  std::vector<RunDescription> descriptions;
  for (const RunResults& run : model.runs) {
    RunDescription description;
    description.name = run.benchmark.name;
    description.predictor = run.benchmark.predictor;
    description.predictor_id = run.benchmark.predictor_id;
    description.predictor_version = run.benchmark.predictor_version;
    const nlohmann::json options =
        nlohmann::json::parse(run.benchmark.options_json, nullptr, false);
    if (options.is_object() && options.contains("predictor_parameters"))
      for (const auto& [key, value] : options["predictor_parameters"].items())
        description.parameters += (description.parameters.empty() ? "" : ", ") + key + "=" +
                                  (value.is_string() ? value.get<std::string>() : value.dump());
    if (description.parameters.empty()) description.parameters = "none";
    description.scoring =
        std::string(run.interpolated ? "holes filled by the KITTI background interpolation"
                                     : "only predicted pixels scored") +
        ", max disparity " + format_number(run.max_disparity, 0);
    for (const auto& [label, split] : run.splits) {
      description.scored += split.images.size();
      description.failed += split.failed;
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
      const auto found = run.splits.find(column.label);
      if (found == run.splits.end()) continue;
      const SplitResults& split = found->second;
      rows.push_back({run.benchmark.name, column.title, split.images.size(), split.failed,
                      split.metrics(model.aggregation), split.est_metrics(model.aggregation),
                      split.density(model.aggregation)});
    }
  }
  return rows;
}

}  // namespace rose::eval
