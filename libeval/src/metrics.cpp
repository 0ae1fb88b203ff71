#include "rose/eval/metrics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rose::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double percent(std::int64_t part, std::int64_t whole) {
  return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : kNaN;
}

}  // namespace

const std::vector<std::string>& error_metric_names() {
  static const std::vector<std::string> names = {"epe",  "bad0.5", "bad1", "bad2",
                                                 "bad3", "bad4",   "bad5", "d1"};
  return names;
}

double Metrics::value(const std::string& name) const {
  if (name == "epe") return epe;
  if (name == "d1") return d1;
  for (std::size_t i = 0; i < bad.size(); ++i)
    if (name == error_metric_names()[i + 1]) return bad[i];
  throw std::out_of_range("unknown metric '" + name + "'");
}

Metrics metrics_of(const ErrorCounts& counts) {
  Metrics metrics;
  metrics.valid = counts.valid;
  metrics.epe = counts.valid > 0 ? counts.abs_error_sum / static_cast<double>(counts.valid) : kNaN;
  for (std::size_t i = 0; i < counts.over.size(); ++i)
    metrics.bad[i] = percent(counts.over[i], counts.valid);
  metrics.d1 = percent(counts.d1, counts.valid);
  return metrics;
}

const char* aggregation_name(Aggregation aggregation) {
  return aggregation == Aggregation::kImageMean ? "image-mean" : "pixel-weighted";
}

std::optional<Aggregation> aggregation_from_name(const std::string& name) {
  if (name == "image-mean") return Aggregation::kImageMean;
  if (name == "pixel-weighted") return Aggregation::kPixelWeighted;
  return std::nullopt;
}

Metrics aggregate(const std::vector<ErrorCounts>& images, Aggregation aggregation) {
  if (aggregation == Aggregation::kPixelWeighted) {
    ErrorCounts total;
    for (const ErrorCounts& image : images) total += image;
    return metrics_of(total);
  }
  Metrics mean;
  std::int64_t count = 0;
  for (const ErrorCounts& image : images) {
    if (image.valid == 0) continue;
    const Metrics one = metrics_of(image);
    mean.epe += one.epe;
    for (std::size_t i = 0; i < mean.bad.size(); ++i) mean.bad[i] += one.bad[i];
    mean.d1 += one.d1;
    mean.valid += one.valid;
    ++count;
  }
  if (count == 0) return metrics_of(ErrorCounts{});
  const double n = static_cast<double>(count);
  mean.epe /= n;
  for (double& bad : mean.bad) bad /= n;
  mean.d1 /= n;
  return mean;
}

double aggregate_density(const std::vector<Coverage>& images, Aggregation aggregation) {
  if (aggregation == Aggregation::kPixelWeighted) {
    Coverage total;
    for (const Coverage& image : images) {
      total.ground_truth_pixels += image.ground_truth_pixels;
      total.predicted_pixels += image.predicted_pixels;
    }
    return percent(total.predicted_pixels, total.ground_truth_pixels);
  }
  double sum = 0.0;
  std::int64_t count = 0;
  for (const Coverage& image : images) {
    if (image.ground_truth_pixels == 0) continue;
    sum += percent(image.predicted_pixels, image.ground_truth_pixels);
    ++count;
  }
  return count > 0 ? sum / static_cast<double>(count) : kNaN;
}

}  // namespace rose::eval
