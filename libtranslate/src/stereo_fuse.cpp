#include "rose/translate/stereo_fuse.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace rose::translate {

cv::Mat fuse_right_view(const cv::Mat& left_translated, const cv::Mat& right_translated,
                        const cv::Mat1f& right_disparity, const cv::Mat1f& left_ground_truth,
                        int blend_px) {
  CV_Assert(left_translated.size() == right_translated.size() &&
            right_disparity.size() == right_translated.size() &&
            left_ground_truth.size() == right_translated.size());
  const int width = right_translated.cols, height = right_translated.rows;
  cv::Mat1f map_x(right_translated.size()), map_y(right_translated.size());
  cv::Mat1b visible(right_translated.size(), std::uint8_t{0});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float d = right_disparity(y, x);
      const float source_x = static_cast<float>(x) + d;
      map_x(y, x) = source_x;
      map_y(y, x) = static_cast<float>(y);
      const int nearest = static_cast<int>(std::lround(source_x));
      if (!std::isfinite(d) || nearest < 0 || nearest >= width) continue;
      const float truth = left_ground_truth(y, nearest);
      if (std::isfinite(truth) && std::abs(truth - d) <= 1.0f) visible(y, x) = 255;
    }
  }
  cv::Mat warped;
  cv::remap(left_translated, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);

  // Weight 1 deep inside the visible region, falling to 0 at its edge over blend_px pixels.
  cv::Mat1f weight;
  if (blend_px > 0) {
    cv::Mat distance;
    cv::Mat1b padded;
    // The image border is not an occlusion boundary: pad with "visible".
    cv::copyMakeBorder(visible, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
    cv::distanceTransform(padded, distance, cv::DIST_L2, 3);
    weight = cv::Mat1f(distance(cv::Rect(1, 1, width, height)) / static_cast<float>(blend_px));
    cv::min(weight, 1.0f, weight);
  } else {
    visible.convertTo(weight, CV_32F, 1.0 / 255.0);
  }
  cv::Mat fused(right_translated.size(), CV_8UC3);
  for (int y = 0; y < height; ++y) {
    const auto* from_left = warped.ptr<cv::Vec3b>(y);
    const auto* from_right = right_translated.ptr<cv::Vec3b>(y);
    auto* out = fused.ptr<cv::Vec3b>(y);
    for (int x = 0; x < width; ++x) {
      const float w = weight(y, x);
      for (int c = 0; c < 3; ++c)
        out[x][c] =
            cv::saturate_cast<std::uint8_t>(w * from_left[x][c] + (1.0f - w) * from_right[x][c]);
    }
  }
  return fused;
}

}  // namespace rose::translate
