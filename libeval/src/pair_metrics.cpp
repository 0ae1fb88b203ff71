#include "rose/eval/pair_metrics.h"

#include <cmath>

#include "rose/eval/metrics.h"

namespace rose::eval {

namespace {

nlohmann::json metrics_json(const ErrorCounts& counts, std::int64_t ground_truth_pixels,
                            std::int64_t predicted_pixels) {
  const Metrics metrics = metrics_of(counts);
  nlohmann::json json;
  const auto number = [](double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
  };
  for (const std::string& name : error_metric_names()) json[name] = number(metrics.value(name));
  json["valid"] = counts.valid;
  json["density"] = number(
      aggregate_density({{ground_truth_pixels, predicted_pixels}}, Aggregation::kPixelWeighted));
  return json;
}

}  // namespace

nlohmann::json region_metrics_json(const SampleScore& score, Scope scope, Region region) {
  const std::optional<ErrorCounts>& counts = score.at(scope, region);
  if (!counts) return nullptr;
  return metrics_json(*counts, score.ground_truth_pixels, score.predicted_pixels);
}

nlohmann::json pair_metrics_json(const SampleScore& score, const ScoringOptions& scoring) {
  const Scope primary = scoring.interpolate ? Scope::kFilled : Scope::kEst;
  nlohmann::json json = region_metrics_json(score, primary, Region::kAll);
  json["est"] = region_metrics_json(score, Scope::kEst, Region::kAll);
  return json;
}

}  // namespace rose::eval
