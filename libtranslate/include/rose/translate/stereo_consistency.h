#pragma once

// How well a synthesised pair keeps the stereo geometry of its clear pair.
//
// The photometric warp error of a pair under the ground truth: the mean absolute difference (in
// 8-bit levels, over the three channels) between the left image and the right image sampled at
// x - d (bilinear), both lightly smoothed first (7x7 Gaussian, sigma 1.5 px, so that independent
// per-camera sensor noise, which is part of a night, does not count as inconsistency), over the pixels with valid GT that pass a left-right visibility test
// (|d_L(x) - d_R(x - d_L(x))| <= 1 px, with the dense right disparity). The consistency score of
// a rendition is the adverse pair's warp error divided by the clear pair's (the clear error is
// floored at 1 level: rendered data can warp almost perfectly). 1 means the translation kept the
// correspondence as it was; a per-view translation that moves content differently in the two
// views scores far higher.
//
// Two scores per rendition: `score`, of the scene-attached part (TranslatedPair::scene_left/right:
// what a physics weather puts into the scene, before the drops on each lens and each camera's
// exposure and noise), which --max-inconsistency filters on; and `pair_score`, of the pair as
// written, where per-view effects are real and wanted and raise it. A weather that lowers contrast
// (fog, night) lowers the warp error with it, so its scores read low (docs/weather.md). Pixels the
// translator marks off the surface (TranslatedPair::off_surface: a wet road's reflections) are left
// out of every error, the clear one included.

#include <cstddef>

#include <opencv2/core.hpp>

#include "rose/translate/translator.h"

namespace rose::translate {

// The pixels the score is computed over (CV_8UC1, 255 = used).
cv::Mat1b consistency_mask(const cv::Mat1f& ground_truth, const cv::Mat1f& right_dense);

double warp_error(const cv::Mat& left, const cv::Mat& right, const cv::Mat1f& ground_truth,
                  const cv::Mat1b& mask);

struct ConsistencyScore {
  double score = 0.0;         // scene-attached part's / clear warp error
  double pair_score = 0.0;    // the written pair's / clear warp error
  double adverse_error = 0.0; // of the scene-attached part
  double clear_error = 0.0;
  double left_change = 0.0;   // mean |adverse left - clear left|, 8-bit levels
  std::size_t pixels = 0;     // pixels scored; 0 when the sample has no GT (score is then NaN)
};

// What every rendition of one clear pair is scored against: the pixels and the clear pair's own
// warp error, computed once per sample however many weathers are made from it.
struct ConsistencyReference {
  cv::Mat1f ground_truth;   // the sample's own left GT (NaN = unknown), not the densified one
  cv::Mat1b mask;           // empty when the sample has no GT
  double clear_error = 0.0;
  std::size_t pixels = 0;
};

ConsistencyReference make_consistency_reference(const StereoScene& clear,
                                                const cv::Mat1f& ground_truth);
ConsistencyScore score_consistency(const ConsistencyReference& reference, const StereoScene& clear,
                                   const TranslatedPair& adverse);

// Both steps at once, for a single rendition.
ConsistencyScore score_consistency(const StereoScene& clear, const cv::Mat1f& ground_truth,
                                   const TranslatedPair& adverse);

}  // namespace rose::translate
