#include "readable_settings.h"

#include <vector>

#include "rose/core/json_text.h"

namespace rose::eval {

namespace {

std::string value_text(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_null()) return "none";
  if (!value.is_array()) return value.dump();
  std::string text = "[";
  for (const nlohmann::json& element : value)
    text += (text.size() > 1 ? "," : "") + value_text(element);
  return text + "]";
}

void add_assignments(const nlohmann::json& settings, const std::string& prefix,
                     std::vector<std::string>& assignments) {
  for (const auto& [key, value] : settings.items()) {
    if (value.is_object())
      add_assignments(value, prefix + key + ".", assignments);
    else
      assignments.push_back(prefix + key + "=" + value_text(value));
  }
}

// The end (one past the closing brace) of the brace-balanced text that starts at `open`, quoted
// strings skipped; npos when it is not closed.
std::size_t balanced_end(const std::string& text, std::size_t open) {
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '{') {
      ++depth;
    } else if (c == '}' && --depth == 0) {
      return i + 1;
    }
  }
  return std::string::npos;
}

}  // namespace

std::string key_value_text(const nlohmann::json& settings, const std::string& separator) {
  if (!settings.is_object()) return settings.dump();
  std::vector<std::string> assignments;
  add_assignments(settings, "", assignments);
  std::string text;
  for (const std::string& assignment : assignments)
    text += (text.empty() ? "" : separator) + assignment;
  return text;
}

std::string readable_version(const std::string& version) {
  std::string text;
  std::size_t from = 0;
  for (std::size_t open = version.find('{'); open != std::string::npos;
       open = version.find('{', from)) {
    const std::size_t end = balanced_end(version, open);
    if (end == std::string::npos) break;
    const nlohmann::json settings = core::parse_json_or_discarded(version.substr(open, end - open));
    text += version.substr(from, open - from);
    text += settings.is_object() ? key_value_text(settings, " ") : version.substr(open, end - open);
    from = end;
  }
  return text + version.substr(from);
}

}  // namespace rose::eval
