#include "rose/eval/benchmark_request.h"

#include "rose/core/common_options.h"
#include "rose/eval/predictor_registry.h"

namespace rose::eval {

namespace {

using Request = BenchmarkRequest;

}  // namespace

const core::OptionTable<BenchmarkRequest>& benchmark_request_options() {
  static const core::OptionTable<Request> table(
      "rose-bench run",
      {
          core::text_option("db", &Request::db, "Catalog file").required_option(),
          core::text_option("predictor", &Request::predictor, predictor_spec_help())
              .required_option(),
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
          core::repeated_option("params", &Request::params,
                                "Predictor parameter key=value (repeatable; see docs/benchmark.md)")
              .named_on_command_line("param"),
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
          core::switch_option("quiet", &Request::quiet, "No progress output"),
      });
  return table;
}

}  // namespace rose::eval
