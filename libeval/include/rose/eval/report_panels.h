#pragma once

// Qualitative panels for reports: for each run and split, its best and worst pair by EPE, shown as
// left image, ground truth, prediction and KITTI-style error map. The predictions are the ones
// that were scored, kept in the catalog by rose-bench run (benchmark_store.h); nothing is
// predicted again.

#include <string>
#include <vector>

#include "rose/catalog/catalog.h"
#include "rose/eval/run_results.h"

namespace rose::eval {

struct QualitativePanel {
  std::string run;
  std::string label;
  std::string rank;               // "best" or "worst"
  std::string caption;            // which pair, and its EPE and bad3
  float max_disparity = 1.0f;     // the disparity pictures' colour scale: 0 .. this, in pixels
  std::vector<std::string> pngs;  // left, ground truth, prediction, error: PNG bytes
};

struct PanelSet {
  std::vector<QualitativePanel> panels;
  std::vector<std::string> notes;  // why some could not be drawn
};

// max_width: pictures wider than this are scaled down.
PanelSet make_qualitative_panels(catalog::Catalog& catalog, const std::vector<RunResults>& runs,
                                 int max_width = 480);

}  // namespace rose::eval
