#pragma once

// The text forms every settings reader of the toolkit accepts (training recipes and their --set,
// predictor --param, network configurations, weather --set and --params, environment variables):
// one key=value splitter, one set of boolean words and numbers read whole, so that a value means
// the same wherever it is given.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rose::core {

// "key=value" split at its first '='; nullopt when there is no '=' or nothing before it. The
// value may be empty ("init=").
std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& text);

// "key=value" texts (a repeatable --param) as a map, a later key replacing an earlier one; any
// other text is a UsageError naming `what` ("--param 'x' is not key=value").
std::map<std::string, std::string> parse_assignments(const std::vector<std::string>& texts,
                                                     const std::string& what);

// Throws UsageError naming `what` when an item is listed twice ("--runs: 'a' is listed twice").
void require_distinct(const std::vector<std::string>& items, const std::string& what);

// true, yes, on, 1 / false, no, off, 0; nullopt for any other text.
std::optional<bool> boolean_word(const std::string& text);

// The whole text as a T (int, std::int64_t, std::uint64_t or double), decimal; nullopt for "",
// "320abc", "320.9" as an integer, a value out of T's range, "-1" as an unsigned number,
// hexadecimal ("0x20"), and for a double that is not finite ("nan", "inf", "1e999").
template <typename T>
std::optional<T> whole_number(const std::string& text);

}  // namespace rose::core
