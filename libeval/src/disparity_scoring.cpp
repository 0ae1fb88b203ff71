#include "rose/eval/disparity_scoring.h"

#include <cfloat>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rose/data/disparity_interpolation.h"

namespace rose::eval {

namespace {

constexpr std::size_t kBins = 2 * (kErrorThresholds.size() + 1);

// Unrolled by the index sequence: as a loop over the thresholds' array (which GCC keeps at -O2)
// this was a third of the scoring loop.
template <std::size_t... kIndex>
int thresholds_exceeded(double error, std::index_sequence<kIndex...>) {
  return (0 + ... + static_cast<int>(error > kErrorThresholds[kIndex]));
}

// A pixel's bin: how many thresholds its error exceeds (they are ascending, so that number says
// which ones) and whether it is a D1 outlier.
int bin_of(double error, float truth) {
  const int exceeded =
      thresholds_exceeded(error, std::make_index_sequence<kErrorThresholds.size()>{});
  const bool d1 = error > kD1AbsoluteThreshold && error > kD1RelativeThreshold * std::abs(truth);
  return 2 * exceeded + static_cast<int>(d1);
}

// Counts of one cell of pixels, as a histogram over (thresholds exceeded, D1 outlier).
struct Accumulator {
  double abs_error_sum = 0.0;
  std::array<std::int64_t, kBins> histogram{};

  void add(float value, float truth) {
    const double error = std::abs(static_cast<double>(value) - truth);
    abs_error_sum += error;
    ++histogram[static_cast<std::size_t>(bin_of(error, truth))];
  }

  void merge(const Accumulator& other) {
    abs_error_sum += other.abs_error_sum;
    for (std::size_t bin = 0; bin < kBins; ++bin) histogram[bin] += other.histogram[bin];
  }

  ErrorCounts counts() const {
    ErrorCounts result;
    result.abs_error_sum = abs_error_sum;
    for (std::size_t bin = 0; bin < kBins; ++bin) {
      const std::size_t exceeded = bin / 2;
      result.valid += histogram[bin];
      result.d1 += bin % 2 == 1 ? histogram[bin] : 0;
      // e > threshold i  <=>  more than i thresholds exceeded.
      for (std::size_t i = 0; i < exceeded; ++i) result.over[i] += histogram[bin];
    }
    return result;
  }
};

// What a pixel is, as the bits of its cell: which regions take it (kAllFamily: all, occ, fg, bg;
// kNocFamily: noc and its fg, bg) and whether it was predicted. The regions' counts are sums of
// cells, formed once per pair: adding each pixel to every region and scope it belongs to, up to
// a dozen accumulators, made this loop the benchmark's slowest part. Pixels that count nowhere
// go to a cell of their own, so that no step branches on them.
constexpr int kAllFamily = 1, kNocFamily = 2, kOccluded = 4, kForeground = 8, kPredicted = 16;
constexpr int kDiscarded = 32, kCellCount = 33;
constexpr int kBinBits = 4;  // a pixel's code: cell << kBinBits | bin
static_assert(kBins <= (1u << kBinBits));

enum class NocSource { kNone, kMap, kMask };

// The maps' rows at one y; a map the ground truth lacks is null.
struct Rows {
  const float* truth;
  const float* noc;
  const std::uint8_t* noc_mask;
  const std::uint8_t* objects;
  const float* predicted;
  const float* filled;  // null without interpolation
};

// A row classified: each pixel's code and error, then counted. The two passes keep the
// classification free of memory dependencies (four pixels at a time) and the counting free of
// classification.
struct ClassifiedRow {
  std::vector<std::int32_t> codes;
  std::vector<double> errors;
};

// The counts of one pair: histograms of codes and error sums per cell, four times over, so that
// neighbouring pixels, mostly of one cell and bin, do not wait on each other's additions; and the
// pixels counted a second time (against a separate noc map's other value).
struct PairCounts {
  static constexpr int kLanes = 4;
  std::array<std::array<std::int64_t, (kCellCount << kBinBits)>, kLanes> histograms{};
  std::array<std::array<double, kCellCount>, kLanes> error_sums{};
  std::array<Accumulator, kCellCount> again{};
  std::int64_t ground_truth_pixels = 0, predicted_pixels = 0;

  void count(const ClassifiedRow& row, int width) {
    for (int x = 0; x < width; ++x) {
      const int lane = x & (kLanes - 1);
      const std::int32_t code = row.codes[static_cast<std::size_t>(x)];
      ++histograms[lane][code];
      error_sums[lane][code >> kBinBits] += row.errors[static_cast<std::size_t>(x)];
    }
  }

  Accumulator cell(int index) const {
    Accumulator total = again[index];
    for (int lane = 0; lane < kLanes; ++lane) {
      total.abs_error_sum += error_sums[lane][index];
      for (std::size_t bin = 0; bin < kBins; ++bin)
        total.histogram[bin] += histograms[lane][(index << kBinBits) + static_cast<int>(bin)];
    }
    return total;
  }
};

// A pixel counted a second time, against a separate noc map's value where the map of all pixels
// has none or another one (as the devkit scores each file; they are the same values wherever
// both maps have one): rare.
template <bool kObjects>
void count_against_noc(const Rows& row, int x, float value, PairCounts& counts) {
  int kind = std::abs(row.predicted[x]) <= FLT_MAX ? kPredicted : 0;
  if constexpr (kObjects) kind |= row.objects[x] > 0 ? kForeground : 0;
  counts.again[kNocFamily | kind].add(value, row.noc[x]);
}

// One pixel of a row, by the same rules as the vector body below (the row's tail, and rows
// narrower than a vector).
template <NocSource kNoc, bool kObjects, bool kInterpolate>
void classify_pixel(const Rows& row, int x, float cap, ClassifiedRow& out, PairCounts& counts) {
  const auto scored = [cap](float value) { return value > 0.0f && value < cap; };
  const float truth = row.truth[x];
  const bool in_all = scored(truth);
  float noc_truth = truth;
  bool in_noc = false;
  if constexpr (kNoc == NocSource::kMap) {
    noc_truth = row.noc[x];
    in_noc = scored(noc_truth);
  } else if constexpr (kNoc == NocSource::kMask) {
    in_noc = in_all && row.noc_mask[x] == 255;
  }
  const float prediction = row.predicted[x];
  const bool predicted = std::abs(prediction) <= FLT_MAX;  // false for NaN and infinities
  float value = prediction;
  if constexpr (kInterpolate) {
    const float filled = row.filled[x];
    if (!predicted) value = std::abs(filled) <= FLT_MAX ? filled : kUnfilledDisparity;
  }
  counts.ground_truth_pixels += in_all;
  counts.predicted_pixels += in_all && predicted;
  const bool counted = kInterpolate || predicted;
  const bool same_noc = in_noc && noc_truth == truth;
  int cell = kAllFamily | (predicted ? kPredicted : 0);
  if constexpr (kObjects) cell |= row.objects[x] > 0 ? kForeground : 0;
  if constexpr (kNoc != NocSource::kNone) cell |= same_noc ? kNocFamily : (in_noc ? 0 : kOccluded);
  if (!(in_all && counted)) cell = kDiscarded;
  const double error = std::abs(static_cast<double>(value) - truth);
  out.codes[static_cast<std::size_t>(x)] = (cell << kBinBits) | bin_of(error, truth);
  out.errors[static_cast<std::size_t>(x)] = error;
  if (kNoc == NocSource::kMap && in_noc && !(in_all && same_noc) && counted)
    count_against_noc<kObjects>(row, x, value, counts);
}

// One row, four pixels at a time with OpenCV's universal intrinsics (SSE2 on any x86-64),
// errors and bins in double as classify_pixel computes them, so that both give the same codes.
template <NocSource kNoc, bool kObjects, bool kInterpolate>
void classify_row(const Rows& row, int width, float cap, ClassifiedRow& out, PairCounts& counts) {
  int x = 0;
#if CV_SIMD128 && CV_SIMD128_64F
  using namespace cv;
  const v_float32x4 zero = v_setzero_f32(), cap4 = v_setall_f32(cap),
                    largest = v_setall_f32(FLT_MAX), unfilled = v_setall_f32(kUnfilledDisparity);
  const v_int32x4 predicted_bit = v_setall_s32(kPredicted),
                  foreground_bit = v_setall_s32(kForeground), noc_bit = v_setall_s32(kNocFamily),
                  occluded_bit = v_setall_s32(kOccluded), discarded = v_setall_s32(kDiscarded),
                  all_bit = v_setall_s32(kAllFamily);
  const v_float64x2 d1_absolute = v_setall_f64(kD1AbsoluteThreshold),
                    d1_relative = v_setall_f64(kD1RelativeThreshold);
  v_int32x4 ground_truth = v_setzero_s32(), predicted_pixels = v_setzero_s32();
  // The bin of two errors: minus the thresholds exceeded (each true mask is -1), twice, minus D1.
  const auto bins = [&](const v_float64x2& error, const v_float64x2& truth) {
    v_int64x2 exceeded = v_setzero_s64();
    for (const double threshold : kErrorThresholds)
      exceeded += v_reinterpret_as_s64(error > v_setall_f64(threshold));
    const v_float64x2 d1 = (error > d1_absolute) & (error > d1_relative * v_abs(truth));
    return v_setzero_s64() - (exceeded + exceeded + v_reinterpret_as_s64(d1));
  };
  for (; x + 4 <= width; x += 4) {
    const v_float32x4 truth = v_load(row.truth + x);
    const v_int32x4 in_all = v_reinterpret_as_s32((truth > zero) & (truth < cap4));
    v_float32x4 noc_truth = truth;
    v_int32x4 in_noc = v_setzero_s32();
    if constexpr (kNoc == NocSource::kMap) {
      noc_truth = v_load(row.noc + x);
      in_noc = v_reinterpret_as_s32((noc_truth > zero) & (noc_truth < cap4));
    } else if constexpr (kNoc == NocSource::kMask) {
      in_noc =
          in_all & v_reinterpret_as_s32(v_load_expand_q(row.noc_mask + x) == v_setall_u32(255));
    }
    const v_float32x4 prediction = v_load(row.predicted + x);
    const v_float32x4 predicted_mask = v_abs(prediction) <= largest;
    const v_int32x4 predicted = v_reinterpret_as_s32(predicted_mask);
    v_float32x4 value = prediction;
    if constexpr (kInterpolate) {
      const v_float32x4 filled = v_load(row.filled + x);
      value = v_select(predicted_mask, prediction,
                       v_select(v_abs(filled) <= largest, filled, unfilled));
    }
    ground_truth += in_all;
    predicted_pixels += in_all & predicted;
    const v_int32x4 counted = kInterpolate ? in_all : (in_all & predicted);
    const v_int32x4 same_noc = in_noc & v_reinterpret_as_s32(noc_truth == truth);
    v_int32x4 kind = predicted & predicted_bit;
    if constexpr (kObjects)
      kind = kind | (v_reinterpret_as_s32(v_load_expand_q(row.objects + x) != v_setzero_u32()) &
                     foreground_bit);
    v_int32x4 cell = all_bit | kind;
    if constexpr (kNoc != NocSource::kNone)
      cell = cell | (same_noc & noc_bit) | (~in_noc & occluded_bit);
    cell = v_select(counted, cell, discarded);
    const v_float64x2 truth_low = v_cvt_f64(truth), truth_high = v_cvt_f64_high(truth);
    const v_float64x2 error_low = v_abs(v_cvt_f64(value) - truth_low),
                      error_high = v_abs(v_cvt_f64_high(value) - truth_high);
    const v_int32x4 bin = v_pack(bins(error_low, truth_low), bins(error_high, truth_high));
    v_store(out.codes.data() + x, v_shl<kBinBits>(cell) | bin);
    v_store(out.errors.data() + x, error_low);
    v_store(out.errors.data() + x + 2, error_high);
    if constexpr (kNoc == NocSource::kMap) {
      const v_int32x4 again = in_noc & ~(in_all & same_noc);
      if (const int lanes = v_signmask(kInterpolate ? again : (again & predicted)); lanes != 0) {
        float values[4];
        v_store(values, value);
        for (int lane = 0; lane < 4; ++lane)
          if (lanes & (1 << lane)) count_against_noc<kObjects>(row, x + lane, values[lane], counts);
      }
    }
  }
  counts.ground_truth_pixels -= v_reduce_sum(ground_truth);
  counts.predicted_pixels -= v_reduce_sum(predicted_pixels);
#endif
  for (; x < width; ++x) classify_pixel<kNoc, kObjects, kInterpolate>(row, x, cap, out, counts);
}

using RowClassifier = void (*)(const Rows&, int, float, ClassifiedRow&, PairCounts&);

template <NocSource kNoc, bool kObjects>
RowClassifier classifier_with(bool interpolate) {
  return interpolate ? classify_row<kNoc, kObjects, true> : classify_row<kNoc, kObjects, false>;
}

template <NocSource kNoc>
RowClassifier classifier(bool objects, bool interpolate) {
  return objects ? classifier_with<kNoc, true>(interpolate)
                 : classifier_with<kNoc, false>(interpolate);
}

// The float f for which v < f holds exactly where v < bound does, for every float v: a bound
// between two floats takes the upper one.
float exclusive_float_bound(double bound) {
  const auto nearest = static_cast<float>(bound);
  return static_cast<double>(nearest) < bound ? std::nextafter(nearest, INFINITY) : nearest;
}

void require_same_size(const cv::Mat& map, const cv::Mat& truth, const char* what) {
  if (map.empty() || map.size() == truth.size()) return;
  throw std::invalid_argument(std::string(what) + " is " + std::to_string(map.cols) + "x" +
                              std::to_string(map.rows) + " but the ground truth is " +
                              std::to_string(truth.cols) + "x" + std::to_string(truth.rows));
}

}  // namespace

SampleScore score_disparity(const GroundTruth& truth, const cv::Mat1f& prediction,
                            const ScoringOptions& options) {
  const cv::Mat1f& gt = truth.disparity;
  if (gt.empty()) throw std::invalid_argument("the sample has no ground-truth disparity");
  require_same_size(prediction, gt, "the prediction");
  if (prediction.empty()) throw std::invalid_argument("the prediction is empty");
  require_same_size(truth.disparity_noc, gt, "the non-occluded ground truth");
  require_same_size(truth.noc_mask, gt, "the non-occlusion mask");
  require_same_size(truth.object_map, gt, "the object map");

  // One buffer per thread, reused: a fresh map per pair would cost page faults on every pair.
  thread_local cv::Mat1f filled;
  if (options.interpolate) {
    prediction.copyTo(filled);
    data::interpolate_background(filled);
  }
  SampleScore score;

  const bool has_noc = !truth.disparity_noc.empty() || !truth.noc_mask.empty();
  const bool has_objects = !truth.object_map.empty();
  // Ground truth counts where it is a positive finite disparity below the cap: the devkit takes
  // d <= 0 as "no ground truth" (float maps can hold 0 or negative values for unknown). Two float
  // comparisons say it: NaN and infinities fail one of them.
  const float cap = exclusive_float_bound(options.max_disparity.value_or(INFINITY));
  const bool interpolate = options.interpolate;
  const RowClassifier classify_row =
      !truth.disparity_noc.empty()
          ? classifier<NocSource::kMap>(has_objects, interpolate)
          : (!truth.noc_mask.empty() ? classifier<NocSource::kMask>(has_objects, interpolate)
                                     : classifier<NocSource::kNone>(has_objects, interpolate));

  // Reused by each thread: the counts are some 80 kB.
  thread_local ClassifiedRow row;
  thread_local PairCounts counts;
  row.codes.resize(static_cast<std::size_t>(gt.cols));
  row.errors.resize(static_cast<std::size_t>(gt.cols));
  counts = PairCounts{};
  for (int y = 0; y < gt.rows; ++y) {
    const Rows rows{gt[y],
                    truth.disparity_noc.empty() ? nullptr : truth.disparity_noc[y],
                    truth.noc_mask.empty() ? nullptr : truth.noc_mask[y],
                    has_objects ? truth.object_map[y] : nullptr,
                    prediction[y],
                    interpolate ? filled[y] : nullptr};
    classify_row(rows, gt.cols, cap, row, counts);
    counts.count(row, gt.cols);
  }
  score.ground_truth_pixels = counts.ground_truth_pixels;
  score.predicted_pixels = counts.predicted_pixels;
  std::array<Accumulator, kCellCount> cells;
  for (int cell = 0; cell < kCellCount; ++cell)
    cells[static_cast<std::size_t>(cell)] = counts.cell(cell);

  for (const Scope scope : {Scope::kFilled, Scope::kEst}) {
    if (scope == Scope::kFilled && !interpolate) continue;
    // The sum of the cells whose bits include `required` and, of `either`, exactly `value`.
    const auto region = [&](int required, int either = 0, int value = 0) {
      Accumulator sum;
      for (int predicted = scope == Scope::kEst ? 1 : 0; predicted < 2; ++predicted)
        for (int bits = 0; bits < kPredicted; ++bits)
          if ((bits & required) == required && (bits & either) == value)
            sum.merge(cells[static_cast<std::size_t>(predicted * kPredicted + bits)]);
      return sum.counts();
    };
    score.at(scope, Region::kAll) = region(kAllFamily);
    if (has_noc) {
      score.at(scope, Region::kNoc) = region(kNocFamily);
      score.at(scope, Region::kOcc) = region(kAllFamily | kOccluded);
    }
    if (has_objects) {
      score.at(scope, Region::kForeground) = region(kAllFamily | kForeground);
      score.at(scope, Region::kBackground) = region(kAllFamily, kForeground, 0);
    }
    if (has_noc && has_objects) {
      score.at(scope, Region::kNocForeground) = region(kNocFamily | kForeground);
      score.at(scope, Region::kNocBackground) = region(kNocFamily, kForeground, 0);
    }
  }
  return score;
}

}  // namespace rose::eval
