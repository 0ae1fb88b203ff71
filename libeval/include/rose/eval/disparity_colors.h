#pragma once

// Pictures of disparity and error maps for reports (RGB, 8-bit, image_io.h's channel order).

#include <opencv2/core.hpp>

namespace rose::eval {

// Disparity through OpenCV's Turbo colour map, 0 .. max_disparity; unknown pixels black.
cv::Mat colorize_disparity(const cv::Mat1f& disparity, float max_disparity);

// The KITTI devkit's error colouring: each pixel's error is normalised by the D1 rule,
// min(e / 3, e / (0.05 |d_gt|)), and coloured by its log-scale band, from dark blue (e far below
// the outlier threshold) through white (at it) to dark red (16x beyond); no ground truth: black.
cv::Mat colorize_error(const cv::Mat1f& truth, const cv::Mat1f& prediction);

// Legends for those pictures, left to right: the disparity colours from 0 to the maximum, and the
// error bands from 1/32 to 32 times the outlier threshold on a log scale (the threshold mid-way).
cv::Mat disparity_colour_bar(int width, int height);
cv::Mat error_colour_bar(int width, int height);

}  // namespace rose::eval
