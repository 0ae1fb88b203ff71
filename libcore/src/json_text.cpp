#include "rose/core/json_text.h"

#include <iterator>

#include "rose/core/error.h"

namespace rose::core {

int json_nesting_depth(std::string_view text, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest && (deepest = depth) > limit) return limit + 1;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

void require_json_depth(std::string_view text, const std::filesystem::path& source,
                        const std::string& what) {
  if (json_nesting_depth(text) > kMaxJsonDepth)
    throw FileError(source, (what.empty() ? "" : what + ": ") + "JSON nested deeper than " +
                                std::to_string(kMaxJsonDepth) +
                                " levels, more than the toolkit ever writes");
}

nlohmann::json parse_json(std::string_view text, const std::filesystem::path& source,
                          const std::string& what) {
  require_json_depth(text, source, what);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw FileError(source,
                    (what.empty() ? "" : what + ": ") + "not readable JSON (" + error.what() + ")");
  }
}

nlohmann::json parse_json(std::istream& in, const std::filesystem::path& source,
                          const std::string& what) {
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parse_json(text, source, what);
}

nlohmann::json parse_json_or_discarded(std::string_view text) {
  if (json_nesting_depth(text) > kMaxJsonDepth)
    return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

}  // namespace rose::core
