#include "config_values.h"

#include <sstream>
#include <stdexcept>

namespace rose::model::config_values {

int integer_of(const std::string& what, const std::string& key, const nlohmann::json& value) {
  if (value.is_number_integer()) return value.get<int>();
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    std::size_t used = 0;
    try {
      const int number = std::stoi(text, &used);
      if (used == text.size()) return number;
    } catch (const std::exception&) {
    }
  }
  throw std::invalid_argument(what + ": " + key + " must be an integer, not " + value.dump());
}

bool boolean_of(const std::string& what, const std::string& key, const nlohmann::json& value) {
  if (value.is_boolean()) return value.get<bool>();
  if (value == "true" || value == "1" || value == 1) return true;
  if (value == "false" || value == "0" || value == 0) return false;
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
