#include "config_values.h"

#include <optional>
#include <sstream>
#include <stdexcept>

#include "rose/data/setting_text.h"

namespace rose::model::config_values {

int integer_of(const std::string& what, const std::string& key, const nlohmann::json& value) {
  if (value.is_number_integer()) return value.get<int>();
  if (value.is_string())
    if (const std::optional<int> number = data::whole_number<int>(value.get<std::string>()))
      return *number;
  throw std::invalid_argument(what + ": " + key + " must be an integer, not " + value.dump());
}

bool boolean_of(const std::string& what, const std::string& key, const nlohmann::json& value) {
  if (value.is_boolean()) return value.get<bool>();
  if (value == 1) return true;
  if (value == 0) return false;
  if (value.is_string())
    if (const std::optional<bool> word = data::boolean_word(value.get<std::string>())) return *word;
  throw std::invalid_argument(what + ": " + key + " must be true or false, not " + value.dump());
}

std::string name_of(const std::string& what, const std::string& key, const nlohmann::json& value) {
  if (!value.is_string()) throw std::invalid_argument(what + ": " + key + " must be a name");
  return value.get<std::string>();
}

std::vector<int> integers_of(const std::string& what, const std::string& key,
                             const nlohmann::json& value, std::size_t count) {
  nlohmann::json items = value;
  // --param gives lists as text: "2,5,8,11".
  if (value.is_string() && value.get<std::string>().find(',') != std::string::npos) {
    items = nlohmann::json::array();
    std::stringstream text(value.get<std::string>());
    for (std::string item; std::getline(text, item, ',');) items.push_back(item);
  }
  std::vector<int> numbers;
  if (items.is_array()) {
    if (items.size() != count)
      throw std::invalid_argument(what + ": " + key + " needs " + std::to_string(count) +
                                  " values, not " + std::to_string(items.size()));
    for (const auto& item : items) numbers.push_back(integer_of(what, key, item));
  } else {
    numbers.assign(count, integer_of(what, key, items));
  }
  return numbers;
}

}  // namespace rose::model::config_values
