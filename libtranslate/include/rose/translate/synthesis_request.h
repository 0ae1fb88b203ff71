#pragma once

// What `rose-synth run` is asked, option by option: the one table (synthesis_request_options())
// its command-line flags, its run record and docs/weather.md's option table come from. The tool
// turns a request into SynthesisOptions (synthesis_pipeline.h) with the translator and the depth
// source it names, and writes back what it resolved (the weathers a translator makes, the
// pairs per forward, the merged overrides, the sequences a list name stands for), so the run
// record holds what the run used.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/core/shard.h"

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
};

// The weathers physics makes when none are asked for.
std::vector<std::string> default_physics_weathers();

const core::OptionTable<SynthesisRequest>& synthesis_request_options();

}  // namespace rose::translate
