#include "rose/core/settings_reader.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

#include "rose/core/error.h"
#include "rose/core/setting_text.h"

namespace rose::core {

namespace {

bool is_single_value(const nlohmann::json& value) {
  return value.is_string() || value.is_number() || value.is_boolean();
}

// A number or a boolean as the text it is written as, so that JSON and text read alike.
std::string as_text(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

template <typename T>
std::string number_kind() {
  if constexpr (std::is_floating_point_v<T>)
    return "a finite number";
  else if constexpr (std::is_unsigned_v<T>)
    return "a whole number, 0 or more";
  else
    return "a whole number";
}

template <typename T>
std::string bound_text(T value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

SettingsReader::SettingsReader(nlohmann::json settings, Fail fail)
    : settings_(std::move(settings)), fail_(std::move(fail)) {
  if (settings_.is_null()) settings_ = nlohmann::json::object();
  if (!settings_.is_object()) this->fail("", "must be a map of keys");
}

void SettingsReader::fail(const std::string& key, const std::string& problem) const {
  fail_(key, problem);
  throw std::logic_error("SettingsReader: its fail function returned");  // a caller's bug
}

bool SettingsReader::has(const std::string& key) {
  read_.insert(key);
  return settings_.contains(key) && !settings_[key].is_null();
}

std::string SettingsReader::text(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const nlohmann::json& value = settings_[key];
  if (!is_single_value(value)) fail(key, "must be a single value");
  return as_text(value);
}

std::string SettingsReader::file(const std::string& key) {
  const std::string value = text(key, "");
  if (value.empty()) fail(key, "is empty; name a file, or leave the key out");
  return value;
}

namespace {

// Digits alone, with an optional sign: a whole number, whatever its size.
bool is_integer_text(const std::string& text) {
  const std::size_t first = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  return text.size() > first && text.find_first_not_of("0123456789", first) == std::string::npos;
}

}  // namespace

template <typename T>
T SettingsReader::parse_number(const std::string& key, const std::string& value) const {
  if (const std::optional<T> parsed = whole_number<T>(value)) return *parsed;
  if constexpr (std::is_integral_v<T>)
    if (is_integer_text(value) && !(std::is_unsigned_v<T> && value[0] == '-'))
      fail(key, "'" + value + "' is out of range (" + bound_text(std::numeric_limits<T>::min()) +
                    " to " + bound_text(std::numeric_limits<T>::max()) + ")");
  fail(key, "'" + value + "' is not " + number_kind<T>());
}

template <typename T>
T SettingsReader::number(const std::string& key, T fallback) {
  if (!has(key)) return fallback;
  return parse_number<T>(key, text(key, ""));
}

template <typename T>
T SettingsReader::number_in(const std::string& key, T fallback, T least, T most) {
  const T value = number<T>(key, fallback);
  if (value < least || value > most)
    fail(key, "must be in [" + bound_text(least) + ", " + bound_text(most) + "], not " +
                  bound_text(value));
  return value;
}

template <typename T>
T SettingsReader::positive(const std::string& key, T fallback) {
  const T value = number<T>(key, fallback);
  if (!(value > 0)) fail(key, "must be positive");
  return value;
}

template <typename T>
T SettingsReader::non_negative(const std::string& key, T fallback) {
  const T value = number<T>(key, fallback);
  if constexpr (std::is_signed_v<T>)
    if (value < 0) fail(key, "must not be negative");
  return value;
}

double SettingsReader::probability(const std::string& key, double fallback) {
  const double value = number<double>(key, fallback);
  if (value < 0 || value > 1) fail(key, "must be a probability in [0, 1]");
  return value;
}

bool SettingsReader::flag(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const std::string value = text(key, "");
  if (const std::optional<bool> word = boolean_word(value)) return *word;
  fail(key, "'" + value + "' is not true or false");
}

std::string SettingsReader::choice(const std::string& key, const std::string& fallback,
                                   const std::vector<std::string>& allowed) {
  const std::string value = text(key, fallback);
  std::string listing;
  for (const std::string& option : allowed) {
    if (value == option) return value;
    listing += (listing.empty() ? "" : ", ") + option;
  }
  fail(key, "must be one of " + listing + ", not '" + value + "'");
}

std::vector<std::string> SettingsReader::list(const std::string& key) {
  std::vector<std::string> items;
  if (!has(key)) return items;
  const nlohmann::json& value = settings_[key];
  const auto split = [&](const std::string& text) {
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');) {
      const std::size_t first = item.find_first_not_of(' ');
      if (first == std::string::npos) continue;
      items.push_back(item.substr(first, item.find_last_not_of(' ') - first + 1));
    }
  };
  if (is_single_value(value)) {
    // "[320,96]" from --set is the list it looks like.
    std::string text = as_text(value);
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']')
      text = text.substr(1, text.size() - 2);
    split(text);
  } else if (value.is_array()) {
    for (const nlohmann::json& item : value) {
      if (!is_single_value(item)) fail(key, "must be a list of values");
      split(as_text(item));
    }
  } else {
    fail(key, "must be a list of values");
  }
  return items;
}

template <typename T>
std::vector<T> SettingsReader::numbers(const std::string& key, std::size_t count) {
  const std::vector<std::string> items = list(key);
  std::vector<T> values;
  for (const std::string& item : items) values.push_back(parse_number<T>(key, item));
  if (values.size() == 1) values.assign(count, values.front());
  if (values.size() != count)
    fail(key, "needs " + std::to_string(count) + " values (or one for all), not " +
                  std::to_string(values.size()));
  return values;
}

nlohmann::json SettingsReader::raw(const std::string& key) {
  read_.insert(key);
  return settings_.contains(key) ? settings_[key] : nlohmann::json(nullptr);
}

std::vector<std::string> SettingsReader::unread_keys() const {
  std::vector<std::string> unread;
  for (const auto& [key, value] : settings_.items())
    if (!read_.count(key)) unread.push_back(key);
  return unread;
}

void SettingsReader::refuse_unread_keys() const {
  const std::vector<std::string> unread = unread_keys();
  if (!unread.empty()) fail(unread.front(), "unknown key");
}

SettingsReader file_settings_reader(const std::filesystem::path& file, nlohmann::json settings,
                                    const std::string& where) {
  return SettingsReader(
      std::move(settings), [file, where](const std::string& key, const std::string& problem) {
        const std::string name = where.empty() ? key : (key.empty() ? where : where + "." + key);
        throw FileError(file, name.empty() ? problem : name + ": " + problem);
      });
}

// The number types the readers use.
#define ROSE_SETTINGS_READER_NUMBER(T)                                                      \
  template T SettingsReader::parse_number<T>(const std::string&, const std::string&) const; \
  template T SettingsReader::number<T>(const std::string&, T);                              \
  template T SettingsReader::number_in<T>(const std::string&, T, T, T);                     \
  template T SettingsReader::positive<T>(const std::string&, T);                            \
  template T SettingsReader::non_negative<T>(const std::string&, T);                        \
  template std::vector<T> SettingsReader::numbers<T>(const std::string&, std::size_t);
ROSE_SETTINGS_READER_NUMBER(int)
ROSE_SETTINGS_READER_NUMBER(std::int64_t)
ROSE_SETTINGS_READER_NUMBER(std::uint64_t)
ROSE_SETTINGS_READER_NUMBER(double)
#undef ROSE_SETTINGS_READER_NUMBER

}  // namespace rose::core
