#include "rose/data/disparity_interpolation.h"

#include <algorithm>
#include <cmath>

namespace rose::data {

namespace {

// Fills `count` values starting at `first` with a stride, from `value`.
void fill(float* first, int count, int stride, float value) {
  for (int i = 0; i < count; ++i) first[static_cast<long>(i) * stride] = value;
}

// The row rule on one line of `length` values `stride` apart: interior runs take the minimum of
// their two neighbours, the ends copy the nearest valid value. Returns false if nothing is valid.
bool fill_line(float* line, int length, int stride, bool interior_runs) {
  auto at = [&](int i) -> float& { return line[static_cast<long>(i) * stride]; };
  int first_valid = -1, last_valid = -1;
  for (int i = 0; i < length; ++i) {
    if (std::isnan(at(i))) continue;
    if (interior_runs && last_valid >= 0 && i - last_valid > 1)
      fill(&at(last_valid + 1), i - last_valid - 1, stride, std::min(at(last_valid), at(i)));
    if (first_valid < 0) first_valid = i;
    last_valid = i;
  }
  if (first_valid < 0) return false;
  fill(line, first_valid, stride, at(first_valid));
  if (last_valid + 1 < length) fill(&at(last_valid + 1), length - last_valid - 1, stride, at(last_valid));
  return true;
}

}  // namespace

void interpolate_background(cv::Mat1f& disparity) {
  CV_Assert(disparity.isContinuous());
  const int width = disparity.cols, height = disparity.rows;
  for (int v = 0; v < height; ++v) fill_line(disparity[v], width, 1, true);
  for (int u = 0; u < width; ++u) fill_line(&disparity(0, u), height, width, false);
}

}  // namespace rose::data
