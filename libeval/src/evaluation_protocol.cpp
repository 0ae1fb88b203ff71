#include "rose/eval/evaluation_protocol.h"

#include <nlohmann/json.hpp>

#include "recorded_options.h"
#include "rose/core/json_text.h"
#include "rose/core/limits.h"
#include "rose/core/setting_text.h"
#include "rose/eval/predictor_parameters.h"
#include "rose/eval/run_results.h"
#include "rose/eval/summary_table.h"

namespace rose::eval {

namespace {

std::optional<int> recorded_integer(const nlohmann::json& parameters, const char* key,
                                    int fallback) {
  if (!parameters.is_object() || !parameters.contains(key)) return fallback;
  const nlohmann::json& value = parameters[key];
  if (value.is_number_integer()) return value.get<int>();
  return value.is_string() ? core::whole_number<int>(value.get<std::string>()).value_or(fallback)
                           : fallback;
}

}  // namespace

std::string EvaluationProtocol::describe() const {
  std::string text =
      max_disparity ? "max disparity " + format_number(*max_disparity, 0) : "no disparity cap";
  if (iterations) text += ", " + std::to_string(*iterations) + " iterations";
  if (padding) text += ", padded to a multiple of " + std::to_string(*padding);
  text += ", " + (resolution.empty() ? std::string("images as indexed") : resolution);
  return text;
}

bool scored_alike(const EvaluationProtocol& a, const EvaluationProtocol& b) {
  const auto agree = [](const std::optional<int>& x, const std::optional<int>& y) {
    return !x || !y || *x == *y;
  };
  return a.max_disparity == b.max_disparity && a.resolution == b.resolution &&
         agree(a.iterations, b.iterations) && agree(a.padding, b.padding);
}

bool is_network_predictor(const std::string& predictor_spec) {
  return predictor_spec.rfind("rose:", 0) == 0 || predictor_spec.rfind("raft-stereo:", 0) == 0;
}

void apply_protocol(const EvaluationProtocol& suite, const std::string& predictor_spec,
                    std::map<std::string, std::string>& parameters) {
  if (!is_network_predictor(predictor_spec)) return;
  if (suite.iterations) parameters.emplace(kIterationsParameter, std::to_string(*suite.iterations));
  if (suite.padding) parameters.emplace(kPaddingParameter, std::to_string(*suite.padding));
}

EvaluationProtocol run_protocol(const RunResults& run) {
  EvaluationProtocol protocol;
  protocol.max_disparity = run.max_disparity;
  const nlohmann::json options = recorded::parse(run.benchmark.options_json);
  if (is_network_predictor(run.benchmark.predictor)) {
    const nlohmann::json parameters = recorded::predictor_parameters(options);
    const NetworkParameters defaults;
    protocol.iterations = recorded_integer(parameters, kIterationsParameter, defaults.iterations);
    protocol.padding = recorded_integer(parameters, kPaddingParameter, defaults.padding);
  }
  protocol.resolution = recorded::suite_resolution(options);
  return protocol;
}

}  // namespace rose::eval
