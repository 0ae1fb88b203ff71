#include "rose/eval/predict_request.h"

#include "rose/core/common_options.h"
#include "rose/core/setting_text.h"
#include "rose/eval/predictor_rows.h"

namespace rose::eval {

namespace {

// --max-disp, a positive number; none where it is not given.
core::Option<PredictRequest> max_disparity_row() {
  core::Option<PredictRequest> row = core::make_option<PredictRequest>(
      "max_disp",
      "Top of the colour scale (default: the largest predicted disparity); also the predictor's "
      "search range hint",
      core::OptionForm::kValue,
      [](core::SettingsReader& from, PredictRequest& into) {
        into.max_disp = from.positive<double>("max_disp", 1.0);
      },
      [](const PredictRequest& request) {
        return request.max_disp ? nlohmann::json(*request.max_disp) : nlohmann::json();
      });
  row.value_name = "NUMBER";
  return row;
}

}  // namespace

PredictorOptions PredictRequest::predictor_options() const {
  PredictorOptions options;
  options.parameters = core::parse_assignments(params, "--param");
  options.max_disparity = max_disp;
  options.device = device;
  options.forward_limit_s = timeout;
  return options;
}

const core::OptionTable<PredictRequest>& predict_request_options() {
  using Request = PredictRequest;
  static const core::OptionTable<Request> table(
      "rose-bench predict",
      {
          predictor_spec_option(&Request::predictor),
          core::text_option("left", &Request::left, "Left image").required_option(),
          core::text_option("right", &Request::right, "Right image").required_option(),
          core::text_option("out", &Request::out, "Disparity map to write (.pfm, .npy or .png)")
              .required_option(),
          core::text_option("color", &Request::color, "Also write the disparity coloured (.png)"),
          max_disparity_row(),
          predictor_parameter_option(&Request::params),
          core::forward_timeout_option(&Request::timeout),
          core::device_option(&Request::device, "neural predictors"),
          core::switch_option("json", &Request::json, "One JSON object on stdout"),
          core::switch_option("force", &Request::force,
                              "Replace an earlier map (and picture) at --out (--color): never a "
                              "file where a dataset keeps its own, a catalog or a file of another "
                              "kind"),
      });
  return table;
}

}  // namespace rose::eval
