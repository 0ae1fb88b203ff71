#pragma once

// What a benchmark records of how it was run (catalog::BenchmarkRecord::options_json): the
// resolved options (benchmark_options_json, benchmark_run.h), the pairs it scored that its
// network trained on, the machine, and for a shard its share. The one place that knows the
// record's keys: reports, protocols and merges read it through these functions. Reading is
// lenient, as a report must be with records of older toolkits: a key that is absent or of another
// type reads as not recorded.

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rose/eval/benchmark_run.h"
#include "rose/eval/benchmark_suite.h"

namespace rose::eval::recorded {

nlohmann::json options_of(const BenchmarkOptions& options);
// What the run adds to options_of: its seen pairs per split label (none: nothing to add), and the
// machine its latencies and peak memory were measured on (describe_machine).
void add_seen_pairs(nlohmann::json& record, const std::map<std::string, std::size_t>& per_label);
void add_hardware(nlohmann::json& record, const nlohmann::json& machine);

// The parsed record of `options_json` (an object; empty when it does not read).
nlohmann::json parse(const std::string& options_json);

nlohmann::json hardware(const nlohmann::json& record);              // null: not recorded
nlohmann::json predictor_parameters(const nlohmann::json& record);  // an object
std::vector<SuiteColumn> suite_columns(const nlohmann::json& record);
std::string suite_resolution(const nlohmann::json& record);  // "" without a suite
std::map<std::string, std::size_t> seen_pairs(const nlohmann::json& record);

// Whether the record is of a shard's run (rose-bench run --shard).
bool ran_as_shard(const nlohmann::json& record);
// What shards of one run must agree on: every key but those they may differ in (which share each
// scored, with how many workers, on which machine). Unreadable text is kept as it is, so that it
// agrees with nothing else.
nlohmann::json shared_by_shards(const std::string& options_json);
// The record of a merged benchmark: the first shard's without its share, with the machine of
// every shard (the one they all ran on, or the list of those they ran on).
std::string merged(const std::vector<std::string>& shard_records);

}  // namespace rose::eval::recorded
