#include "rose/eval/benchmark_request.h"

#include "rose/core/common_options.h"
#include "rose/core/setting_text.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/evaluation_protocol.h"
#include "rose/eval/predictor_rows.h"

namespace rose::eval {

namespace {

using Request = BenchmarkRequest;

}  // namespace

BenchmarkOptions BenchmarkRequest::benchmark_options(std::ostream* progress) const {
  BenchmarkOptions benchmark;
  benchmark.name = name;
  benchmark.predictor_spec = predictor;
  if (!suite.empty()) {
    benchmark.suite = load_benchmark_suite(find_benchmark_suite(suite));
    benchmark.selection = suite_selection(
        *benchmark.suite, split.empty() ? std::nullopt : std::optional<std::string>(split));
    benchmark.scoring.max_disparity = benchmark.suite->max_disparity;
  } else if (!split.empty()) {
    benchmark.selection.splits = {split};
  }
  if (!dataset.empty()) benchmark.selection.dataset = dataset;
  if (!weather.empty()) {
    core::require_distinct(weather, "--weather");
    benchmark.selection.labels = weather;
    benchmark.require_labels = true;
  }
  if (max_disp > 0) benchmark.scoring.max_disparity = max_disp;
  benchmark.scoring.interpolate = !no_interpolate;
  benchmark.jobs = jobs;
  benchmark.force = force;
  benchmark.allow_seen = allow_seen;
  if (shard) benchmark.shard = *shard;
  benchmark.progress = quiet ? nullptr : progress;
  benchmark.predictor_parameters_json =
      nlohmann::json(predictor_options(benchmark).parameters).dump();
  return benchmark;
}

PredictorOptions BenchmarkRequest::predictor_options(const BenchmarkOptions& benchmark) const {
  PredictorOptions options;
  options.parameters = core::parse_assignments(params, "--param");
  if (benchmark.suite) {
    EvaluationProtocol protocol;
    protocol.iterations = benchmark.suite->iterations;
    protocol.padding = benchmark.suite->padding;
    apply_protocol(protocol, predictor, options.parameters);
  }
  options.max_disparity = benchmark.scoring.max_disparity;
  options.device = device;
  options.forward_limit_s = timeout;
  return options;
}

nlohmann::json run_summary(const std::string& benchmark, const BenchmarkReport& report) {
  return {{"benchmark", benchmark},
          {"items", report.items},
          {"done", report.done},
          {"failed", report.failed},
          {"already_done", report.already_done},
          {"without_ground_truth", report.without_ground_truth},
          {"peak_memory_bytes", report.peak_memory_bytes}};
}

const core::OptionTable<BenchmarkRequest>& benchmark_request_options() {
  static const core::OptionTable<Request> table(
      "rose-bench run",
      {
          core::catalog_file_option(&Request::db),
          predictor_spec_option(&Request::predictor),
          core::text_option("name", &Request::name, "Name of this benchmark run").required_option(),
          core::text_option(
              "suite", &Request::suite,
              "A suite from manifests/bench (name or file): dataset, splits, columns"),
          core::text_option("split", &Request::split,
                            "Only samples of this split (with --suite: one of the suite's)"),
          core::text_option("dataset", &Request::dataset, "Only samples of this dataset"),
          core::list_option("weather", &Request::weather,
                            "Comma-separated split labels, e.g. clear,syn-fog (default: all)"),
          core::positive_option("max_disp", &Request::max_disp,
                                "Do not score GT >= this (default: the suite's, else none)")
              .showing_default(""),
          core::switch_option("no_interpolate", &Request::no_interpolate,
                              "Score only predicted pixels (no devkit hole filling)"),
          predictor_parameter_option(&Request::params),
          core::forward_timeout_option(&Request::timeout),
          core::device_option(&Request::device, "neural predictors"),
          core::jobs_option(&Request::jobs),
          core::switch_option("force", &Request::force,
                              "Rescore everything, even under a used name"),
          core::switch_option("allow_seen", &Request::allow_seen,
                              "Score samples the checkpoint was trained on (as clear pairs or "
                              "renditions), which are refused otherwise; the report marks those "
                              "columns"),
          core::shard_option(&Request::shard),
          core::quiet_option(&Request::quiet),
      });
  return table;
}

}  // namespace rose::eval
