#pragma once

// What `rose-bench run` is asked, option by option: the one table (benchmark_request_options())
// its command-line flags and docs/benchmark.md's option table come from. A request turns into
// BenchmarkOptions (benchmark_run.h), the suite it names loaded, and into the predictor's
// options; what a benchmark records (benchmark_options_json) is that resolved benchmark, the
// identity a rerun under the same name must match.

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/core/shard.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/predictor.h"

namespace rose::eval {

struct BenchmarkRequest {
  std::string db;
  std::string predictor;
  std::string name;
  std::string suite;
  std::string split;
  std::string dataset;
  std::vector<std::string> weather;  // split labels; empty: all
  double max_disp = 0.0;             // 0: the suite's, else none
  bool no_interpolate = false;
  std::vector<std::string> params;  // predictor parameters, key=value
  double timeout = 600.0;
  std::string device = "auto";
  int jobs = 0;
  bool force = false;
  bool allow_seen = false;
  std::optional<core::Shard> shard;
  bool quiet = false;

  // The benchmark asked for: the suite loaded and its selection made, the split labels each
  // listed once (a UsageError otherwise), the scoring, and how the run goes, its progress going
  // to `progress` unless quiet. predictor_parameters_json is the predictor's parameters as
  // predictor_options() resolves them.
  BenchmarkOptions benchmark_options(std::ostream* progress) const;
  // How the predictor is made for `benchmark`: the parameters (a text that is not key=value is a
  // UsageError) with the suite's protocol applied to a network's, the scoring's disparity limit
  // as its search range hint, the device and the forward's limit.
  PredictorOptions predictor_options(const BenchmarkOptions& benchmark) const;
};

const core::OptionTable<BenchmarkRequest>& benchmark_request_options();

// What a run of `benchmark` records as its summary: the benchmark's name and the report's counts.
nlohmann::json run_summary(const std::string& benchmark, const BenchmarkReport& report);

}  // namespace rose::eval
