#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core/version.hpp>

#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/data/street_scene.h"
#include "rose/eval/disparity_scoring.h"
#include "rose/eval/metrics.h"
#include "rose/eval/predictor_registry.h"
#include "test_support.h"

namespace rose::eval {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

PredictorOptions with_parameter(const std::string& key, const std::string& value) {
  PredictorOptions options;
  options.parameters[key] = value;
  return options;
}

PredictionInput input_of(const data::StreetSceneFrame& frame) {
  PredictionInput input;
  input.left = frame.left;
  input.right = frame.right;
  input.size = frame.left.size();
  input.calibration = frame.calibration;
  input.image_path = "training/image_2/000000_10.png";
  return input;
}

TEST(SgbmPredictor, BeatsAConstantDisparityOnTheStreetScene) {
  data::StreetSceneOptions options;
  options.width = 320;
  options.height = 128;
  auto sgbm = make_predictor("sgbm", PredictorOptions{{}, 64.0, "cpu"});
  ErrorCounts sgbm_counts, constant_counts;
  for (int frame_index = 0; frame_index < 2; ++frame_index) {
    const data::StreetSceneFrame frame = data::render_street_scene(options, frame_index);
    GroundTruth truth;
    truth.disparity = frame.disparity;
    const Prediction prediction = sgbm->predict(input_of(frame));
    ASSERT_EQ(prediction.disparity.size(), frame.left.size());
    sgbm_counts += *score_disparity(truth, prediction.disparity).at(Scope::kFilled, Region::kAll);
    // The best constant in the EPE sense: the median ground-truth disparity.
    std::vector<float> values;
    for (const float d : truth.disparity)
      if (std::isfinite(d)) values.push_back(d);
    std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2),
                     values.end());
    const cv::Mat1f constant(frame.left.size(), values[values.size() / 2]);
    constant_counts += *score_disparity(truth, constant).at(Scope::kFilled, Region::kAll);
  }
  const Metrics sgbm_metrics = metrics_of(sgbm_counts);
  const Metrics constant_metrics = metrics_of(constant_counts);
  EXPECT_LT(sgbm_metrics.epe, 0.25 * constant_metrics.epe);
  EXPECT_LT(sgbm_metrics.value("bad3"), 0.5 * constant_metrics.value("bad3"));
  EXPECT_LT(sgbm_metrics.value("bad3"), 25.0);
}

TEST(SgbmPredictor, RejectsUnknownAndInvalidParameters) {
  EXPECT_THROW(make_predictor("sgbm", with_parameter("blocksize", "5")), core::UsageError);
  EXPECT_THROW(make_predictor("sgbm", with_parameter("block_size", "4")), core::UsageError);
  EXPECT_THROW(make_predictor("sgbm", with_parameter("num_disparities", "100")), core::UsageError);
  EXPECT_NE(make_predictor("sgbm", with_parameter("block_size", "7"))->version(),
            make_predictor("sgbm")->version());
  // p2 must stay above p1, given or resolved from block_size (8·3·25 = 600 at the default).
  EXPECT_THROW(make_predictor("sgbm", with_parameter("p2", "600")), core::UsageError);
  EXPECT_NO_THROW(make_predictor("sgbm", with_parameter("p2", "601")));
  try {
    make_predictor("sgbm", with_parameter("p1", "-1"));
    FAIL() << "a negative p1 was taken";
  } catch (const core::UsageError& error) {
    EXPECT_NE(std::string(error.what()).find("sgbm: parameter p1"), std::string::npos)
        << error.what();
  }
}

// The version a benchmark records (and a rerun must match) holds the resolved penalties, so that
// p1 given as its default and left out are one benchmark.
TEST(SgbmPredictor, TheVersionRecordsTheResolvedParameters) {
  // As the toolkit wrote it before the parameters were a table, byte for byte.
  const nlohmann::json before = {{"opencv", CV_VERSION},
                                 {"num_disparities", 192},
                                 {"block_size", 5},
                                 {"p1", 600},
                                 {"p2", 2400},
                                 {"disp12_max_diff", 1},
                                 {"pre_filter_cap", 63},
                                 {"uniqueness_ratio", 10},
                                 {"speckle_window", 100},
                                 {"speckle_range", 2},
                                 {"mode", "3way"}};
  EXPECT_EQ(make_predictor("sgbm")->version(), before.dump());
  EXPECT_EQ(make_predictor("sgbm", with_parameter("p1", "600"))->version(),
            make_predictor("sgbm")->version());
}

TEST(DirectoryPredictor, FindsTheFileBySameNameOrStem) {
  TemporaryFolder folder;
  const cv::Mat1f map(6, 8, 3.5f);
  data::write_disparity(folder / "a/image_2/000000_10.pfm", map);
  data::write_disparity(folder / "a/image_2/000001_10.png", map);
  auto predictor = make_predictor("dir:" + folder.path().string());
  EXPECT_FALSE(predictor->needs_images());
  PredictionInput input;
  input.image_path = "a/image_2/000000_10.png";
  Prediction prediction = predictor->predict(input);
  EXPECT_EQ(prediction.source, (folder / "a/image_2/000000_10.pfm").string());
  EXPECT_FLOAT_EQ(prediction.disparity(2, 3), 3.5f);
  input.image_path = "a/image_2/000001_10.png";
  EXPECT_FLOAT_EQ(predictor->predict(input).disparity(0, 0), 3.5f);
}

TEST(DirectoryPredictor, AMissingPredictionNamesTheFileItLookedFor) {
  TemporaryFolder folder;
  auto predictor = make_predictor("dir:" + folder.path().string());
  PredictionInput input;
  input.image_path = "image_2/000007_10.png";
  try {
    predictor->predict(input);
    FAIL() << "expected an error";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder / "image_2/000007_10.png");
    EXPECT_NE(std::string(error.what()).find("no prediction file"), std::string::npos);
  }
  EXPECT_THROW(make_predictor("dir:" + (folder / "missing").string()), core::FileError);
}

TEST(PredictorRegistry, UnknownSpecsAreUsageErrors) {
  EXPECT_THROW(make_predictor("raft"), core::UsageError);
  EXPECT_THROW(make_predictor("dir:"), core::UsageError);
}

}  // namespace
}  // namespace rose::eval
