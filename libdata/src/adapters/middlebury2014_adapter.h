#pragma once

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

// Middlebury 2014 (and MiddEval3): one folder per scene, anywhere below the root, holding im0.png,
// im1.png and calib.txt, with disp0.pfm or disp0GT.pfm, disp1.pfm or disp1GT.pfm and
// mask0nocc.png when present. The split is the scene's parent folder (trainingQ, testF, ...), or
// "training" / "test" (with / without GT) for scenes directly under the root.
class Middlebury2014Adapter : public DatasetAdapter {
 public:
  std::string name() const override { return "middlebury2014"; }
  ScanResult scan(const std::filesystem::path& root) const override;
  Calibration read_calibration(const std::filesystem::path& root,
                               const StereoSample& sample) const override;
};

}  // namespace rose::data::adapters
