#include "recorded_options.h"

#include <algorithm>

#include "rose/core/json_text.h"

namespace rose::eval::recorded {

using nlohmann::json;

namespace {

constexpr const char* kMaxDisparity = "max_disp";
constexpr const char* kInterpolate = "interpolate";
constexpr const char* kPredictorParameters = "predictor_parameters";
constexpr const char* kDataset = "dataset";
constexpr const char* kSplits = "splits";
constexpr const char* kLabels = "labels";
constexpr const char* kLabelSources = "label_sources";
constexpr const char* kJobs = "jobs";
constexpr const char* kAllowSeen = "allow_seen";
constexpr const char* kShard = "shard";
constexpr const char* kSuite = "suite";
constexpr const char* kSeenPairs = "seen_pairs";
constexpr const char* kHardware = "hardware";

// Of a suite's record.
constexpr const char* kName = "name";
constexpr const char* kColumns = "columns";
constexpr const char* kResolution = "resolution";

// The record's keys that shards of one run may differ in.
constexpr const char* kShareKeys[] = {kShard, kJobs, kHardware};

json optional(const std::optional<std::string>& value) { return value ? json(*value) : json(); }

const json* suite_of(const json& record) {
  if (!record.is_object() || !record.contains(kSuite) || !record[kSuite].is_object())
    return nullptr;
  return &record[kSuite];
}

}  // namespace

json options_of(const BenchmarkOptions& options) {
  json record = json::object();
  record[kMaxDisparity] =
      options.scoring.max_disparity ? json(*options.scoring.max_disparity) : json();
  record[kInterpolate] = options.scoring.interpolate;
  record[kPredictorParameters] = json::parse(options.predictor_parameters_json);
  record[kDataset] = optional(options.selection.dataset);
  record[kSplits] = options.selection.splits;
  record[kLabels] = options.selection.labels;
  for (const LabelSource& source : options.selection.label_sources) {
    json recorded = {{"label", source.label}, {kSplits, source.splits}};
    if (source.dataset) recorded[kDataset] = *source.dataset;
    record[kLabelSources].push_back(recorded);
  }
  record[kJobs] = options.jobs;
  if (options.allow_seen) record[kAllowSeen] = true;
  if (options.shard.count > 1) record[kShard] = options.shard.text();
  if (options.suite) {
    json columns = json::array();
    for (const SuiteColumn& column : options.suite->columns)
      columns.push_back(column_record(column));
    record[kSuite] = {{kName, options.suite->name},
                      {kSplits, options.suite->splits},
                      {kColumns, columns},
                      {kResolution, options.suite->resolution}};
  }
  return record;
}

void add_seen_pairs(json& record, const std::map<std::string, std::size_t>& per_label) {
  if (!per_label.empty()) record[kSeenPairs] = per_label;
}

void add_hardware(json& record, const json& machine) { record[kHardware] = machine; }

json parse(const std::string& options_json) {
  json record = core::parse_json_or_discarded(options_json);
  return record.is_object() ? record : json::object();
}

json hardware(const json& record) {
  return record.is_object() ? record.value(kHardware, json()) : json();
}

json predictor_parameters(const json& record) {
  const json parameters =
      record.is_object() ? record.value(kPredictorParameters, json::object()) : json::object();
  return parameters.is_object() ? parameters : json::object();
}

std::vector<SuiteColumn> suite_columns(const json& record) {
  std::vector<SuiteColumn> columns;
  if (const json* suite = suite_of(record); suite && suite->contains(kColumns))
    for (const json& column : (*suite)[kColumns]) columns.push_back(column_from_record(column));
  return columns;
}

std::string suite_resolution(const json& record) {
  const json* suite = suite_of(record);
  if (!suite) return "";
  const json resolution = suite->value(kResolution, json());
  return resolution.is_string() ? resolution.get<std::string>() : "";
}

std::map<std::string, std::size_t> seen_pairs(const json& record) {
  std::map<std::string, std::size_t> pairs;
  const json seen = record.is_object() ? record.value(kSeenPairs, json()) : json();
  if (seen.is_object())
    for (const auto& [label, count] : seen.items())
      if (count.is_number_unsigned()) pairs[label] = count.get<std::size_t>();
  return pairs;
}

bool ran_as_shard(const json& record) { return record.is_object() && record.contains(kShard); }

json shared_by_shards(const std::string& options_json) {
  json record = core::parse_json_or_discarded(options_json);
  if (!record.is_object()) return json::object({{"(unparsable options)", options_json}});
  for (const char* key : kShareKeys) record.erase(key);
  return record;
}

std::string merged(const std::vector<std::string>& shard_records) {
  const std::string& first = shard_records.front();
  json record = core::parse_json_or_discarded(first);
  if (!record.is_object()) return first;
  record.erase(kShard);
  json machines = json::array();
  for (const std::string& text : shard_records) {
    const json machine = hardware(parse(text));
    if (machine.is_null()) continue;
    if (std::find(machines.begin(), machines.end(), machine) == machines.end())
      machines.push_back(machine);
  }
  if (machines.size() == 1) record[kHardware] = machines.front();
  if (machines.size() > 1) record[kHardware] = machines;
  return record.dump();
}

}  // namespace rose::eval::recorded
