#pragma once

// Loading a sample the way the catalog indexed it. Files can change after indexing (a map replaced
// by one of another size, a re-exported image); a job must then fail that sample by name, never
// read past an image's edge or score stale data. So a load first checks the files' fingerprint
// against the catalog, then every loaded image and map against the indexed size.

#include "rose/catalog/catalog.h"
#include "rose/data/dataset_adapter.h"

namespace rose::catalog {

// Throws FileError naming the first file whose size or modification time differs from what the
// catalog indexed ("changed since indexing; run rose-synth index again"). A sample indexed before
// fingerprints existed (fingerprint 0) is not checked.
void require_unchanged_since_indexing(const CatalogSample& row);

// Throws FileError naming the file of the first image or map in `frame` whose size is not the
// sample's indexed width x height.
void require_indexed_size(const CatalogSample& row, const data::StereoFrame& frame);

// The sample's data::frame_identity: as the catalog recorded it at indexing, or, for a sample
// indexed before catalogs kept them, computed from its left image (FileError when it cannot be
// decoded).
std::uint64_t frame_identity(const CatalogSample& row);

// Which ground-truth maps a load reads: every one the sample has; its disparities alone (each
// view's that it has, or the depth they come from: what a training crop and a weather's scene
// need, not the noc map, noc mask or object map); or none. Every map is a PNG or PFM decode: a
// KITTI 2015 frame has three.
enum class TruthMaps { kAll, kDisparity, kNone };

// adapter.load / adapter.load_ground_truth with both checks (the fingerprint over all the sample's
// files, whichever maps are read).
data::StereoFrame load_indexed_sample(const data::DatasetAdapter& adapter, const CatalogSample& row,
                                      TruthMaps maps = TruthMaps::kAll);
data::StereoFrame load_indexed_ground_truth(const data::DatasetAdapter& adapter,
                                            const CatalogSample& row,
                                            TruthMaps maps = TruthMaps::kAll);

}  // namespace rose::catalog
