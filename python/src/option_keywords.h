#pragma once

// Keyword arguments read by an option table (rose/core/option_table.h), as the tools read their
// flags: each value is checked by its row, so that a keyword means in Python what its flag means
// on the command line, and an unknown keyword is refused with the keywords there are.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "rose/core/error.h"
#include "rose/core/option_table.h"
#include "rose/core/settings_reader.h"

namespace rose::python {

// `keywords`: the arguments as json_of() gives them. Throws core::UsageError naming the keyword.
template <typename T>
T read_keywords(const core::OptionTable<T>& table, nlohmann::json keywords, T into = T{}) {
  core::SettingsReader reader(
      std::move(keywords), [](const std::string& key, const std::string& problem) {
        throw core::UsageError(key.empty() ? problem : key + ": " + problem);
      });
  table.read(reader, into);
  if (const std::vector<std::string> unread = reader.unread_keys(); !unread.empty())
    throw core::UsageError(unread.front() + ": no such keyword (the keywords: " + table.keys() +
                           ")");
  return into;
}

}  // namespace rose::python
