// results.csv and results.json: one row per run x split x metric x aggregation.

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rose/eval/report_writers.h"

namespace rose::eval {

namespace {

struct ResultRow {
  std::string run;
  std::string weather;  // the column's key: its split label, or "<dataset>/<label>"
  std::string metric;
  double value;
  std::string aggregation;
};

std::vector<ResultRow> result_rows(const ReportModel& model) {
  std::vector<ResultRow> rows;
  for (const RunResults& run : model.runs) {
    for (const SuiteColumn& column : model.columns) {
      const auto found = run.splits.find(column.key());
      if (found == run.splits.end() || found->second.images.empty()) continue;
      for (const Aggregation aggregation : {Aggregation::kImageMean, Aggregation::kPixelWeighted}) {
        const Metrics metrics = found->second.metrics(aggregation);
        const std::string name = aggregation_name(aggregation);
        for (const std::string& metric : error_metric_names())
          rows.push_back({run.benchmark.name, column.key(), metric, metrics.value(metric), name});
        rows.push_back({run.benchmark.name, column.key(), "density",
                        found->second.density(aggregation), name});
      }
    }
  }
  return rows;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::string results_csv(const ReportModel& model) {
  std::ostringstream out;
  out.precision(10);
  out << "run,weather,metric,value,aggregation\n";
  for (const ResultRow& row : result_rows(model)) {
    out << csv_field(row.run) << "," << csv_field(row.weather) << "," << row.metric << ",";
    if (std::isfinite(row.value)) out << row.value;
    out << "," << row.aggregation << "\n";
  }
  return out.str();
}

std::string results_json(const ReportModel& model) {
  nlohmann::json rows = nlohmann::json::array();
  for (const ResultRow& row : result_rows(model))
    rows.push_back(
        {{"run", row.run},
         {"weather", row.weather},
         {"metric", row.metric},
         {"value", std::isfinite(row.value) ? nlohmann::json(row.value) : nlohmann::json()},
         {"aggregation", row.aggregation}});
  return rows.dump(1) + "\n";
}

}  // namespace rose::eval
