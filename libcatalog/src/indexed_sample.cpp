#include "rose/catalog/indexed_sample.h"

#include "rose/core/error.h"
#include "rose/data/sample_inspection.h"

namespace rose::catalog {

namespace {

std::string size_text(const cv::Size& size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

// The sample as the adapter should see it to read only `maps`.
data::StereoSample with_maps(const data::StereoSample& sample, TruthMaps maps) {
  data::StereoSample reduced = sample;
  if (maps == TruthMaps::kAll) return reduced;
  data::SampleFiles& files = reduced.files;
  files.disparity_noc.reset();
  files.noc_mask.reset();
  files.object_map.reset();
  if (maps == TruthMaps::kNone) {
    files.disparity.reset();
    files.disparity_right.reset();
    files.depth.reset();
  }
  return reduced;
}

}  // namespace

void require_unchanged_since_indexing(const CatalogSample& row) {
  if (row.fingerprint == 0) return;
  if (data::sample_files_fingerprint(row.root, row.sample.files) == row.fingerprint) return;
  // The catalog keeps one fingerprint for all files of a sample: name the sample by its left image.
  throw core::FileError(row.root / row.sample.files.left,
                        "a file of this sample changed (size or modification time) since it was "
                        "indexed; run 'rose-synth index' on " +
                            row.root.string() + " again");
}

std::uint64_t frame_identity(const CatalogSample& row) {
  return row.frame_identity != 0 ? row.frame_identity : data::frame_identity(row.root, row.sample);
}

void require_indexed_size(const CatalogSample& row, const data::StereoFrame& frame) {
  const data::StereoSample& sample = row.sample;
  const cv::Size indexed(sample.width, sample.height);
  const data::SampleFiles& files = sample.files;
  const std::pair<const cv::Mat*, std::optional<std::string>> maps[] = {
      {&frame.left, files.left},
      {&frame.right, files.right},
      {&frame.disparity, files.disparity ? files.disparity : files.depth},
      {&frame.disparity_noc, files.disparity_noc},
      {&frame.disparity_right, files.disparity_right},
      {&frame.noc_mask, files.noc_mask},
      {&frame.object_map, files.object_map}};
  for (const auto& [map, file] : maps) {
    if (map->empty() || map->size() == indexed) continue;
    throw core::FileError(row.root / file.value_or(files.left),
                          "is " + size_text(map->size()) + " but the sample was indexed at " +
                              size_text(indexed) + "; run 'rose-synth index' again");
  }
}

data::StereoFrame load_indexed_sample(const data::DatasetAdapter& adapter, const CatalogSample& row,
                                      TruthMaps maps) {
  require_unchanged_since_indexing(row);
  data::StereoFrame frame = adapter.load(row.root, with_maps(row.sample, maps));
  require_indexed_size(row, frame);
  return frame;
}

data::StereoFrame load_indexed_ground_truth(const data::DatasetAdapter& adapter,
                                            const CatalogSample& row, TruthMaps maps) {
  require_unchanged_since_indexing(row);
  data::StereoFrame frame = adapter.load_ground_truth(row.root, with_maps(row.sample, maps));
  require_indexed_size(row, frame);
  return frame;
}

}  // namespace rose::catalog
