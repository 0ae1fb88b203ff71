#include "rose/translate/stereo_consistency.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rose/translate/photometry.h"

namespace rose::translate {

namespace {

constexpr int kBlock = 8;

// Fewer judged blocks than this are too little of the surface to say anything about the pair (a
// thumbnail in heavy rain, whose streaks and reflections cover nearly every pixel).
constexpr int kFewestBlocks = 16;

// Structure below this fraction of a block's mean light is below a camera's quantisation step
// (camera_model.h: 10 bits) and its noise: when neither view has more, as deep in a thick fog,
// there is nothing a matcher could use, consistent or not.
constexpr double kInvisibleContrast = 1e-3;

struct BlockSums {
  double n = 0.0, left = 0.0, right = 0.0, left2 = 0.0, right2 = 0.0, cross = 0.0;
};

cv::Size block_grid(cv::Size image) {
  return {(image.width + kBlock - 1) / kBlock, (image.height + kBlock - 1) / kBlock};
}

// Calls visit(block, v, u, x0, x1, w) for each pixel (v, u) of `mask`, row by row: its match in the
// right view, x - d under the GT, is read between pixels x0 and x1 of row v with weight w on x1
// (bilinear); `block` is the pixel's 8x8 block, row-major.
template <typename Visit>
void for_each_match(const cv::Mat1f& ground_truth, const cv::Mat1b& mask, Visit&& visit) {
  const int block_cols = block_grid(mask.size()).width;
  for (int v = 0; v < mask.rows; ++v) {
    const float* d = ground_truth[v];
    const std::uint8_t* m = mask[v];
    const std::size_t block_row = static_cast<std::size_t>(v / kBlock) * block_cols;
    for (int u = 0; u < mask.cols; ++u) {
      if (!m[u]) continue;
      const double x = u - static_cast<double>(d[u]);
      const int x0 = static_cast<int>(std::floor(x));
      const int x1 = std::min(x0 + 1, mask.cols - 1);
      visit(block_row + u / kBlock, v, u, x0, x1, x - x0);
    }
  }
}

// Whether a block has enough of its pixels judged: at least half of them.
bool enough_of(const cv::Size& image, int i, int j, double judged) {
  const int height = std::min(kBlock, image.height - i * kBlock);
  const int width = std::min(kBlock, image.width - j * kBlock);
  return 2.0 * judged >= height * width;
}

// `mask` without the left pixels that are off the surface in the left view or whose match in the
// right view (either pixel the warp reads) is off the surface there.
cv::Mat1b on_surface(const cv::Mat1b& mask, const cv::Mat1f& ground_truth,
                     const cv::Mat1b& left_off, const cv::Mat1b& right_off) {
  for (const cv::Mat1b* off : {&left_off, &right_off})
    if (!off->empty() && off->size() != mask.size())
      throw std::invalid_argument(
          "score_consistency: an off-surface mask differs in size from "
          "the views");
  cv::Mat1b kept = mask.clone();
  for (int v = 0; v < mask.rows; ++v)
    for (int u = 0; u < mask.cols; ++u) {
      if (!kept(v, u)) continue;
      if (!left_off.empty() && left_off(v, u)) {
        kept(v, u) = 0;
        continue;
      }
      if (right_off.empty()) continue;
      const int x0 = static_cast<int>(std::floor(u - static_cast<double>(ground_truth(v, u))));
      const int x1 = std::min(x0 + 1, mask.cols - 1);
      if (right_off(v, x0) || right_off(v, x1)) kept(v, u) = 0;
    }
  return kept;
}

// The other view shows a content pixel's content when, at one of the two pixels the warp reads,
// it has off-surface content of at least this share of the pixel's amount. Each view rounds its
// own positions to whole pixels, so a particle drawn at x in one view lies at one of those two in
// the other; its own coverage is the same there, and a stronger particle over it only adds.
constexpr float kFoundShare = 0.5f;

// A disparity tolerance in pixels for whether content lies in front of a surface (the rounding of
// a 3-D position to whole pixels, as in consistency_mask's visibility test).
constexpr float kDepthTolerance = 1.0f;

struct ContentSums {
  std::size_t pixels = 0;   // content looked for
  std::size_t missing = 0;  // of those, what the other view does not show
};

void require_content_size(const OffSurfaceContent& content, cv::Size size) {
  if (!content.empty() &&
      (content.disparity.size() != size || content.amount.size() != content.disparity.size()))
    throw std::invalid_argument(
        "score_consistency: the off-surface content of a view differs in "
        "size from the views");
}

// The off-surface content of one view (`from`, whose off-surface mask is `off`) looked for in the
// other (`to`), whose pixels of it lie `side` (-1 from the left view, +1 from the right one) times
// its disparity away. `from_surface` and `to_surface` are the views' dense disparities (empty:
// no visibility test).
void look_for_content(const cv::Mat1b& off, const OffSurfaceContent& from,
                      const OffSurfaceContent& to, const cv::Mat1f& from_surface,
                      const cv::Mat1f& to_surface, double side, ContentSums& sums) {
  const int cols = off.cols;
  const bool visibility = !from_surface.empty() && !to_surface.empty();
  for (int v = 0; v < off.rows; ++v)
    for (int u = 0; u < cols; ++u) {
      if (!off(v, u)) continue;
      const float d = from.disparity(v, u);
      const float a = from.amount(v, u);
      if (!std::isfinite(d) || !(a > 0.0f)) continue;
      const double x = u + side * d;
      if (x < 0.0 || x > cols - 1) continue;
      const int x0 = static_cast<int>(std::floor(x));
      const int x1 = std::min(x0 + 1, cols - 1);
      // A surface of the other view nearer than both the content and the surface it is seen with
      // hides the content there: an occlusion, not a disagreement. That is the content itself for
      // what lies in front of the surface (a drop, a flake, a lamp), the road for a reflection,
      // which lies behind its road and is seen through it.
      if (visibility) {
        const float nearest = std::max(d, from_surface(v, u)) + kDepthTolerance;
        if (to_surface(v, x0) > nearest || to_surface(v, x1) > nearest) continue;
      }
      ++sums.pixels;
      if (std::max(to.amount(v, x0), to.amount(v, x1)) < kFoundShare * a) ++sums.missing;
    }
}

}  // namespace

cv::Mat1b consistency_mask(const cv::Mat1f& ground_truth, const cv::Mat1f& right_dense) {
  cv::Mat1b mask(ground_truth.size(), 0);
  for (int v = 0; v < ground_truth.rows; ++v)
    for (int u = 0; u < ground_truth.cols; ++u) {
      const float d = ground_truth(v, u);
      if (!std::isfinite(d) || d <= 0.0f) continue;
      const double x = u - static_cast<double>(d);
      if (x < 0.0 || x > ground_truth.cols - 1) continue;
      const int xr = static_cast<int>(std::lround(x));
      if (right_dense.empty() || std::abs(right_dense(v, xr) - d) <= 1.0f) mask(v, u) = 255;
    }
  return mask;
}

cv::Mat1f linear_luminance(const cv::Mat& view) {
  cv::Mat3f linear;
  if (view.type() == CV_8UC3)
    linear = srgb_to_linear(view);
  else if (view.type() == CV_32FC3)
    linear = view;
  else
    throw std::invalid_argument("linear_luminance: a view must be 8-bit sRGB or float linear RGB");
  cv::Mat1f luminance;
  cv::transform(linear, luminance, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));  // Rec. 709, RGB
  return luminance;
}

BlockCorrelation correlate_blocks(const cv::Mat1f& left, const cv::Mat1f& right,
                                  const cv::Mat1f& ground_truth, const cv::Mat1b& mask) {
  // The warp reads the right view at x - d for every masked left pixel: all four must agree.
  if (left.size() != right.size() || left.size() != ground_truth.size() ||
      left.size() != mask.size())
    throw std::invalid_argument(
        "correlate_blocks: the views, the ground truth and the mask differ "
        "in size");
  const cv::Size grid = block_grid(left.size());
  std::vector<BlockSums> sums(grid.area());
  for_each_match(ground_truth, mask,
                 [&](std::size_t block, int v, int u, int x0, int x1, double w) {
                   const double a = left(v, u);
                   const double b = (1.0 - w) * right(v, x0) + w * right(v, x1);
                   BlockSums& s = sums[block];
                   s.n += 1.0;
                   s.left += a;
                   s.right += b;
                   s.left2 += a * a;
                   s.right2 += b * b;
                   s.cross += a * b;
                 });
  BlockCorrelation blocks{cv::Mat1d(grid, 0.0), cv::Mat1d(grid, 0.0),
                          cv::Mat1b(grid, std::uint8_t{0})};
  for (int i = 0; i < grid.height; ++i)
    for (int j = 0; j < grid.width; ++j) {
      const BlockSums& s = sums[static_cast<std::size_t>(i) * grid.width + j];
      if (!enough_of(left.size(), i, j, s.n)) continue;
      const double mean_l = s.left / s.n, mean_r = s.right / s.n;
      const double var_l = std::max(0.0, s.left2 / s.n - mean_l * mean_l);
      const double var_r = std::max(0.0, s.right2 / s.n - mean_r * mean_r);
      const double covariance = s.cross / s.n - mean_l * mean_r;
      if (std::sqrt(var_l) <= kInvisibleContrast * std::abs(mean_l) &&
          std::sqrt(var_r) <= kInvisibleContrast * std::abs(mean_r))
        continue;
      blocks.judged(i, j) = 255;
      blocks.contrast(i, j) = std::sqrt(std::sqrt(var_l * var_r));
      // A view without any variation has lost the structure the other still shows.
      const double deviations = std::sqrt(var_l * var_r);
      blocks.correlation(i, j) = deviations > 0.0 ? covariance / deviations : 0.0;
    }
  return blocks;
}

double weighted_mismatch(const BlockCorrelation& blocks, const cv::Mat1d& weights,
                         const cv::Mat1d* added) {
  if (weights.size() != blocks.correlation.size() || (added && added->size() != weights.size()))
    throw std::invalid_argument("weighted_mismatch: the weights differ in size from the blocks");
  double sum = 0.0, total = 0.0;
  int judged = 0;
  for (int i = 0; i < weights.rows; ++i)
    for (int j = 0; j < weights.cols; ++j) {
      if (!blocks.judged(i, j) || weights(i, j) <= 0.0) continue;
      const double mismatch = 1.0 - blocks.correlation(i, j) + (added ? (*added)(i, j) : 0.0);
      sum += weights(i, j) * mismatch;
      total += weights(i, j);
      ++judged;
    }
  return judged >= kFewestBlocks ? sum / total : std::numeric_limits<double>::quiet_NaN();
}

cv::Mat1d light_change(const cv::Mat1f& clear_left, const cv::Mat1f& clear_right,
                       const cv::Mat1f& adverse_left, const cv::Mat1f& adverse_right,
                       const cv::Mat1f& ground_truth, const cv::Mat1b& mask) {
  for (const cv::Mat1f* view : {&clear_right, &adverse_left, &adverse_right})
    if (view->size() != clear_left.size())
      throw std::invalid_argument("light_change: the views differ in size");
  if (ground_truth.size() != clear_left.size() || mask.size() != clear_left.size())
    throw std::invalid_argument(
        "light_change: the ground truth or the mask differs in size from "
        "the views");
  // Per view: n, sum c, sum a, sum c^2, sum c a over the block's matches (c clear, a adverse).
  struct ViewSums {
    double c = 0.0, a = 0.0, c2 = 0.0, ca = 0.0;
    void add(double clear, double adverse) {
      c += clear;
      a += adverse;
      c2 += clear * clear;
      ca += clear * adverse;
    }
  };
  struct Sums {
    double n = 0.0;
    ViewSums left, right;
  };
  const cv::Size grid = block_grid(clear_left.size());
  std::vector<Sums> sums(grid.area());
  for_each_match(ground_truth, mask,
                 [&](std::size_t block, int v, int u, int x0, int x1, double w) {
                   Sums& s = sums[block];
                   s.n += 1.0;
                   s.left.add(clear_left(v, u), adverse_left(v, u));
                   s.right.add((1.0 - w) * clear_right(v, x0) + w * clear_right(v, x1),
                               (1.0 - w) * adverse_right(v, x0) + w * adverse_right(v, x1));
                 });
  cv::Mat1d change(grid, 0.0);
  for (int i = 0; i < grid.height; ++i)
    for (int j = 0; j < grid.width; ++j) {
      const Sums& s = sums[static_cast<std::size_t>(i) * grid.width + j];
      if (!enough_of(clear_left.size(), i, j, s.n)) continue;
      const double level = 0.5 * (s.left.c + s.right.c) / s.n;
      // The view's adverse light as an affine function of its clear light (least squares), at
      // the two views' common clear level; a block without clear structure only scales.
      const auto predicted = [&](const ViewSums& view) {
        const double mean_c = view.c / s.n, mean_a = view.a / s.n;
        const double variance = view.c2 / s.n - mean_c * mean_c;
        if (std::sqrt(std::max(0.0, variance)) <= kInvisibleContrast * std::abs(mean_c))
          return mean_c > 0.0 ? mean_a * level / mean_c : mean_a;
        const double gain = (view.ca / s.n - mean_c * mean_a) / variance;
        return mean_a + gain * (level - mean_c);
      };
      const double left = predicted(s.left), right = predicted(s.right);
      const double magnitude = 0.5 * (std::abs(left) + std::abs(right));
      if (magnitude > 0.0) change(i, j) = std::abs(left - right) / magnitude;
    }
  return change;
}

ConsistencyReference make_consistency_reference(const StereoScene& clear,
                                                const cv::Mat1f& ground_truth) {
  ConsistencyReference reference;
  reference.ground_truth = ground_truth;
  if (ground_truth.empty()) return reference;
  reference.mask = consistency_mask(ground_truth, clear.right_disparity);
  reference.pixels = static_cast<std::size_t>(cv::countNonZero(reference.mask));
  reference.clear_left = linear_luminance(clear.left);
  reference.clear_right = linear_luminance(clear.right);
  reference.clear =
      correlate_blocks(reference.clear_left, reference.clear_right, ground_truth, reference.mask);
  reference.clear_mismatch = weighted_mismatch(reference.clear, reference.clear.contrast);
  return reference;
}

ContentAgreement compare_content(const StereoScene& clear, const TranslatedPair& adverse) {
  ContentAgreement agreement;
  if (adverse.left_content.empty() || adverse.right_content.empty()) return agreement;
  const cv::Size size = adverse.left.size();
  require_content_size(adverse.left_content, size);
  require_content_size(adverse.right_content, size);
  if (adverse.left_off_surface.size() != size || adverse.right_off_surface.size() != size)
    throw std::invalid_argument(
        "score_consistency: a view with off-surface content has no "
        "off-surface mask of its size");
  ContentSums sums;
  look_for_content(adverse.left_off_surface, adverse.left_content, adverse.right_content,
                   clear.left_disparity, clear.right_disparity, -1.0, sums);
  look_for_content(adverse.right_off_surface, adverse.right_content, adverse.left_content,
                   clear.right_disparity, clear.left_disparity, +1.0, sums);
  agreement.pixels = (sums.pixels + 1) / 2;  // per view, as the surface's pixels are counted
  if (sums.pixels > 0)
    agreement.missing = static_cast<double>(sums.missing) / static_cast<double>(sums.pixels);
  return agreement;
}

ConsistencyScore score_consistency(const ConsistencyReference& reference, const StereoScene& clear,
                                   const TranslatedPair& adverse) {
  ConsistencyScore score;
  cv::Mat difference;
  cv::absdiff(adverse.left, clear.left, difference);
  const cv::Scalar mean = cv::mean(difference);
  score.left_change = (mean[0] + mean[1] + mean[2]) / 3.0;
  if (reference.mask.empty()) {
    score.score = score.pair_score = std::numeric_limits<double>::quiet_NaN();
    return score;
  }
  // Checked before anything is scored, so that bad content is an error whatever the surface.
  const ContentAgreement content = compare_content(clear, adverse);
  score.pixels = reference.pixels;
  cv::Mat1b mask = reference.mask;
  BlockCorrelation clear_blocks = reference.clear;
  if (!adverse.left_off_surface.empty() || !adverse.right_off_surface.empty()) {
    mask = on_surface(reference.mask, reference.ground_truth, adverse.left_off_surface,
                      adverse.right_off_surface);
    score.pixels = static_cast<std::size_t>(cv::countNonZero(mask));
    clear_blocks =
        correlate_blocks(reference.clear_left, reference.clear_right, reference.ground_truth, mask);
  }
  const cv::Mat1d& weights = clear_blocks.contrast;
  score.clear_mismatch = weighted_mismatch(clear_blocks, weights);
  const double floor = std::max(score.clear_mismatch, kMismatchFloor);
  const cv::Mat1f pair_left = linear_luminance(adverse.left);
  const cv::Mat1f pair_right = linear_luminance(adverse.right);
  const BlockCorrelation pair_blocks =
      correlate_blocks(pair_left, pair_right, reference.ground_truth, mask);
  const double pair_mismatch = weighted_mismatch(pair_blocks, weights);
  score.pair_score = pair_mismatch / floor;
  // The scene-attached part, or the pair itself for a translator that does not separate them.
  const bool separated = !adverse.scene_left.empty();
  const cv::Mat1f scene_left = separated ? linear_luminance(adverse.scene_left) : pair_left;
  const cv::Mat1f scene_right = separated ? linear_luminance(adverse.scene_right) : pair_right;
  const BlockCorrelation scene_blocks =
      separated ? correlate_blocks(scene_left, scene_right, reference.ground_truth, mask)
                : pair_blocks;
  score.adverse_mismatch = weighted_mismatch(scene_blocks, weights);
  score.score = score.adverse_mismatch / floor;
  score.content_missing = content.missing;
  score.content_pixels = content.pixels;
  // The view score's surface part: the scene-attached part's structure and its light.
  const cv::Mat1d light = light_change(reference.clear_left, reference.clear_right, scene_left,
                                       scene_right, reference.ground_truth, mask);
  score.view_score = view_score(weighted_mismatch(scene_blocks, weights, &light) / floor,
                                score.pixels, content, reference.clear_mismatch);
  return score;
}

double view_score(double surface_score, std::size_t surface_pixels, const ContentAgreement& content,
                  double clear_mismatch) {
  double sum = 0.0, pixels = 0.0;
  if (std::isfinite(surface_score) && surface_pixels > 0) {
    sum += static_cast<double>(surface_pixels) * surface_score;
    pixels += static_cast<double>(surface_pixels);
  }
  if (std::isfinite(content.missing) && content.pixels > 0 && std::isfinite(clear_mismatch)) {
    const double per_pixel = 1.0 + content.missing / std::max(clear_mismatch, kMismatchFloor);
    sum += static_cast<double>(content.pixels) * per_pixel;
    pixels += static_cast<double>(content.pixels);
  }
  return pixels > 0.0 ? sum / pixels : std::numeric_limits<double>::quiet_NaN();
}

ConsistencyScore score_consistency(const StereoScene& clear, const cv::Mat1f& ground_truth,
                                   const TranslatedPair& adverse) {
  return score_consistency(make_consistency_reference(clear, ground_truth), clear, adverse);
}

}  // namespace rose::translate
