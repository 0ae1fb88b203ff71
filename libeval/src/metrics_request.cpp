#include "rose/eval/metrics_request.h"

#include <stdexcept>

#include "rose/core/common_options.h"
#include "rose/core/error.h"
#include "rose/data/disparity_io.h"

namespace rose::eval {

ScoringOptions MetricsRequest::scoring() const {
  ScoringOptions options;
  options.max_disparity = max_disp;
  options.interpolate = !no_interpolate;
  return options;
}

SampleScore MetricsRequest::score() const {
  GroundTruth truth;
  truth.disparity = data::read_disparity(ground_truth, data::DisparityOptions{ground_truth_scale});
  const cv::Mat1f predicted =
      data::read_disparity(prediction, data::DisparityOptions{prediction_scale});
  try {
    return score_disparity(truth, predicted, scoring());
  } catch (const std::invalid_argument& error) {
    throw core::FileError(prediction, error.what());
  }
}

const core::OptionTable<MetricsRequest>& metrics_request_options() {
  using Request = MetricsRequest;
  static const core::OptionTable<Request> table(
      "rose-bench metrics",
      {
          core::text_option("gt", &Request::ground_truth, "Ground-truth disparity file")
              .required_option(),
          core::text_option("pred", &Request::prediction, "Predicted disparity file")
              .required_option(),
          core::optional_positive_option("max_disp", &Request::max_disp,
                                         "Do not score GT disparities >= this"),
          core::positive_option("gt_scale", &Request::ground_truth_scale,
                                "Value of 1 px in a GT PNG"),
          core::positive_option("pred_scale", &Request::prediction_scale,
                                "Value of 1 px in a predicted PNG"),
          core::switch_option("no_interpolate", &Request::no_interpolate,
                              "Score only the predicted pixels"),
          core::json_output_option(&Request::json, "One JSON object on stdout"),
      });
  return table;
}

}  // namespace rose::eval
