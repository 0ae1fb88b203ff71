#include "rose/data/training_exposure.h"

#include <algorithm>
#include <stdexcept>

#include "rose/data/sample_inspection.h"
#include "rose/data/stereo_sample.h"

namespace rose::data {

void TrainingExposure::add(const TrainingExposure& other) {
  frames.insert(other.frames.begin(), other.frames.end());
  file_heads.insert(other.file_heads.begin(), other.file_heads.end());
  for (const std::string& run : other.runs)
    if (std::find(runs.begin(), runs.end(), run) == runs.end()) runs.push_back(run);
}

bool saw_frame(const TrainingExposure& exposure, std::uint64_t identity,
               const std::filesystem::path& root, const StereoSample& sample) {
  if (exposure.frames.count(identity)) return true;
  return !exposure.file_heads.empty() &&
         exposure.file_heads.count(file_head_identity(root, sample)) > 0;
}

namespace {

nlohmann::json hex_list(const std::set<std::uint64_t>& identities) {
  nlohmann::json list = nlohmann::json::array();
  for (const std::uint64_t identity : identities) list.push_back(identity_hex(identity));
  return list;
}

void read_hex_list(const nlohmann::json& json, const char* key, std::set<std::uint64_t>& into) {
  for (const nlohmann::json& item : json.value(key, nlohmann::json::array()))
    into.insert(parse_identity_hex(item.get<std::string>()));
}

}  // namespace

nlohmann::json to_json(const TrainingExposure& exposure) {
  nlohmann::json json = {{"runs", exposure.runs}, {"frames", hex_list(exposure.frames)}};
  if (!exposure.file_heads.empty()) json["samples"] = hex_list(exposure.file_heads);
  return json;
}

TrainingExposure training_exposure_from_json(const nlohmann::json& json) {
  TrainingExposure exposure;
  if (json.is_null()) return exposure;
  if (!json.is_object())
    throw std::invalid_argument("training exposure: an object of 'runs' and 'frames' lists");
  for (const char* key : {"runs", "frames", "samples"})
    if (!json.value(key, nlohmann::json::array()).is_array())
      throw std::invalid_argument(std::string("training exposure: '") + key + "' must be a list");
  for (const nlohmann::json& run : json.value("runs", nlohmann::json::array()))
    exposure.runs.push_back(run.get<std::string>());
  read_hex_list(json, "frames", exposure.frames);
  read_hex_list(json, "samples", exposure.file_heads);
  return exposure;
}

}  // namespace rose::data
