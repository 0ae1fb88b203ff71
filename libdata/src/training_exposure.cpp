#include "rose/data/training_exposure.h"

#include <algorithm>
#include <stdexcept>

#include "rose/data/stereo_sample.h"

namespace rose::data {

void TrainingExposure::add(const TrainingExposure& other) {
  samples.insert(other.samples.begin(), other.samples.end());
  for (const std::string& run : other.runs)
    if (std::find(runs.begin(), runs.end(), run) == runs.end()) runs.push_back(run);
}

nlohmann::json to_json(const TrainingExposure& exposure) {
  nlohmann::json samples = nlohmann::json::array();
  for (const std::uint64_t identity : exposure.samples)
    samples.push_back(identity_hex(identity));
  return {{"runs", exposure.runs}, {"samples", samples}};
}

TrainingExposure training_exposure_from_json(const nlohmann::json& json) {
  TrainingExposure exposure;
  if (json.is_null()) return exposure;
  if (!json.is_object() || !json.value("runs", nlohmann::json::array()).is_array() ||
      !json.value("samples", nlohmann::json::array()).is_array())
    throw std::invalid_argument("training exposure: an object of 'runs' and 'samples' lists");
  for (const nlohmann::json& run : json.value("runs", nlohmann::json::array()))
    exposure.runs.push_back(run.get<std::string>());
  for (const nlohmann::json& sample : json.value("samples", nlohmann::json::array()))
    exposure.samples.insert(parse_identity_hex(sample.get<std::string>()));
  return exposure;
}

}  // namespace rose::data
