#include "rose/data/disparity_interpolation.h"

#include <algorithm>
#include <cmath>

namespace rose::data {

namespace {

// The row rule on one row: interior runs of invalid pixels take the smaller of their two
// neighbours, the ends copy the nearest valid value. Returns false if the row has no valid pixel.
bool fill_row(float* row, int width) {
  int first_valid = -1, last_valid = -1;
  for (int i = 0; i < width; ++i) {
    if (std::isnan(row[i])) continue;
    if (last_valid >= 0 && i - last_valid > 1)
      std::fill(row + last_valid + 1, row + i, std::min(row[last_valid], row[i]));
    if (first_valid < 0) first_valid = i;
    last_valid = i;
  }
  if (first_valid < 0) return false;
  std::fill(row, row + first_valid, row[first_valid]);
  std::fill(row + last_valid + 1, row + width, row[last_valid]);
  return true;
}

}  // namespace

void interpolate_background(cv::Mat1f& disparity) {
  const int width = disparity.cols, height = disparity.rows;
  // After the row pass every row is either entirely valid or entirely invalid, so the devkit's
  // column pass (copy the first valid value of each column upwards, the last one downwards)
  // amounts to copying the first valid row up and the last valid row down.
  int first_valid_row = -1, last_valid_row = -1;
  for (int v = 0; v < height; ++v) {
    if (!fill_row(disparity[v], width)) continue;
    if (first_valid_row < 0) first_valid_row = v;
    last_valid_row = v;
  }
  if (first_valid_row < 0) return;
  for (int v = 0; v < first_valid_row; ++v)
    std::copy(disparity[first_valid_row], disparity[first_valid_row] + width, disparity[v]);
  for (int v = last_valid_row + 1; v < height; ++v)
    std::copy(disparity[last_valid_row], disparity[last_valid_row] + width, disparity[v]);
}

}  // namespace rose::data
