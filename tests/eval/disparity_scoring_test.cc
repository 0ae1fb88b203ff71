// Scoring against hand-computed cases: strict thresholds, the D1 rule at its boundaries, the
// devkit's hole filling (row and column rules), all-invalid predictions, regions and max disparity;
// and against the definitions applied region by region, pixel by pixel, on random maps.

#include "rose/eval/disparity_scoring.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rose/data/disparity_interpolation.h"

namespace rose::eval {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

GroundTruth truth_of(const cv::Mat1f& disparity) {
  GroundTruth truth;
  truth.disparity = disparity;
  return truth;
}

const ErrorCounts& all_of(const SampleScore& score, Scope scope = Scope::kFilled) {
  return *score.at(scope, Region::kAll);
}

TEST(DisparityScoring, ThresholdsAreStrict) {
  // Errors 0.5, 1, 2, 3, 4, 5 exactly: none exceeds its own threshold.
  const cv::Mat1f truth = (cv::Mat1f(1, 6) << 10, 10, 10, 10, 10, 10);
  const cv::Mat1f prediction = (cv::Mat1f(1, 6) << 10.5f, 11, 12, 13, 14, 15);
  const ErrorCounts counts = all_of(score_disparity(truth_of(truth), prediction));
  EXPECT_EQ(counts.valid, 6);
  EXPECT_DOUBLE_EQ(counts.abs_error_sum, 0.5 + 1 + 2 + 3 + 4 + 5);
  // e > 0.5: the five larger errors; e > 1: four; ... e > 5: none.
  EXPECT_EQ(counts.over[0], 5);
  EXPECT_EQ(counts.over[1], 4);
  EXPECT_EQ(counts.over[2], 3);
  EXPECT_EQ(counts.over[3], 2);
  EXPECT_EQ(counts.over[4], 1);
  EXPECT_EQ(counts.over[5], 0);
}

TEST(DisparityScoring, D1NeedsBothStrictConditions) {
  const cv::Mat1f truth = (cv::Mat1f(1, 5) << 100, 100, 10, 10, 40);
  // Errors: 5 on 100 is not > 5% of it (equal); 5.5 on 100 is both; 3 on 10 is not > 3;
  // 3.5 on 10 and 3.5 on 40 are both.
  const cv::Mat1f prediction = (cv::Mat1f(1, 5) << 105, 105.5f, 13, 13.5f, 36.5f);
  const ErrorCounts counts = all_of(score_disparity(truth_of(truth), prediction));
  EXPECT_EQ(counts.d1, 3);
  // bad3 counts e > 3 alone: 5, 5.5, 3.5, 3.5 (not the exact 3).
  EXPECT_EQ(counts.over[3], 4);

  // Large disparities: 4 px on 100 is > 3 px but not > 5 px (5%), so it is bad3 and not D1.
  const cv::Mat1f far_truth = (cv::Mat1f(1, 1) << 100);
  const cv::Mat1f far_prediction = (cv::Mat1f(1, 1) << 104);
  const ErrorCounts far = all_of(score_disparity(truth_of(far_truth), far_prediction));
  EXPECT_EQ(far.over[3], 1);
  EXPECT_EQ(far.d1, 0);
}

TEST(DisparityScoring, HolesInsideARowTakeTheSmallerNeighbour) {
  const cv::Mat1f truth(1, 6, 5.0f);
  // Interior run between 7 and 9 -> 7; leading hole copies 8 (first valid); trailing copies 9.
  const cv::Mat1f prediction = (cv::Mat1f(1, 6) << kNaN, 8, 7, kNaN, kNaN, 9);
  const SampleScore score = score_disparity(truth_of(truth), prediction);
  // Filled: 8, 8, 7, 7, 7, 9 -> errors 3, 3, 2, 2, 2, 4.
  EXPECT_DOUBLE_EQ(all_of(score).abs_error_sum, 16.0);
  // Est: only the three predicted pixels, errors 3, 2, 4.
  EXPECT_EQ(all_of(score, Scope::kEst).valid, 3);
  EXPECT_DOUBLE_EQ(all_of(score, Scope::kEst).abs_error_sum, 9.0);
  EXPECT_EQ(score.ground_truth_pixels, 6);
  EXPECT_EQ(score.predicted_pixels, 3);
}

TEST(DisparityScoring, EmptyRowsAreFilledOnlyAboveTheFirstAndBelowTheLastValidRow) {
  // Rows 0, 2 and 4 have no prediction; rows 1 and 3 do.
  const cv::Mat1f truth(5, 2, 10.0f);
  cv::Mat1f prediction(5, 2, kNaN);
  prediction(1, 0) = prediction(1, 1) = 12;
  prediction(3, 0) = prediction(3, 1) = 11;
  const SampleScore score = score_disparity(truth_of(truth), prediction);
  // Row 0 copies row 1 (12: error 2), row 4 copies row 3 (11: error 1); row 2 between them stays
  // unfilled and is scored as the devkit's -1 (error 11).
  const double expected = 2 * (2 + 2 + 11 + 1 + 1);
  EXPECT_DOUBLE_EQ(all_of(score).abs_error_sum, expected);
}

TEST(DisparityScoring, AnAllInvalidPredictionScoresAsMinusOneAndHasNoEstimate) {
  const cv::Mat1f truth = (cv::Mat1f(2, 2) << 4, 8, kNaN, 2);
  const cv::Mat1f prediction(2, 2, kNaN);
  const SampleScore score = score_disparity(truth_of(truth), prediction);
  EXPECT_EQ(all_of(score).valid, 3);
  EXPECT_DOUBLE_EQ(all_of(score).abs_error_sum, 5 + 9 + 3);
  EXPECT_EQ(all_of(score, Scope::kEst).valid, 0);
  EXPECT_EQ(score.predicted_pixels, 0);
}

TEST(DisparityScoring, WithoutInterpolationOnlyPredictedPixelsCount) {
  const cv::Mat1f truth(1, 4, 10.0f);
  const cv::Mat1f prediction = (cv::Mat1f(1, 4) << 10, kNaN, 14, kNaN);
  const SampleScore score = score_disparity(truth_of(truth), prediction, {std::nullopt, false});
  EXPECT_FALSE(score.at(Scope::kFilled, Region::kAll).has_value());
  EXPECT_EQ(all_of(score, Scope::kEst).valid, 2);
  EXPECT_EQ(all_of(score, Scope::kEst).over[3], 1);
  EXPECT_EQ(score.ground_truth_pixels, 4);
}

TEST(DisparityScoring, MaxDisparityMasksLargeGroundTruth) {
  const cv::Mat1f truth = (cv::Mat1f(1, 3) << 10, 191.9f, 192);
  const cv::Mat1f prediction = (cv::Mat1f(1, 3) << 10, 180, 0);
  const ErrorCounts counts = all_of(score_disparity(truth_of(truth), prediction, {192.0, true}));
  EXPECT_EQ(counts.valid, 2);
  EXPECT_EQ(counts.over[5], 1);
}

TEST(DisparityScoring, ACapBetweenTwoFloatsComparesAsTheDoubleItIs) {
  // 10.3 is no float: the float nearest to it lies above it and is not below the cap; the one
  // below it is. Infinity and NaN never count, whatever the cap.
  const float above = static_cast<float>(10.3), below = std::nextafter(above, 0.0f);
  ASSERT_GT(static_cast<double>(above), 10.3);
  const cv::Mat1f truth = (cv::Mat1f(1, 4) << below, above, INFINITY, kNaN);
  const cv::Mat1f prediction = (cv::Mat1f(1, 4) << 10, 10, 10, 10);
  EXPECT_EQ(all_of(score_disparity(truth_of(truth), prediction, {10.3, true})).valid, 1);
  EXPECT_EQ(all_of(score_disparity(truth_of(truth), prediction, {std::nullopt, true})).valid, 2);
  EXPECT_EQ(all_of(score_disparity(truth_of(truth), prediction, {1e300, true})).valid, 2);
}

TEST(DisparityScoring, RegionsFollowTheNocMapAndTheObjectMap) {
  GroundTruth truth;
  truth.disparity = (cv::Mat1f(1, 4) << 10, 10, 10, 10);
  truth.disparity_noc = (cv::Mat1f(1, 4) << 10, 10, kNaN, kNaN);  // pixels 2, 3 occluded
  truth.object_map = (cv::Mat1b(1, 4) << 0, 1, 0, 1);
  const cv::Mat1f prediction = (cv::Mat1f(1, 4) << 10, 20, 10, 20);  // errors 0, 10, 0, 10
  const SampleScore score = score_disparity(truth, prediction);
  const auto region = [&](Region r) { return *score.at(Scope::kFilled, r); };
  EXPECT_EQ(region(Region::kAll).valid, 4);
  EXPECT_EQ(region(Region::kNoc).valid, 2);
  EXPECT_EQ(region(Region::kOcc).valid, 2);
  EXPECT_EQ(region(Region::kForeground).valid, 2);
  EXPECT_DOUBLE_EQ(region(Region::kForeground).abs_error_sum, 20.0);
  EXPECT_DOUBLE_EQ(region(Region::kBackground).abs_error_sum, 0.0);
  EXPECT_EQ(region(Region::kNocForeground).valid, 1);
  EXPECT_EQ(region(Region::kNocBackground).valid, 1);
}

TEST(DisparityScoring, ANocMaskDefinesNocWhenThereIsNoNocMap) {
  GroundTruth truth;
  truth.disparity = (cv::Mat1f(1, 3) << 10, 10, 10);
  truth.noc_mask = (cv::Mat1b(1, 3) << 255, 0, 255);
  const SampleScore score = score_disparity(truth, cv::Mat1f(1, 3, 10.0f));
  EXPECT_EQ(score.at(Scope::kFilled, Region::kNoc)->valid, 2);
  EXPECT_EQ(score.at(Scope::kFilled, Region::kOcc)->valid, 1);
  EXPECT_FALSE(score.at(Scope::kFilled, Region::kForeground).has_value());
}

// The definitions, region by region and pixel by pixel, without any of the scoring's shortcuts.
SampleScore score_by_definition(const GroundTruth& truth, const cv::Mat1f& prediction,
                                const ScoringOptions& options) {
  const double cap = options.max_disparity.value_or(INFINITY);
  const auto scored = [cap](float value) { return value > 0.0f && value < cap; };
  cv::Mat1f filled = prediction.clone();
  data::interpolate_background(filled);
  const bool has_noc = !truth.disparity_noc.empty() || !truth.noc_mask.empty();
  const bool has_objects = !truth.object_map.empty();
  SampleScore score;
  for (const Scope scope : {Scope::kFilled, Scope::kEst}) {
    if (scope == Scope::kFilled && !options.interpolate) continue;
    for (int r = 0; r < kRegionCount; ++r) {
      const auto region = static_cast<Region>(r);
      const bool noc_family = region == Region::kNoc || region == Region::kNocForeground ||
                              region == Region::kNocBackground;
      const bool needs_noc = noc_family || region == Region::kOcc;
      const bool needs_objects = region == Region::kForeground || region == Region::kBackground ||
                                 region == Region::kNocForeground ||
                                 region == Region::kNocBackground;
      if ((needs_noc && !has_noc) || (needs_objects && !has_objects)) continue;
      ErrorCounts counts;
      for (int y = 0; y < truth.disparity.rows; ++y)
        for (int x = 0; x < truth.disparity.cols; ++x) {
          const float all_truth = truth.disparity(y, x);
          const bool in_all = scored(all_truth);
          bool in_noc = false;
          float noc_truth = all_truth;
          if (!truth.disparity_noc.empty()) {
            noc_truth = truth.disparity_noc(y, x);
            in_noc = scored(noc_truth);
          } else if (!truth.noc_mask.empty()) {
            in_noc = in_all && truth.noc_mask(y, x) == 255;
          }
          const bool foreground = has_objects && truth.object_map(y, x) > 0;
          bool member = noc_family ? in_noc : in_all;
          if (region == Region::kOcc) member = in_all && !in_noc;
          if (region == Region::kForeground || region == Region::kNocForeground)
            member = member && foreground;
          if (region == Region::kBackground || region == Region::kNocBackground)
            member = member && !foreground;
          const bool predicted = std::isfinite(prediction(y, x));
          if (!member || (scope == Scope::kEst && !predicted)) continue;
          const float value = predicted                     ? prediction(y, x)
                              : std::isfinite(filled(y, x)) ? filled(y, x)
                                                            : kUnfilledDisparity;
          const double reference = noc_family ? noc_truth : all_truth;
          const double error = std::abs(static_cast<double>(value) - reference);
          ++counts.valid;
          counts.abs_error_sum += error;
          for (std::size_t i = 0; i < kErrorThresholds.size(); ++i)
            counts.over[i] += error > kErrorThresholds[i];
          counts.d1 += error > kD1AbsoluteThreshold && error > kD1RelativeThreshold * reference;
        }
      score.at(scope, region) = counts;
    }
  }
  return score;
}

TEST(DisparityScoring, RandomMapsScoreAsTheDefinitionsSayRegionByRegion) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  const int rows = 37, cols = 61;
  for (int trial = 0; trial < 24; ++trial) {
    GroundTruth truth;
    truth.disparity.create(rows, cols);
    cv::Mat1f noc(rows, cols), prediction(rows, cols);
    cv::Mat1b mask(rows, cols), objects(rows, cols);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x) {
        const float u = uniform(random);
        // Valid GT, and the values the devkit takes for none: NaN, 0, negative, infinite; some
        // above the cap.
        float& gt = truth.disparity(y, x);
        gt = u < 0.6f    ? 0.5f + 250.0f * uniform(random)
             : u < 0.7f  ? std::numeric_limits<float>::quiet_NaN()
             : u < 0.8f  ? 0.0f
             : u < 0.85f ? -3.0f
             : u < 0.9f  ? std::numeric_limits<float>::infinity()
                         : 200.0f + 50.0f * uniform(random);
        const float v = uniform(random);
        // The noc map: mostly GT or none, sometimes another value or where GT has none.
        noc(y, x) = v < 0.6f ? gt : v < 0.8f ? kNaN : v < 0.9f ? gt + 0.75f : 40.0f;
        mask(y, x) = uniform(random) < 0.7f ? 255 : (uniform(random) < 0.5f ? 0 : 128);
        objects(y, x) = static_cast<std::uint8_t>(uniform(random) < 0.6f ? 0 : 1 + trial % 3);
        // Errors around every threshold, holes, infinities, and whole rows without a value.
        const float w = uniform(random);
        const float base = std::isfinite(gt) ? gt : 30.0f;
        prediction(y, x) = w < 0.1f    ? kNaN
                           : w < 0.12f ? std::numeric_limits<float>::infinity()
                                       : base + 12.0f * (uniform(random) - 0.5f);
      }
    for (int y = 0; y < rows; ++y)
      if ((y + trial) % 11 == 0) prediction.row(y).setTo(kNaN);
    if (trial % 3 == 1) truth.disparity_noc = noc;
    if (trial % 3 == 2) truth.noc_mask = mask;
    if (trial % 2 == 1) truth.object_map = objects;
    ScoringOptions options;
    options.interpolate = trial % 4 < 2;
    if (trial % 8 >= 4) options.max_disparity = 192.0;
    const SampleScore expected = score_by_definition(truth, prediction, options);
    const SampleScore actual = score_disparity(truth, prediction, options);
    for (const Scope scope : {Scope::kFilled, Scope::kEst})
      for (int r = 0; r < kRegionCount; ++r) {
        const auto region = static_cast<Region>(r);
        const std::string what = "trial " + std::to_string(trial) + ", " + scope_name(scope) +
                                 ", " + region_name(region);
        ASSERT_EQ(expected.at(scope, region).has_value(), actual.at(scope, region).has_value())
            << what;
        if (!expected.at(scope, region)) continue;
        const ErrorCounts& want = *expected.at(scope, region);
        const ErrorCounts& got = *actual.at(scope, region);
        EXPECT_EQ(got.valid, want.valid) << what;
        EXPECT_NEAR(got.abs_error_sum, want.abs_error_sum, 1e-9 * (1.0 + want.abs_error_sum))
            << what;
        for (std::size_t i = 0; i < kErrorThresholds.size(); ++i)
          EXPECT_EQ(got.over[i], want.over[i]) << what << ", threshold " << i;
        EXPECT_EQ(got.d1, want.d1) << what;
      }
    std::int64_t ground_truth_pixels = 0;
    for (const float value : truth.disparity)
      ground_truth_pixels += value > 0.0f && value < options.max_disparity.value_or(INFINITY);
    EXPECT_EQ(actual.ground_truth_pixels, ground_truth_pixels) << "trial " << trial;
    EXPECT_EQ(actual.predicted_pixels, expected.at(Scope::kEst, Region::kAll)->valid)
        << "trial " << trial;
  }
}

TEST(DisparityScoring, APredictionOfAnotherSizeIsRejected) {
  const cv::Mat1f truth(4, 6, 10.0f);
  try {
    score_disparity(truth_of(truth), cv::Mat1f(4, 5, 10.0f));
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("5x4"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("6x4"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace rose::eval
