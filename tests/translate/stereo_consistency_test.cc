#include "rose/translate/stereo_consistency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <tuple>

#include "preset_weather.h"
#include "rose/core/procedural_noise.h"
#include "rose/data/street_scene.h"
#include "rose/translate/photometry.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {
namespace {

// What a per-view image translator without stereo awareness can do: move content by a different
// amount in each view.
class InconsistentTranslator : public Translator {
 public:
  std::string id() const override { return "inconsistent"; }
  std::string version() const override { return "test"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec&,
                           std::uint64_t seed) const override {
    core::SplitMix64 random(seed);
    // Opposite directions, so the views disagree by 4 to 10 px.
    auto shifted = [&](const cv::Mat& image, double direction) {
      const double dx = direction * random.uniform(2.0, 5.0);
      const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, 0);
      cv::Mat out;
      cv::warpAffine(image, out, shift, image.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
      return out;
    };
    TranslatedPair pair;
    pair.left = shifted(scene.left, 1.0);
    pair.right = shifted(scene.right, -1.0);
    return pair;
  }
};

// A 2-D rain overlay: the same streaks at the same pixels of both views, as if at infinite depth.
class OverlayTranslator : public Translator {
 public:
  std::string id() const override { return "overlay"; }
  std::string version() const override { return "test"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec&,
                           std::uint64_t seed) const override {
    core::SplitMix64 random(seed);
    cv::Mat streaks(scene.left.size(), CV_8UC1, cv::Scalar(0));
    for (int i = 0; i < 600; ++i) {
      const cv::Point top(static_cast<int>(random.uniform(0, scene.left.cols)),
                          static_cast<int>(random.uniform(0, scene.left.rows)));
      cv::line(streaks, top, top + cv::Point(2, 14), cv::Scalar(255), 2);
    }
    TranslatedPair pair;
    for (const auto& [in, out] :
         {std::pair{&scene.left, &pair.left}, {&scene.right, &pair.right}}) {
      *out = in->clone();
      out->setTo(cv::Scalar(230, 230, 230), streaks);
    }
    return pair;
  }
};

// Each view's light dimmed by its own factor, as a dark night with mismatched exposures would: the
// structure the views share is untouched.
class DimmingTranslator : public Translator {
 public:
  std::string id() const override { return "dimming"; }
  std::string version() const override { return "test"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec&,
                           std::uint64_t) const override {
    TranslatedPair pair;
    pair.scene_left = cv::Mat3f(srgb_to_linear(scene.left) * 0.02);
    pair.scene_right = cv::Mat3f(srgb_to_linear(scene.right) * 0.03);
    pair.left = linear_to_srgb(pair.scene_left);
    pair.right = linear_to_srgb(pair.scene_right);
    return pair;
  }
};

class StereoConsistencyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data::StreetSceneOptions options;
    options.width = 480;
    options.height = 144;
    frame_ = data::render_street_scene(options, 0);
    data::StereoFrame stereo;
    stereo.left = frame_.left;
    stereo.right = frame_.right;
    stereo.disparity = frame_.disparity;
    stereo.calibration = frame_.calibration;
    scene_ = make_stereo_scene(stereo);
  }

  double score(const Translator& translator, const std::string& weather, int severity = 0) {
    const WeatherSpec spec = testing::preset_weather(weather, severity);
    return score_consistency(scene_, frame_.disparity, translator.translate(scene_, spec, 17))
        .score;
  }

  data::StreetSceneFrame frame_;
  StereoScene scene_;
};

TEST_F(StereoConsistencyTest, PhysicsTranslatorsStayConsistentAShiftingOneDoesNot) {
  double worst_physics = 0.0;
  for (const char* weather : {"fog", "rain", "night"}) {
    const double s = score(*make_physics_translator(weather), weather);
    EXPECT_LE(s, 2.0) << weather;
    worst_physics = std::max(worst_physics, s);
  }
  const double inconsistent = score(InconsistentTranslator(), "identity");
  EXPECT_GT(inconsistent, 3.0 * worst_physics);
  // Rain drawn as a 2-D overlay puts every streak at infinite depth: it fails the bound that the
  // physics rain, whose streaks have their depth, keeps.
  EXPECT_GT(score(OverlayTranslator(), "identity"), 2.0);
  // The identity keeps the clear pair's mismatch: its score is 1 unless that is below the floor.
  const ConsistencyScore identity = score_consistency(
      scene_, frame_.disparity, make_physics_translator("identity")->translate(scene_, {}, 0));
  EXPECT_GT(identity.clear_mismatch, kMismatchFloor);
  EXPECT_EQ(identity.score, 1.0);
  EXPECT_EQ(identity.pair_score, identity.score);  // no per-view part
  EXPECT_EQ(identity.view_score, identity.score);  // no content, the same light
  EXPECT_TRUE(std::isnan(identity.content_missing));
  EXPECT_EQ(identity.left_change, 0.0);
  EXPECT_GT(identity.pixels, frame_.left.total() / 3);
}

TEST_F(StereoConsistencyTest, PerViewEffectsRaiseThePairScoreOnly) {
  // Heavy rain puts different drops on each lens and each camera draws its own noise: the pair as
  // written matches worse than its scene-attached part, and the two scores say so separately.
  // Far more drops than the preset has (300 per KITTI-size frame, 44 on this one a seventh of its
  // area), so that the per-view part is plain to see.
  const WeatherSpec spec =
      testing::preset_weather("rain", 5, {{"lens_drops", 300.0}, {"lens_drop_radius", 0.08}});
  const TranslatedPair pair = make_physics_translator("rain")->translate(scene_, spec, 17);
  const ConsistencyScore s = score_consistency(scene_, frame_.disparity, pair);
  EXPECT_LE(s.score, 2.0);
  EXPECT_GT(s.pair_score, 1.5 * s.score);
  // The wet road's reflections and the streaks are left out.
  ASSERT_FALSE(pair.left_off_surface.empty());
  EXPECT_GT(cv::countNonZero(pair.left_off_surface), 0);
  EXPECT_GT(cv::countNonZero(pair.right_off_surface), 0);
  EXPECT_LT(s.pixels, make_consistency_reference(scene_, frame_.disparity).pixels);
}

// camera_independent_views draws the weather once per view, as a translator that works on each
// view alone does: the left view stays the pair's, the right one is another draw. Fog's patches
// and night's lights then disagree on the surfaces, which `score` sees for night; rain's streaks
// and snow's flakes disagree in the pixels it leaves out as off the surface, and fog's patches
// only in the light of a patch, which it ignores. The view score sees all four: the consistent
// rendition stays near the clear pair, the independent one rises clearly (docs/weather.md has the
// figures).
TEST_F(StereoConsistencyTest, IndependentViewsDisagreeAsAPerViewTranslatorMakesThem) {
  for (const char* weather : {"fog", "rain", "night", "snow"}) {
    const auto translator = make_physics_translator(weather);
    const WeatherSpec shared = testing::preset_weather(weather);
    const WeatherSpec apart =
        testing::preset_weather(weather, 0, {{"camera_independent_views", 1}});
    EXPECT_EQ(shared.get("camera_independent_views"), 0.0) << weather;
    const TranslatedPair together = translator->translate(scene_, shared, 17);
    const TranslatedPair separate = translator->translate(scene_, apart, 17);
    EXPECT_EQ(cv::norm(together.left, separate.left, cv::NORM_INF), 0.0) << weather;
    EXPECT_GT(cv::norm(together.right, separate.right, cv::NORM_L1), 0.0) << weather;
    const ConsistencyScore consistent = score_consistency(scene_, frame_.disparity, together);
    const ConsistencyScore independent = score_consistency(scene_, frame_.disparity, separate);
    std::cout << weather << ": score " << consistent.score << " -> " << independent.score
              << ", pair " << consistent.pair_score << " -> " << independent.pair_score << ", view "
              << consistent.view_score << " -> " << independent.view_score << " (content missing "
              << consistent.content_missing << " -> " << independent.content_missing << ")\n";
    EXPECT_LT(consistent.view_score, 1.5) << weather;
    EXPECT_GT(consistent.view_score, 0.8) << weather;
    // Fog's per-view patches change a patch's light by a few per cent (40 m patches of +-30 %
    // density); every other weather's disagreement is of whole streaks, flakes and lamps.
    const double margin = std::string(weather) == "fog" ? 1.25 : 2.5;
    EXPECT_GT(independent.view_score, margin * consistent.view_score) << weather;
    if (std::string(weather) == "fog" || std::string(weather) == "night") {
      // Their surfaces disagree, which the other two scores see as well (night's lamps clearly).
      EXPECT_GT(independent.score, consistent.score) << weather;
      EXPECT_GT(independent.pair_score, consistent.pair_score) << weather;
    }
    if (std::string(weather) == "fog") {
      EXPECT_TRUE(std::isnan(consistent.content_missing));  // fog has no off-surface content
      continue;
    }
    // The content the translator draws once is found in the other view at its own disparity;
    // drawn apart, much of it is not.
    EXPECT_LT(consistent.content_missing, 0.01) << weather;
    EXPECT_GT(independent.content_missing, 0.1) << weather;
    EXPECT_GT(consistent.content_pixels, 1000u) << weather;
  }
}

// Content of the left view at one disparity, of the right view where the test puts it, over a
// textured clear pair: what the view score's content part judges.
class ContentAgreementTest : public StereoConsistencyTest {
 protected:
  // A streak 1 px wide and 6 rows long at `disparity` in each view's content (amount 0.2), the
  // right one `offset` px from the left one's match.
  TranslatedPair with_content(int offset, float disparity = 6.0f) const {
    TranslatedPair pair;
    pair.left = scene_.left.clone();
    pair.right = scene_.right.clone();
    for (auto [off, content, first] : {std::tuple{&pair.left_off_surface, &pair.left_content, 300},
                                       std::tuple{&pair.right_off_surface, &pair.right_content,
                                                  300 - static_cast<int>(disparity) + offset}}) {
      *off = cv::Mat1b(scene_.left.size(), std::uint8_t{0});
      content->disparity = cv::Mat1f(scene_.left.size(), std::numeric_limits<float>::quiet_NaN());
      content->amount = cv::Mat1f(scene_.left.size(), 0.0f);
      const cv::Rect streak(first, 10, 1, 6);
      (*off)(streak).setTo(255);
      content->disparity(streak).setTo(disparity);
      content->amount(streak).setTo(0.2f);
    }
    return pair;
  }
};

TEST_F(ContentAgreementTest, ContentIsFoundAtItsOwnDisparityOrMissing) {
  const ContentAgreement found = compare_content(scene_, with_content(0));
  EXPECT_EQ(found.missing, 0.0);
  EXPECT_EQ(found.pixels, 6u);
  // Two pixels off is outside the two the warp reads: none of either view's content is found.
  EXPECT_EQ(compare_content(scene_, with_content(2)).missing, 1.0);
  // Half its amount is still found (a particle's coverage varies a little with the rounding).
  TranslatedPair fainter = with_content(0);
  fainter.right_content.amount *= 0.6;
  EXPECT_EQ(compare_content(scene_, fainter).missing, 0.0);
  fainter.right_content.amount *= 0.5;
  EXPECT_GT(compare_content(scene_, fainter).missing, 0.4);  // the left's is missing now
  // The view score puts missing content in units of the clear pair's mismatch.
  const ConsistencyScore all_found = score_consistency(scene_, frame_.disparity, with_content(0));
  const ConsistencyScore all_missing = score_consistency(scene_, frame_.disparity, with_content(3));
  EXPECT_GT(all_missing.view_score, all_found.view_score);
  EXPECT_NEAR(all_found.view_score, 1.0, 0.01);
  EXPECT_EQ(all_found.score, all_missing.score);  // the off-surface pixels are out of `score`
}

TEST_F(ContentAgreementTest, ContentHiddenInTheOtherViewIsNotJudged) {
  // Content in front of the street: its match in the right view lies behind nothing and is
  // judged; behind a surface nearer than it, it is not.
  const ContentAgreement open = compare_content(scene_, with_content(2, 6.0f));
  EXPECT_GT(open.pixels, 0u);
  StereoScene wall = scene_;
  wall.right_disparity = cv::Mat1f(scene_.left.size(), 40.0f);  // a wall nearer than the content
  wall.left_disparity = cv::Mat1f(scene_.left.size(), 1.0f);
  const ContentAgreement hidden = compare_content(wall, with_content(2, 6.0f));
  EXPECT_EQ(hidden.pixels, 3u);  // the right view's 6 content pixels, seen from the left, per view
}

TEST_F(ContentAgreementTest, BadContentIsAnError) {
  TranslatedPair pair = with_content(0);
  pair.right_content.amount = cv::Mat1f(10, 10, 0.0f);
  EXPECT_THROW(compare_content(scene_, pair), std::invalid_argument);
  EXPECT_THROW(score_consistency(scene_, frame_.disparity, pair), std::invalid_argument);
  pair = with_content(0);
  pair.left_off_surface.release();
  EXPECT_THROW(compare_content(scene_, pair), std::invalid_argument);
}

TEST_F(StereoConsistencyTest, LightAndGainDoNotChangeTheScore) {
  // Fifty times less light, a different gain per view: the scene-attached part scores as the clear
  // pair does. The pair as written has lost most of its levels to 8 bits, and scores worse.
  const ConsistencyScore s =
      score_consistency(scene_, frame_.disparity, DimmingTranslator().translate(scene_, {}, 0));
  EXPECT_NEAR(s.score, 1.0, 1e-6);
  EXPECT_GT(s.pair_score, 1.2);
  // But the two views' light at the same patch now differs by 40 %, which a scene-attached
  // weather never does: the view score says so.
  EXPECT_GT(s.view_score, 5.0);
}

TEST_F(StereoConsistencyTest, OneThresholdMeansTheSameInEveryWeatherAndSeverity) {
  // Fog and night lower the contrast by orders of magnitude from severity 1 to 5; the score of
  // their scene-attached part stays near the clear pair's all the same, as the other weathers'.
  for (const char* weather : {"fog", "rain", "night", "snow"})
    for (int severity = 1; severity <= 5; ++severity) {
      const ConsistencyScore s =
          score_consistency(scene_, frame_.disparity,
                            make_physics_translator(weather)->translate(
                                scene_, testing::preset_weather(weather, severity), 17));
      std::cout << weather << " " << severity << ": " << s.score << ", view " << s.view_score
                << "\n";
      EXPECT_GT(s.score, 0.8) << weather << " " << severity;
      EXPECT_LT(s.score, 1.5) << weather << " " << severity;
      // The view score, off-surface content and light included, too.
      EXPECT_GT(s.view_score, 0.8) << weather << " " << severity;
      EXPECT_LT(s.view_score, 1.5) << weather << " " << severity;
    }
}

TEST_F(StereoConsistencyTest, NoGroundTruthMeansNoScore) {
  const ConsistencyScore s = score_consistency(
      scene_, cv::Mat1f(), make_physics_translator("identity")->translate(scene_, {}, 0));
  EXPECT_TRUE(std::isnan(s.score));
  EXPECT_TRUE(std::isnan(s.view_score));
  EXPECT_EQ(s.pixels, 0u);
  // Nor with content but no GT: the clear pair's mismatch, the score's unit, is unknown.
  const TranslatedPair rain =
      make_physics_translator("rain")->translate(scene_, testing::preset_weather("rain"), 17);
  EXPECT_TRUE(std::isnan(score_consistency(scene_, cv::Mat1f(), rain).view_score));
}

}  // namespace
}  // namespace rose::translate
