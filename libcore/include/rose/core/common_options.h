#pragma once

// The rows that several option tables share (rose-synth run, rose-bench run, ...): one
// declaration of --db, --jobs, --shard, --device, --timeout, --seed, --quiet, --json and the
// merges' shard catalogs, with one help text and one check each.

#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rose/core/limits.h"
#include "rose/core/option_table.h"
#include "rose/core/shard.h"

namespace rose::core {

// --jobs: worker threads, 0 (every core) to kMaxThreads; not recorded (results do not depend on
// it).
template <typename T>
Option<T> jobs_option(int T::*member) {
  return number_option("jobs", member, 0, kMaxThreads, "Worker threads (0: all cores)")
      .not_recorded();
}

// --shard i/N: set when given, the whole job otherwise; recorded as "i/N", or "" for the whole.
template <typename T>
Option<T> shard_option(std::optional<Shard> T::*member) {
  Option<T> option = make_option<T>(
      "shard",
      "Do the deterministic share i/N of the work (0 <= i < N), on a copy of the catalog of its "
      "own; merge the copies afterwards",
      OptionForm::kValue,
      [member](SettingsReader& from, T& into) {
        const std::string text = from.text("shard", "");
        into.*member = Shard::from_text(text);
        if (!(into.*member)) from.fail("shard", "'" + text + "' is not i/N with 0 <= i < N");
      },
      [member](const T& value) {
        return nlohmann::json(value.*member ? (value.*member)->text() : std::string());
      });
  option.value_name = "i/N";
  return option;
}

// --db FILE: the catalog a command reads or writes (required); where it lies is no part of a
// result, so it is not recorded.
template <typename T>
Option<T> catalog_file_option(std::string T::*member) {
  return text_option("db", member, "Catalog file (SQLite)").not_recorded().required_option();
}

// --device: cpu, cuda or auto (what torchscript::compute_device() takes); `what` says which work
// runs there ("torchscript", "neural predictors").
template <typename T>
Option<T> device_option(std::string T::*member, const std::string& what) {
  return choice_option("device", member, {std::begin(kDeviceRequests), std::end(kDeviceRequests)},
                       "Where " + what + " run: cpu, cuda or auto");
}

// --timeout: the seconds a TorchScript forward may take (a TorchScript file is a program) before
// its item fails and the file is not run again; 0: no limit. Not recorded.
template <typename T>
Option<T> forward_timeout_option(double T::*member) {
  return non_negative_option("timeout", member,
                             "Seconds a TorchScript forward may take before its item fails and "
                             "the file is not run again (a TorchScript file is a program; 0: no "
                             "limit)")
      .not_recorded();
}

// --seed: a whole decimal number from 0 to 2^64 - 1.
template <typename T>
Option<T> seed_option(std::uint64_t T::*member, const std::string& help) {
  return number_option<T, std::uint64_t>("seed", member, 0,
                                         std::numeric_limits<std::uint64_t>::max(), help);
}

// --quiet: no progress output. Recorded or not as the table says (records written before the
// tables kept what they kept).
template <typename T>
Option<T> quiet_option(bool T::*member) {
  return switch_option("quiet", member, "No progress output");
}

// --json: the result as JSON on stdout instead of a table for people; `help` says its shape. Not
// recorded.
template <typename T>
Option<T> json_output_option(bool T::*member, std::string help) {
  return switch_option("json", member, std::move(help)).not_recorded();
}

// The shard catalogs a merge folds in (runs with --shard i/N), given by position: one or more.
template <typename T>
Option<T> shard_catalogs_option(std::vector<std::string> T::*member) {
  return repeated_option("shards", member, "Shard catalogs")
      .given_by_position()
      .required_option()
      .value_shown_as("FILE")
      .not_recorded();
}

}  // namespace rose::core
