#pragma once

// A stereo pair loaded for Python: a sample's own images or one of its renditions, with the
// sample's ground truth, read and checked as rose-bench reads them (eval::load_benchmark_pair:
// files changed since indexing, or of another size, are refused naming the file).

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>

#include "rose/catalog/catalog.h"
#include "rose/catalog/rendition_store.h"
#include "rose/eval/benchmark_inputs.h"

namespace rose::python {

struct Frame {
  eval::LoadedPair pair;
  std::string
      label;  // the split label it is scored under: the sample's weather, or the rendition's
  std::int64_t sample_id = 0;
  std::int64_t rendition_id = 0;  // 0: the sample's own images
};

// Decodes without the GIL: DataLoader workers and threads load in parallel. `images` false reads
// the ground truth only; `maps` names which of its maps: "all", "disparity" or "none" (UsageError
// otherwise).
Frame load_frame(const catalog::CatalogSample& row,
                 const std::optional<catalog::RenditionRecord>& rendition, bool images,
                 const std::string& maps);

// The keyword arguments of Sample.load and Rendition.load, and their help.
pybind11::arg_v images_argument();
pybind11::arg_v maps_argument();
extern const char* const kMapsHelp;

// fx, fy, cx, cy, baseline_m, doffs.
pybind11::dict calibration_dict(const data::Calibration& calibration);

}  // namespace rose::python
