#pragma once

// The JSON forms of catalog samples and renditions, as `rose-synth list --json` prints them (its
// help lists their keys from these).

#include <nlohmann/json.hpp>

#include "rose/catalog/catalog.h"
#include "rose/catalog/catalog_selection.h"

namespace rose::catalog {

// The sample's id, dataset, split, sequence, frame, weather, size, calibration ("calib", a map)
// and file paths, relative to "root"; "disparity" is null for a sample without ground truth.
nlohmann::json to_json(const CatalogSample& sample);

// The rendition's id, how it was made and scored (a score is null where there is none), its
// files relative to "output_root", and its sample's id, dataset, split and frame.
nlohmann::json to_json(const ListedRendition& listed);

}  // namespace rose::catalog
