#pragma once

// The JSON form of catalog samples, as `rose-synth list --json` prints them.

#include <nlohmann/json.hpp>

#include "rose/catalog/catalog.h"

namespace rose::catalog {

// {"id", "dataset", "split", "sequence", "frame", "weather", "left", "right", "disparity",
//  "width", "height", "calib": {"fx", "fy", "cx", "cy", "baseline_m", "doffs"}, "root"}.
// Paths are relative to "root"; "disparity" is null for a sample without ground truth.
nlohmann::json to_json(const CatalogSample& sample);

}  // namespace rose::catalog
