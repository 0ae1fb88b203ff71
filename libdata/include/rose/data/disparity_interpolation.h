#pragma once

// Hole filling of disparity maps.

#include <opencv2/core.hpp>

namespace rose::data {

// The KITTI devkit's "background interpolation", in place, NaN = invalid:
//   per row, a run of invalid pixels with a valid pixel on both sides takes the smaller
//   (farther) of the two; pixels before the row's first valid pixel copy it, pixels after its last
//   valid pixel copy that one; then per column, pixels above the first valid pixel copy it and
//   pixels below the last valid one copy that. A row with no valid pixel is filled only by the
//   column pass, so such rows between valid rows stay invalid, exactly as in the devkit.
void interpolate_background(cv::Mat1f& disparity);

}  // namespace rose::data
