#include "rose/eval/predict_request.h"

#include "rose/core/common_options.h"
#include "rose/core/setting_text.h"
#include "rose/eval/predictor_rows.h"

namespace rose::eval {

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
          core::optional_positive_option("max_disp", &Request::max_disp,
                                         "Top of the colour scale (default: the largest predicted "
                                         "disparity); also the predictor's search range hint"),
          predictor_parameter_option(&Request::params),
          core::forward_timeout_option(&Request::timeout),
          core::device_option(&Request::device, "neural predictors"),
          core::json_output_option(&Request::json, "One JSON object on stdout"),
          core::switch_option("force", &Request::force,
                              "Replace an earlier map (and picture) at --out (--color): never a "
                              "file where a dataset keeps its own, a catalog or a file of another "
                              "kind"),
      });
  return table;
}

}  // namespace rose::eval
