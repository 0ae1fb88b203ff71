#pragma once

// A recorded benchmark read back for reporting: per split label, each scored image's counts for one
// region, its coverage and latency, so tables can aggregate either way (metrics.h).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/catalog.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/metrics.h"

namespace rose::eval {

struct ScoredImage {
  std::int64_t sample_id = 0;
  std::int64_t rendition_id = 0;
  ErrorCounts counts;      // the benchmark's primary scope ("filled", or "est" without
                           // interpolation) in the chosen region
  ErrorCounts est_counts;  // predicted pixels only
  Coverage coverage;
  double latency_ms = 0.0;
};

struct SplitResults {
  std::string label;
  std::vector<ScoredImage> images;
  std::size_t failed = 0;

  Metrics metrics(Aggregation aggregation) const;
  Metrics est_metrics(Aggregation aggregation) const;
  double density(Aggregation aggregation) const;
  std::optional<double> median_latency_ms() const;
};

struct RunResults {
  catalog::BenchmarkRecord benchmark;
  bool interpolated = true;
  std::optional<double> max_disparity;
  std::vector<SuiteColumn> suite_columns;  // empty when run without a suite
  // By label, and by key() for the suite's columns that gather their own pairs (by dataset,
  // split and region: "eth3d/clear").
  std::map<std::string, SplitResults> splits;
  // Per label, the pairs of samples the predictor was trained on (scored with --allow-seen).
  std::map<std::string, std::size_t> seen_pairs;

  // The entries of `splits` that hold every scored pair once: each label's, without the suite
  // columns' gatherings by dataset (whose pairs are their label's too).
  std::vector<const SplitResults*> label_splits() const;
  std::optional<double> median_latency_ms() const;  // over every pair
};

// Throws UsageError when no benchmark has that name.
RunResults load_run_results(catalog::Catalog& catalog, const std::string& name,
                            Region region = Region::kAll);

// The columns of a report over several runs: the first run's suite columns that any run has, in
// the suite's order, then every other label with its label as title, in the order of
// `label_order` (column_sources.h: weather, then severity), labels it lacks last.
std::vector<SuiteColumn> report_columns(const std::vector<RunResults>& runs,
                                        const std::vector<std::string>& label_order);

}  // namespace rose::eval
