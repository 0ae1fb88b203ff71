#pragma once

// What `rose-synth run` is asked, option by option: the one table (synthesis_request_options())
// its command-line flags, its run record and docs/weather.md's option table come from. A request
// turns into the translator's request and, with the translator it names, into SynthesisOptions
// (synthesis_pipeline.h); the depth predictor it names comes from a registry above this library,
// so the caller sets the depth source. as_run() writes back what was resolved (the weathers a
// translator makes, the pairs per forward, the merged overrides, the sequences a list name
// stands for), so the run record holds what the run used.

#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/core/shard.h"
#include "rose/translate/synthesis_pipeline.h"
#include "rose/translate/translator_registry.h"

namespace rose::translate {

struct SynthesisRequest {
  std::string db;
  std::string out;
  std::string translator = "physics";
  // Empty: physics makes night, fog and rain; a torchscript translator its rose.json's label.
  std::vector<std::string> weather;
  std::size_t batch = 0;  // pairs per forward; 0: by device (the translator's preference)
  double timeout = 600.0;
  std::string device = "auto";
  bool stereo_fuse = false;
  int severity = 0;
  std::vector<std::string> set;  // key=value parameter overrides
  std::string params;            // a YAML file of overrides, applied before `set`
  std::uint64_t seed = 0;
  int jobs = 0;
  bool force = false;
  std::optional<core::Shard> shard;
  std::string format;              // empty: the input's
  double max_inconsistency = 0.0;  // 0: nothing rejected
  std::string depth;               // empty: none; "gt" or a predictor spec
  std::vector<std::string> depth_params;
  std::string split;
  std::string dataset;
  std::vector<std::string> sequences;
  std::string source_weather = "clear";
  bool quiet = false;
  std::map<std::string, double> overrides;  // resolved from `params` and `set`

  // What the translator is made from: the weathers (physics's defaults when none are asked
  // for), the network's device, forward limit, stereo fusion and pairs per forward; a network
  // file without rose.json is said to `warnings`.
  TranslatorRequest translator_request(std::ostream* warnings) const;
  // The synthesis asked for, made by `translator`: its weathers, the pairs per forward, the
  // severity, the overrides (the params file, then each --set), the presets, seed, jobs, shard,
  // format, rejection threshold and samples, the progress going to `progress` unless quiet.
  // Throws core::UsageError where a weather needs depth and none is asked for (the ground truth
  // is never taken unasked), and for depth parameters without a depth predictor. The depth
  // source is the caller's to set.
  SynthesisOptions synthesis_options(const TranslatorFactory& translator,
                                     std::ostream* progress) const;
  // The request as the run record holds it: with what `synthesis` resolved.
  SynthesisRequest as_run(const SynthesisOptions& synthesis) const;
  // Whether the depth comes from a predictor (`depth` is a spec, neither empty nor "gt").
  bool estimates_depth() const { return !depth.empty() && depth != "gt"; }
};

// The weathers physics makes when none are asked for.
std::vector<std::string> default_physics_weathers();

const core::OptionTable<SynthesisRequest>& synthesis_request_options();

// What a synthesis run records as its summary: the report's counts.
nlohmann::json run_summary(const SynthesisReport& report);

}  // namespace rose::translate
