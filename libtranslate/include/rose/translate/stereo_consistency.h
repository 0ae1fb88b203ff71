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
//
// So neither sees whether the two views agree on that content, which is all that a particle
// weather puts into the scene, nor on the light of a surface patch (each ignores a gain and an
// offset per block): a third score, `view_score`, of the scene-attached part, judges both, so
// that it measures how far the two views disagree in every weather (camera_independent_views,
// independent_views.h, is the far end).
//  - Content. A drop, a flake, a reflection or a halo drawn once in 3-D for both views lies in
//    the other view at its own disparity, not the surface's, and the translator says which
//    (TranslatedPair::left_content / right_content: of each off-surface pixel, the content that
//    makes up most of it, its disparity and how much of the pixel it makes up). Each view's
//    content pixels are looked for in the other view at that disparity: found where the other
//    view's content, at one of the two pixels the warp reads, makes up at least half as much of
//    its pixel; left out where a surface of the other view nearer than both the content and the
//    surface it is seen with hides it there. `content_missing` is the share of both views'
//    content pixels not found: 0 for content drawn once (a pixel at x in one view lies at one of
//    those two in the other), near 1 less what chance finds in dense rain for views drawn apart.
//    The content's light is not compared: a streak or flake is faint or a pixel small, over
//    different surfaces in the two views, and the exact particle layers of a consistent pair
//    correlate at only 0.4-0.5 per block at the particles' own disparity (the test street
//    frame), so light cannot tell a consistent particle from a missing one, its amount can. The
//    measure trusts what the translator says of its content; one that says nothing (a network)
//    is judged on its light alone, off-surface pixels and all, as by the other scores.
//  - Surface light. Per block, light_change: how differently the weather changed the two views'
//    light at the true match (0 for the same transmission, airlight, lamp light or cover at a
//    3-D patch in both views), added to the block's 1 - rho.
// Each judged pixel counts in units of the clear pair's mismatch, as in the other scores: a
// surface pixel by the surface part's mismatch (1 - rho + light change over the clear pair's
// weights) over the clear pair's, a content pixel as 1 + content_missing over the clear pair's
// mismatch over all its pixels (floored at kMismatchFloor), so that content not found weighs as
// much as surface that does not correlate at all. The view score is their mean over the pixels,
// near 1 for a stereo-consistent translator in every weather.

#include <cstddef>
#include <limits>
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
// NaN when fewer than 16 blocks are judged. `added`, when given, is added to each block's 1 - rho
// (the view score's light_change).
double weighted_mismatch(const BlockCorrelation& blocks, const cv::Mat1d& weights,
                         const cv::Mat1d* added = nullptr);

// Per block (as correlate_blocks, over `mask` under the GT): how differently the weather changed
// the light of the two views at the true match. Each view's adverse luminance is fitted as an
// affine function of its clear luminance (a gain and an offset: what a scene-attached weather
// does to a small patch of surface) and predicted at the two views' common clear level; the
// change is the predictions' difference relative to their mean (0 to 2). A weather that gives a
// 3-D patch the same transmission, airlight, lamp light or cover in both views leaves it 0,
// whatever the clear pair's own difference of light between its cameras; fog patches or lamps
// drawn once per view do not. 0 in blocks with fewer than half their pixels in `mask`.
cv::Mat1d light_change(const cv::Mat1f& clear_left, const cv::Mat1f& clear_right,
                       const cv::Mat1f& adverse_left, const cv::Mat1f& adverse_right,
                       const cv::Mat1f& ground_truth, const cv::Mat1b& mask);

struct ConsistencyScore {
  double score = 0.0;       // the scene-attached part's mismatch / the clear pair's
  double pair_score = 0.0;  // the written pair's mismatch / the clear pair's
  // The scene-attached part with its off-surface content and its light judged too (above); NaN
  // when the sample has no GT or neither part has anything to judge.
  double view_score = std::numeric_limits<double>::quiet_NaN();
  // The share of both views' content pixels that the other view does not show at their
  // disparity; NaN without content. content_pixels: the content's pixels judged, per view.
  double content_missing = std::numeric_limits<double>::quiet_NaN();
  std::size_t content_pixels = 0;
  double adverse_mismatch = 0.0;  // of the scene-attached part
  double clear_mismatch = 0.0;
  double left_change = 0.0;  // mean |adverse left - clear left|, 8-bit levels
  // Pixels scored; 0 when the sample has no GT. The scores are NaN then, and when too little of
  // the surface is left to judge (fewer than 16 blocks).
  std::size_t pixels = 0;
};

// What every rendition of one clear pair is scored against, computed once per sample however
// many weathers are made from it.
struct ConsistencyReference {
  cv::Mat1f ground_truth;  // the sample's own left GT (NaN = unknown), not the densified one
  cv::Mat1b mask;          // empty when the sample has no GT
  cv::Mat1f clear_left, clear_right;  // linear luminance
  BlockCorrelation clear;
  double clear_mismatch = 0.0;  // over all of `mask` (what the view score's content is weighed in)
  std::size_t pixels = 0;
};

ConsistencyReference make_consistency_reference(const StereoScene& clear,
                                                const cv::Mat1f& ground_truth);

// How far the two views of `adverse` agree on their off-surface content (above); `clear` gives
// the dense disparities of the visibility test. Nothing to judge (no content, none visible in
// the other view): missing is NaN. Throws std::invalid_argument for content maps or masks of
// another size than the views.
struct ContentAgreement {
  double missing = std::numeric_limits<double>::quiet_NaN();
  std::size_t pixels = 0;  // per view
};
ContentAgreement compare_content(const StereoScene& clear, const TranslatedPair& adverse);

// The view score from its surface part (already in units of the clear pair's mismatch) over
// `surface_pixels` and the content's agreement, weighed in `clear_mismatch` (the clear pair's over
// all its pixels); NaN when neither is judged.
double view_score(double surface_score, std::size_t surface_pixels, const ContentAgreement& content,
                  double clear_mismatch);

ConsistencyScore score_consistency(const ConsistencyReference& reference, const StereoScene& clear,
                                   const TranslatedPair& adverse);

// Both steps at once, for a single rendition.
ConsistencyScore score_consistency(const StereoScene& clear, const cv::Mat1f& ground_truth,
                                   const TranslatedPair& adverse);

}  // namespace rose::translate
