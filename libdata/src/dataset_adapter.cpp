#include "rose/data/dataset_adapter.h"

#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"

namespace rose::data {
namespace fs = std::filesystem;

StereoFrame DatasetAdapter::load(const fs::path& root, const StereoSample& sample) const {
  StereoFrame frame = load_ground_truth(root, sample);
  frame.left = read_image(root / sample.files.left);
  frame.right = read_image(root / sample.files.right);
  return frame;
}

StereoFrame DatasetAdapter::load_ground_truth(const fs::path& root,
                                              const StereoSample& sample) const {
  StereoFrame frame;
  frame.calibration = sample.calibration;
  const DisparityOptions options{sample.disparity_scale};
  const SampleFiles& files = sample.files;
  if (files.disparity) frame.disparity = read_disparity(root / *files.disparity, options);
  if (files.disparity_noc)
    frame.disparity_noc = read_disparity(root / *files.disparity_noc, options);
  if (files.disparity_right)
    frame.disparity_right = read_disparity(root / *files.disparity_right, options);
  if (files.noc_mask) frame.noc_mask = read_image(root / *files.noc_mask);
  if (files.object_map) frame.object_map = read_image(root / *files.object_map);
  if (!files.disparity && files.depth) {
    // Without the rig's f·B every depth would become disparity 0, marked known.
    if (!(sample.calibration.focal_baseline() > 0))
      throw core::FileError(root / *files.depth,
                            "depth without the rig's focal length and baseline (no calibration "
                            "read for the sample): it cannot become disparity");
    // Depth PNGs hold metres x 256 with 0 for no return, the same coding as disparity PNGs.
    const cv::Mat1f depth = read_disparity(root / *files.depth, DisparityOptions{256.0});
    frame.disparity = disparity_from_depth(depth, sample.calibration);
  }
  return frame;
}

}  // namespace rose::data
