#pragma once

// How well a synthesised pair keeps the stereo geometry of its clear pair.
//
// Both views are taken to linear-light luminance (8-bit sRGB views are decoded; the scene-attached
// part comes as the translator's float light, so that near-black night light is not lost to 8-bit
// rounding), and the right view is sampled at x - d under the GT disparity (bilinear), over the
// pixels with valid GT that pass a left-right visibility test (|d_L(x) - d_R(x - d_L(x))| <= 1 px,
// with the dense right disparity). In every 8x8 block with at least half of its pixels so judged,
// the zero-mean normalised cross-correlation rho of the left view with the warped right view
// measures how well the two views' structure matches there. It ignores a gain and an offset per
// block, which is what a scene-attached weather does to a small patch of surface (fog's
// transmission and airlight, a lamp's light, each camera's exposure), so contrast no longer
// matters; content moved differently in the two views, or drawn at a wrong depth, does not
// correlate and does. The pair's mismatch is the mean of 1 - rho over the blocks, weighted by the
// clear pair's own contrast in each block (the geometric mean of its two views' standard
// deviations: the same weights for every weather of a sample, and textureless blocks, where rho
// says nothing, count little). A block where neither view varies by more than 0.1 % of its mean
// light (deep in a thick fog) has nothing a matcher could use and is not judged. The consistency
// score is the adverse mismatch over the clear
// pair's (floored at kMismatchFloor): 1 means the translation kept the correspondence as it was,
// in any weather; a translator that moves content per view scores several times higher.
//
// Two scores per rendition: `score`, of the scene-attached part (TranslatedPair::scene_left/right:
// what a physics weather puts into the scene, before the drops on each lens, its glare, and each
// camera's exposure and noise), which --max-inconsistency filters on; and `pair_score`, of the
// pair as written, where per-view effects are real and wanted and raise it. Pixels the translator
// marks off the surface in either view (TranslatedPair::left_off_surface / right_off_surface: a
// wet road's reflections, a lamp's halo, the streaks of drops and flakes, all of which have their
// own depth) are left out of every mismatch, the clear one included.

#include <cstddef>

#include <opencv2/core.hpp>

#include "rose/translate/translator.h"

namespace rose::translate {

// Below this the clear pair's mismatch is taken to be this: rendered data can warp almost
// perfectly, and a score is a ratio.
inline constexpr double kMismatchFloor = 0.005;

// The pixels the score is computed over (CV_8UC1, 255 = used).
cv::Mat1b consistency_mask(const cv::Mat1f& ground_truth, const cv::Mat1f& right_dense);

// Linear-light luminance (CV_32FC1) of a CV_8UC3 sRGB view or a CV_32FC3 linear-light one.
cv::Mat1f linear_luminance(const cv::Mat& view);

// Per 8x8 block (row-major, ceil(rows / 8) x ceil(cols / 8)) of two luminance views under the GT:
// rho, and the geometric mean of the two standard deviations; blocks with fewer than half their
// pixels in `mask` are not `judged`.
struct BlockCorrelation {
  cv::Mat1d correlation;
  cv::Mat1d contrast;
  cv::Mat1b judged;
};
BlockCorrelation correlate_blocks(const cv::Mat1f& left, const cv::Mat1f& right,
                                  const cv::Mat1f& ground_truth, const cv::Mat1b& mask);

// The mean of 1 - rho over the judged blocks, weighted by `weights` (the clear pair's contrast);
// NaN when fewer than 16 blocks are judged.
double weighted_mismatch(const BlockCorrelation& blocks, const cv::Mat1d& weights);

struct ConsistencyScore {
  double score = 0.0;           // the scene-attached part's mismatch / the clear pair's
  double pair_score = 0.0;      // the written pair's mismatch / the clear pair's
  double adverse_mismatch = 0.0;  // of the scene-attached part
  double clear_mismatch = 0.0;
  double left_change = 0.0;     // mean |adverse left - clear left|, 8-bit levels
  // Pixels scored; 0 when the sample has no GT. The scores are NaN then, and when too little of
  // the surface is left to judge (fewer than 16 blocks).
  std::size_t pixels = 0;
};

// What every rendition of one clear pair is scored against, computed once per sample however
// many weathers are made from it.
struct ConsistencyReference {
  cv::Mat1f ground_truth;   // the sample's own left GT (NaN = unknown), not the densified one
  cv::Mat1b mask;           // empty when the sample has no GT
  cv::Mat1f clear_left, clear_right;  // linear luminance
  BlockCorrelation clear;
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
