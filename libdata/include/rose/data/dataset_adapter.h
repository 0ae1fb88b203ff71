#pragma once

// A DatasetAdapter knows one dataset's native layout: it lists the stereo pairs below a root
// (scan), reads each pair's calibration, and loads a pair's pixels. Adapters are found by name in
// the registry (dataset_registry.h); one adapter lives in one file under libdata/src/adapters/.

#include <filesystem>
#include <string>
#include <vector>

#include "rose/data/stereo_sample.h"

namespace rose::data {

// A file or sample that could not be used, with the reason.
struct ScanProblem {
  std::string path;     // absolute or root-relative path of the offending file
  std::string problem;  // e.g. "missing right image (file does not exist)"
};

struct ScanResult {
  std::vector<StereoSample> samples;  // paths relative to the root; sizes and calibration unset
  std::vector<ScanProblem> problems;
};

class DatasetAdapter {
 public:
  virtual ~DatasetAdapter() = default;

  // The registry name, e.g. "kitti2015".
  virtual std::string name() const = 0;

  // Lists the samples below `root` from folder listings alone (no image is opened), so that
  // scanning a large dataset is fast. Throws FileError naming `root` when it is not this layout.
  virtual ScanResult scan(const std::filesystem::path& root) const = 0;

  // Reads the calibration of one scanned sample. Thread-safe: the indexer calls it in parallel.
  virtual Calibration read_calibration(const std::filesystem::path& root,
                                       const StereoSample& sample) const = 0;

  // Loads the pixels of a sample: images as RGB, ground truth as disparity in pixels with NaN for
  // unknown (depth maps are converted with the sample's calibration).
  StereoFrame load(const std::filesystem::path& root, const StereoSample& sample) const;

  // Loads only the ground truth of a sample (disparities, masks, calibration), leaving the images
  // empty: what scoring a precomputed prediction needs.
  virtual StereoFrame load_ground_truth(const std::filesystem::path& root,
                                        const StereoSample& sample) const;
};

}  // namespace rose::data
