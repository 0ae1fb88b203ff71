#include "rose/eval/benchmark_inputs.h"

#include <algorithm>

#include "rose/catalog/indexed_sample.h"
#include "rose/core/error.h"
#include "rose/core/hashing.h"
#include "rose/core/procedural_noise.h"
#include "rose/core/text_list.h"
#include "rose/data/image_io.h"
#include "rose/data/stereo_sample.h"

namespace rose::eval {

namespace fs = std::filesystem;

namespace {

bool contains(const std::vector<std::string>& list, const std::string& value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

}  // namespace

std::uint64_t BenchmarkInput::identity() const {
  return core::mix_seed(data::sample_identity(sample->sample),
                        core::hash_bytes(rendition ? rendition->folder : std::string()));
}

fs::path BenchmarkInput::left_image() const {
  if (rendition) return fs::path(rendition->output_root) / rendition->left_path;
  return sample->root / sample->sample.files.left;
}

BenchmarkSelection suite_selection(const BenchmarkSuite& suite,
                                   const std::optional<std::string>& split) {
  BenchmarkSelection selection;
  selection.dataset = suite.dataset;
  selection.splits = suite.splits;
  if (split) {
    if (!suite.splits.empty() && !contains(suite.splits, *split))
      throw core::UsageError("--split " + *split + ": the " + suite.name +
                             " suite scores only the splits " + core::joined(suite.splits));
    selection.splits = {*split};
  }
  for (const SuiteColumn& column : suite.columns) {
    if (!contains(selection.labels, column.label)) selection.labels.push_back(column.label);
    if (!column.splits.empty() || column.dataset)
      selection.label_sources.push_back({column.label, column.dataset, column.splits});
  }
  return selection;
}

bool LabelSource::takes(const data::StereoSample& sample, const std::string& pair_label) const {
  return pair_label == label && (!dataset || *dataset == sample.dataset) &&
         (splits.empty() || contains(splits, sample.split));
}

std::string LabelSource::describe() const {
  return label + (dataset ? " of " + *dataset : "") +
         (splits.empty() ? "" : " (" + core::joined(splits) + ")");
}

BenchmarkInputs collect_benchmark_inputs(catalog::Catalog& catalog,
                                         const BenchmarkSelection& selection) {
  BenchmarkInputs result;
  const std::optional<std::string> one_split =
      selection.splits.size() == 1 ? std::optional(selection.splits[0]) : std::nullopt;
  result.samples = catalog.samples(catalog::SampleFilter{selection.dataset, one_split, {}, {}});
  if (selection.splits.size() > 1)
    result.samples.erase(std::remove_if(result.samples.begin(), result.samples.end(),
                                        [&](const catalog::CatalogSample& row) {
                                          return !contains(selection.splits, row.sample.split);
                                        }),
                         result.samples.end());
  result.pairs_per_source.assign(selection.label_sources.size(), 0);
  // Whether the pair of `row` under `label` is selected, counting it for each source that takes it.
  const auto drawn_from = [&](const std::string& label, const catalog::CatalogSample& row) {
    bool own_sources = false, taken = false;
    for (std::size_t i = 0; i < selection.label_sources.size(); ++i) {
      const LabelSource& source = selection.label_sources[i];
      if (source.label != label) continue;
      own_sources = true;
      if (!source.takes(row.sample, label)) continue;
      taken = true;
      ++result.pairs_per_source[i];
    }
    return taken || !own_sources;
  };
  const auto wanted = [&](const std::string& label) {
    return selection.labels.empty() || contains(selection.labels, label);
  };

  std::map<std::int64_t, std::vector<catalog::RenditionRecord>> renditions;
  for (catalog::RenditionRecord& record : catalog::RenditionStore(catalog).all())
    if (record.status == catalog::RenditionStatus::kDone)
      renditions[record.sample_id].push_back(std::move(record));

  for (const catalog::CatalogSample& row : result.samples) {
    if (!data::has_ground_truth(row.sample.files)) {
      ++result.without_ground_truth;
      continue;
    }
    if (drawn_from(row.sample.weather, row)) {
      result.available_labels.insert(row.sample.weather);
      if (wanted(row.sample.weather))
        result.inputs.push_back({&row, std::nullopt, row.sample.weather});
    }
    const auto found = renditions.find(row.sample.id);
    if (found == renditions.end()) continue;
    for (const catalog::RenditionRecord& record : found->second) {
      if (!catalog::made_from_current_files(record.sample_fingerprint, row)) continue;
      const std::string label = record.split_label;
      if (!drawn_from(label, row)) continue;
      result.available_labels.insert(label);
      if (wanted(label)) result.inputs.push_back({&row, record, label});
    }
  }
  return result;
}

LoadedPair load_benchmark_pair(const BenchmarkInput& input, const data::DatasetAdapter& adapter,
                               bool with_images, catalog::TruthMaps maps) {
  const catalog::CatalogSample& row = *input.sample;
  const bool own_images = with_images && !input.rendition;
  data::StereoFrame frame = own_images ? catalog::load_indexed_sample(adapter, row, maps)
                                       : catalog::load_indexed_ground_truth(adapter, row, maps);
  LoadedPair pair;
  pair.truth.disparity = std::move(frame.disparity);
  pair.truth.disparity_noc = std::move(frame.disparity_noc);
  pair.truth.noc_mask = std::move(frame.noc_mask);
  pair.truth.object_map = std::move(frame.object_map);
  PredictionInput& prediction_input = pair.prediction_input;
  prediction_input.calibration = row.sample.calibration;
  prediction_input.size = cv::Size(row.sample.width, row.sample.height);
  prediction_input.image_path =
      input.rendition ? input.rendition->left_path : row.sample.files.left;
  if (own_images) {
    prediction_input.left = std::move(frame.left);
    prediction_input.right = std::move(frame.right);
  } else if (with_images) {
    const fs::path left = input.left_image();
    const fs::path right = fs::path(input.rendition->output_root) / input.rendition->right_path;
    prediction_input.left = data::as_rgb8(data::read_image(left));
    prediction_input.right = data::as_rgb8(data::read_image(right));
    for (const auto& [path, image] :
         {std::pair{left, &prediction_input.left}, std::pair{right, &prediction_input.right}})
      if (image->size() != prediction_input.size)
        throw core::FileError(
            path, "is " + std::to_string(image->cols) + "x" + std::to_string(image->rows) +
                      " but its sample was indexed at " + std::to_string(row.sample.width) + "x" +
                      std::to_string(row.sample.height));
  }
  return pair;
}

}  // namespace rose::eval
