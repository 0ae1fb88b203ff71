#pragma once

// JSON the toolkit reads from files and catalogs, held to a nesting depth. nlohmann's parser
// builds any depth without recursion, but copying, comparing, printing and most walks of the value
// recurse once per level: a document nested 100,000 deep (a crafted shard's options, a status
// file) parses fine and then overflows the stack far from where it was read. Every reader of
// JSON it did not build itself goes through here.

#include <filesystem>
#include <istream>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace rose::core {

// Deeper than anything the toolkit writes (options, recipes and descriptions nest 5 levels at
// most) and far below what the recursive operations can take.
inline constexpr int kMaxJsonDepth = 64;

// The deepest nesting of arrays and objects in `text`, strings skipped, counted without parsing
// (so without allocating); stops counting past `limit` and returns limit + 1 then.
int json_nesting_depth(std::string_view text, int limit = kMaxJsonDepth);

// Throws FileError naming `source` (and `what` in it) when `text` nests deeper than
// kMaxJsonDepth; text that is not JSON at all passes, for the reader that tolerates it.
void require_json_depth(std::string_view text, const std::filesystem::path& source,
                        const std::string& what = "");

// Parses `text` nested at most kMaxJsonDepth deep. Throws FileError naming `source`, with `what`
// ("benchmark 'b' options") before the problem when given, for text that is not JSON or nests
// deeper.
nlohmann::json parse_json(std::string_view text, const std::filesystem::path& source,
                          const std::string& what = "");
// Reads the whole stream, as parse_json.
nlohmann::json parse_json(std::istream& in, const std::filesystem::path& source,
                          const std::string& what = "");

// For readers that take text that is not JSON for absent: a discarded value (is_discarded())
// for anything parse_json refuses, a document nested too deeply included.
nlohmann::json parse_json_or_discarded(std::string_view text);

}  // namespace rose::core
