#pragma once

// Stereo fusion for per-view translators (rose-synth run --stereo-fuse).
//
// A network that translates each view on its own (CycleGAN-Turbo) invents details independently
// in the two views. Fusion makes the right view agree with the left one where the geometry says
// they see the same surface: a right pixel x_r whose disparity d = d_R(x_r) points at a left pixel
// x_l = x_r + d with ground truth that agrees (|d_L(x_l) - d| <= 1 px) takes the translated left
// view sampled at x_l (bilinear); occluded pixels, and pixels without ground truth, keep the right
// translation. Over `blend_px` pixels inside the fused region the two are cross-faded, so no seam
// shows at occlusion boundaries.

#include <opencv2/core.hpp>

namespace rose::translate {

// right_disparity: the dense right-view disparity; left_ground_truth: the left GT, NaN = unknown.
// Returns the fused right view (RGB 8-bit, the size of the inputs).
cv::Mat fuse_right_view(const cv::Mat& left_translated, const cv::Mat& right_translated,
                        const cv::Mat1f& right_disparity, const cv::Mat1f& left_ground_truth,
                        int blend_px = 4);

}  // namespace rose::translate
