#include "parameter_reader.h"

#include <vector>

#include "rose/core/error.h"

namespace rose::eval {

ParameterReader::ParameterReader(std::string predictor,
                                 const std::map<std::string, std::string>& parameters)
    : core::SettingsReader(
          nlohmann::json(parameters),
          [predictor](const std::string& key, const std::string& problem) {
            throw core::UsageError(predictor + ": parameter " + key + " " + problem);
          }),
      predictor_(std::move(predictor)) {}

void ParameterReader::reject_unused() const {
  std::string unknown;
  for (const std::string& key : unread_keys()) unknown += (unknown.empty() ? "" : ", ") + key;
  if (!unknown.empty()) throw core::UsageError(predictor_ + " has no parameter " + unknown);
}

}  // namespace rose::eval
