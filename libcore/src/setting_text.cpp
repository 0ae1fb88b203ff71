#include "rose/core/setting_text.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <set>

#include "rose/core/error.h"

namespace rose::core {

std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) return std::nullopt;
  return std::make_pair(text.substr(0, equals), text.substr(equals + 1));
}

std::map<std::string, std::string> parse_assignments(const std::vector<std::string>& texts,
                                                     const std::string& what) {
  std::map<std::string, std::string> assignments;
  for (const std::string& text : texts) {
    const auto assignment = split_assignment(text);
    if (!assignment) throw UsageError(what + " '" + text + "' is not key=value");
    assignments[assignment->first] = assignment->second;
  }
  return assignments;
}

void require_distinct(const std::vector<std::string>& items, const std::string& what) {
  std::set<std::string> seen;
  for (const std::string& item : items)
    if (!seen.insert(item).second) throw UsageError(what + ": '" + item + "' is listed twice");
}

std::optional<bool> boolean_word(const std::string& text) {
  if (text == "true" || text == "yes" || text == "on" || text == "1") return true;
  if (text == "false" || text == "no" || text == "off" || text == "0") return false;
  return std::nullopt;
}

namespace {

// strtoll / strtoull / strtod, which skip leading white space: so must the text not start with it.
bool starts_like_a_number(const std::string& text) {
  return !text.empty() && !std::isspace(static_cast<unsigned char>(text.front()));
}

}  // namespace

template <>
std::optional<std::int64_t> whole_number<std::int64_t>(const std::string& text) {
  if (!starts_like_a_number(text)) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) return std::nullopt;
  return static_cast<std::int64_t>(value);
}

template <>
std::optional<int> whole_number<int>(const std::string& text) {
  const std::optional<std::int64_t> value = whole_number<std::int64_t>(text);
  if (!value || *value < std::numeric_limits<int>::min() ||
      *value > std::numeric_limits<int>::max())
    return std::nullopt;
  return static_cast<int>(*value);
}

template <>
std::optional<std::uint64_t> whole_number<std::uint64_t>(const std::string& text) {
  // strtoull reads "-1" as 2^64 - 1.
  if (!starts_like_a_number(text) || text.front() == '-') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (*end != '\0' || errno == ERANGE) return std::nullopt;
  return static_cast<std::uint64_t>(value);
}

template <>
std::optional<double> whole_number<double>(const std::string& text) {
  // strtod reads hexadecimal ("0x20", "0x1p-12"); a setting is decimal.
  if (!starts_like_a_number(text) || text.find_first_of("xX") != std::string::npos)
    return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace rose::core
