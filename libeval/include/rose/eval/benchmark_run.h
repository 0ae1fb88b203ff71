#pragma once

// rose-bench run: score a predictor on every selected pair of a catalog, per split label, and
// record per-pair raw error counts, latency and coverage under a benchmark name.
//
// Resumable like synthesis: a pair whose item is recorded as done for the same sample revision
// and rendition hash is skipped, so a killed run restarted with the same command finishes the
// rest. Reusing a name with another predictor or other scoring options is refused unless `force`
// (which rescoring everything). A pair that fails (missing or malformed prediction, wrong size,
// unreadable image) is recorded with its reason and the run goes on. A predictor never scores the
// frames it was trained on, as clear pairs or as renditions, unless `allow_seen`.
//
// With a shard, the selection's checks (nothing to score, labels, pairs the predictor saw) are
// made on the whole selection, so every shard refuses or runs alike, and then only the shard's
// pairs are scored; the predictions it keeps are the best and worst of its share alone (what the
// copy kept of other shares does not compete), for merge_benchmark_shards (benchmark_merge.h) to
// pick across shards.
//
// Predictions run on `jobs` workers when the predictor is thread-safe and one at a time
// otherwise; latency is the wall time of each predict() call.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/core/shard.h"
#include "rose/eval/benchmark_inputs.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/disparity_scoring.h"
#include "rose/eval/predictor.h"

namespace rose::eval {

struct BenchmarkOptions {
  std::string name;
  std::string predictor_spec;  // as given, recorded
  std::string predictor_parameters_json = "{}";
  ScoringOptions scoring;
  BenchmarkSelection selection;
  std::optional<BenchmarkSuite> suite;  // recorded, for the report's columns
  int jobs = 0;
  bool force = false;           // rescore all: the old items are deleted first
  bool require_labels = false;  // every selection label must have pairs
  // Score samples the predictor's weights were trained on (Predictor::training_exposure); without
  // it such a selection is a UsageError naming the count and the runs. The count per label is
  // recorded (options_json "seen_pairs") and the report marks those columns.
  bool allow_seen = false;
  // Score only this share of the pairs (BenchmarkInput::identity), on a copy of the catalog of its
  // own; merge_benchmark_shards (benchmark_merge.h) folds the copies together. Recorded as "shard".
  core::Shard shard;
  std::size_t commit_every = 16;
  std::ostream* progress = nullptr;  // nullptr: quiet
  std::int64_t run_id = 0;
};

struct BenchmarkFailure {
  std::string label;
  std::string path;  // the left image of the pair
  std::string problem;
};

struct BenchmarkReport {
  std::int64_t benchmark_id = 0;
  std::size_t items = 0;  // pairs this run scored or tried to
  std::size_t already_done = 0;
  std::size_t done = 0;
  std::size_t failed = 0;
  std::size_t without_ground_truth = 0;
  std::string missing_labels;  // selection labels without pairs (a suite's columns not made yet)
  std::vector<BenchmarkFailure> failures;
  std::int64_t peak_memory_bytes = 0;
};

// Throws UsageError, before anything is recorded, when the selection has nothing to score or (with
// require_labels, or when nothing else matched) a label without pairs, listing the labels there
// are.
BenchmarkReport run_benchmark(catalog::Catalog& catalog, Predictor& predictor,
                              const BenchmarkOptions& options);

// The options a benchmark records, as JSON (what a rerun under the same name must match).
std::string benchmark_options_json(const BenchmarkOptions& options);

}  // namespace rose::eval
