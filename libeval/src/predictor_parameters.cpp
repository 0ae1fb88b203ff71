#include "predictor_parameters.h"

#include <cstdint>
#include <optional>

#include "rose/data/setting_text.h"

namespace rose::eval {

const std::string* ParameterReader::find(const std::string& key) {
  used_.insert(key);
  const auto found = parameters_.find(key);
  return found == parameters_.end() ? nullptr : &found->second;
}

void ParameterReader::fail(const std::string& key, const std::string& problem) const {
  throw data::UsageError(predictor_ + ": parameter " + key + " " + problem);
}

int ParameterReader::integer(const std::string& key, int fallback, int minimum, int maximum) {
  const std::string* text = find(key);
  if (!text) return fallback;
  const std::optional<std::int64_t> value = data::whole_number<std::int64_t>(*text);
  if (!value) fail(key, "must be an integer, not '" + *text + "'");
  if (*value < minimum || *value > maximum)
    fail(key, "must be in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
  return static_cast<int>(*value);
}

double ParameterReader::number(const std::string& key, double fallback) {
  const std::string* text = find(key);
  if (!text) return fallback;
  const std::optional<double> value = data::whole_number<double>(*text);
  if (!value) fail(key, "must be a finite number, not '" + *text + "'");
  return *value;
}

std::string ParameterReader::text(const std::string& key, const std::string& fallback) {
  const std::string* value = find(key);
  return value ? *value : fallback;
}

std::string ParameterReader::choice(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& allowed) {
  const std::string value = text(key, fallback);
  for (const std::string& option : allowed)
    if (value == option) return value;
  std::string list;
  for (const std::string& option : allowed) list += (list.empty() ? "" : ", ") + option;
  fail(key, "must be one of " + list + ", not '" + value + "'");
}

void ParameterReader::reject_unused() const {
  std::string unknown;
  for (const auto& [key, value] : parameters_)
    if (!used_.count(key)) unknown += (unknown.empty() ? "" : ", ") + key;
  if (!unknown.empty()) throw data::UsageError(predictor_ + " has no parameter " + unknown);
}

}  // namespace rose::eval
