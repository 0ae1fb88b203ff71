#pragma once

// The command-line flags of an option table (rose/core/option_table.h): one flag per row that can
// be given, --key-with-dashes (or a positional argument), with the row's help and default, and
// checked by the row's own reader, so a value means on the command line what it means in a file or
// --set. A problem is a UsageError naming the flag ("--severity: must be 0 to 5, not 7").

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "rose/core/option_table.h"

namespace rose::tools {

// One flag: `apply` receives the given value as a one-key settings map's value (text, true for
// a switch, a list of texts for a list or a repeated option) and a reader over that map.
struct OptionFlag {
  std::string flag, key, help, value_name, default_text;
  core::OptionForm form = core::OptionForm::kValue;
  bool required = false;
  bool hidden = false;  // not in --help (an option for tests)
};
CLI::Option* add_option_flag(CLI::App& command, const OptionFlag& flag,
                             std::function<void(core::SettingsReader&)> apply);

// How `option` shows on a command line, its default taken from `defaults` (none for a required
// option: a value must be given).
template <typename T>
OptionFlag option_flag(const core::Option<T>& option, const T& defaults) {
  return {option.flag_name(),
          option.key,
          option.help,
          option.value_name,
          option.required ? "" : core::OptionTable<T>::default_text(option, defaults),
          option.form,
          option.required,
          option.hidden};
}

// The flags of every row of `table` that can be given, each writing into *target as it is parsed
// (CLI11 runs them in the table's order).
template <typename T>
void add_option_flags(CLI::App& command, const core::OptionTable<T>& table,
                      const std::shared_ptr<T>& target) {
  const T defaults{};
  for (const core::Option<T>& option : table.options()) {
    if (!option.read) continue;
    const auto read = option.read;
    add_option_flag(command, option_flag(option, defaults),
                    [read, target](core::SettingsReader& from) { read(from, *target); });
  }
}

// A value alone, for the shared rows (rose/core/common_options.h) on a command without a table
// of its own: `core::catalog_file_option(&Held<std::string>::value)`.
template <typename Value>
struct Held {
  Value value{};
};

// The flag of `row` writing into `target`, whose value when the command is added is the default
// shown; both must outlive the parse.
template <typename Value>
CLI::Option* add_option_row(CLI::App& command, const core::Option<Held<Value>>& row,
                            Value& target) {
  return add_option_flag(command, option_flag(row, Held<Value>{target}),
                         [&row, &target](core::SettingsReader& from) {
                           Held<Value> held{target};
                           row.read(from, held);
                           target = std::move(held.value);
                         });
}

}  // namespace rose::tools
