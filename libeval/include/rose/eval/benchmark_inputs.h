#pragma once

// The stereo pairs a benchmark scores: every selected sample with ground truth, as its own images
// and as each of its finished renditions, each under its split label (benchmark_suite.h), where
// the sample's split is one the label may draw from.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/catalog/indexed_sample.h"
#include "rose/catalog/rendition_store.h"
#include "rose/data/dataset_adapter.h"
#include "rose/eval/benchmark_suite.h"
#include "rose/eval/disparity_scoring.h"
#include "rose/eval/predictor.h"

namespace rose::eval {

// Where pairs of a label come from, as a suite's column says: one dataset or every selected one,
// some splits or every selected one.
struct LabelSource {
  std::string label;
  std::optional<std::string> dataset;  // none: every selected dataset
  std::vector<std::string> splits;     // empty: every selected split

  bool takes(const data::StereoSample& sample, const std::string& pair_label) const;
  // "clear of eth3d (training)", for messages.
  std::string describe() const;
};

struct BenchmarkSelection {
  std::optional<std::string> dataset;
  std::vector<std::string> splits;  // empty: every split
  std::vector<std::string> labels;  // empty: every label
  // The sources of the labels that have their own (a suite's columns with splits or a dataset): a
  // pair of such a label is selected when one of them takes it; a label with none draws from
  // every selected dataset and split.
  std::vector<LabelSource> label_sources;
};

// The selection a suite makes: its dataset, its splits, its columns' labels and their sources.
// `split`, when given, narrows it to one of the suite's splits; another is a UsageError naming
// the suite and its splits.
BenchmarkSelection suite_selection(const BenchmarkSuite& suite,
                                   const std::optional<std::string>& split);

struct BenchmarkInput {
  const catalog::CatalogSample* sample = nullptr;
  std::optional<catalog::RenditionRecord> rendition;  // none: the sample's own images
  std::string label;

  std::int64_t rendition_id() const { return rendition ? rendition->id : 0; }
  // What identifies the pair in every catalog: its sample's identity (data::sample_identity) and
  // its rendition's folder, never row ids, so that shards of a benchmark split the same pairs
  // whichever catalog indexed them.
  std::uint64_t identity() const;
  // The left image, absolute.
  std::filesystem::path left_image() const;
};

struct BenchmarkInputs {
  std::vector<catalog::CatalogSample> samples;  // owned here; inputs point into it
  std::vector<BenchmarkInput> inputs;
  std::size_t without_ground_truth = 0;       // selected samples that cannot be scored
  std::set<std::string> available_labels;     // every label the selection has, before `labels`
                                              // (in the splits the label draws from)
  std::vector<std::size_t> pairs_per_source;  // per selection.label_sources
};

// A rendition is scored under the split label recorded with it (data/rendition_name.h).
BenchmarkInputs collect_benchmark_inputs(catalog::Catalog& catalog,
                                         const BenchmarkSelection& selection);

struct LoadedPair {
  PredictionInput prediction_input;
  GroundTruth truth;
};

// Reads what scoring one input needs: the ground truth from the sample, the images (from the
// rendition when there is one) unless `with_images` is false; `maps` which of the sample's maps
// (every one for scoring). Everything is checked against the catalog (catalog/indexed_sample.h):
// files changed since indexing, or an image or map of another size, throw FileError naming the
// file.
LoadedPair load_benchmark_pair(const BenchmarkInput& input, const data::DatasetAdapter& adapter,
                               bool with_images,
                               catalog::TruthMaps maps = catalog::TruthMaps::kAll);

}  // namespace rose::eval
