#pragma once

// What `rose-bench run` is asked, option by option: the one table (benchmark_request_options())
// its command-line flags and docs/benchmark.md's option table come from. The tool turns a request
// into BenchmarkOptions (benchmark_run.h) with the suite and predictor it names; what a benchmark
// records (benchmark_options_json) is that resolved benchmark, the identity a rerun under the
// same name must match.

#include <optional>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/core/shard.h"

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
};

const core::OptionTable<BenchmarkRequest>& benchmark_request_options();

}  // namespace rose::eval
