#include "rose/train/training_state.h"

#include <string>

#include "rose/core/error.h"

namespace rose::train {

using nlohmann::json;

namespace {

constexpr const char* kRecipe = "recipe";
constexpr const char* kValidation = "validation";
constexpr const char* kStatus = "status";
constexpr const char* kLossScale = "loss_scale";

// The map under `key`, null when the record has none (or an empty one: nothing recorded).
const json* section(const json& training, const char* key, const std::filesystem::path& source) {
  if (!training.contains(key)) return nullptr;
  const json& value = training[key];
  if (!value.is_object())
    throw core::FileError(source,
                          std::string("its training record: '") + key + "' must be a map of keys");
  return value.empty() ? nullptr : &value;
}

}  // namespace

json to_json(const TrainingState& state) {
  json training = {{kRecipe, state.recipe},
                   {kValidation, state.validation ? to_json(*state.validation) : json::object()}};
  model::write_training_record(state.record, training);
  if (state.status) training[kStatus] = to_json(*state.status);
  if (state.loss_scale) training[kLossScale] = state.loss_scale->to_json();
  return training;
}

TrainingState training_state_from_json(const json& training, const json& config,
                                       const std::filesystem::path& source) {
  if (!training.is_object()) throw core::FileError(source, "its training record is not a map");
  TrainingState state;
  try {
    state.record = model::training_record_from_json(training, config);
  } catch (const model::NewerVersionError& error) {
    throw core::NewerFormatError(source, std::string("its training record: ") + error.what());
  } catch (const std::invalid_argument& error) {
    throw core::FileError(source, std::string("its training record: ") + error.what());
  }
  if (const json* recipe = section(training, kRecipe, source)) state.recipe = *recipe;
  if (const json* validation = section(training, kValidation, source))
    state.validation = validation_record_from_json(*validation, source);
  if (const json* status = section(training, kStatus, source))
    state.status = training_status_from_json(*status, source);
  if (const json* loss_scale = section(training, kLossScale, source)) {
    try {
      state.loss_scale = LossScale::from_json(*loss_scale);
    } catch (const std::invalid_argument& error) {
      throw core::FileError(source,
                            std::string("its training record: loss_scale: ") + error.what());
    }
  }
  return state;
}

TrainingState training_state_of(const model::Checkpoint& checkpoint,
                                const std::filesystem::path& source) {
  return training_state_from_json(checkpoint.training, checkpoint.config, source);
}

}  // namespace rose::train
