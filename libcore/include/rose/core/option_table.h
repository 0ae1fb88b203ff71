#pragma once

// The options of a settings struct, each declared once as a row of its table: its key, how it is
// read and checked, how a run records it, its help text and, from a default-constructed struct,
// its default. From the one table come every place an option appears, so adding an option is
// adding a row:
//   - the command-line flags (tools/common/option_flags.h: --key-with-dashes),
//   - the keys a file, --set or --param may give (read(): through a SettingsReader, so a value is
//     checked the same wherever it is given, and an unknown key is refused by name),
//   - the run record and the identity a result is stored under (record()),
//   - the option tables of docs/ (markdown(); a test keeps the docs equal to it).
//
//   const core::OptionTable<Blur>& blur_options() {
//     static const core::OptionTable<Blur> table("blur", {
//         core::number_option("radius", &Blur::radius, 1, 64, "Kernel radius in pixels"),
//         core::switch_option("separable", &Blur::separable, "Two 1-D passes"),
//     });
//     return table;
//   }

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "rose/core/settings_reader.h"
#include "rose/core/text_list.h"

namespace rose::core {

// How an option is given on a command line (a file gives every form as a value or a list).
enum class OptionForm {
  kValue,     // --key VALUE
  kSwitch,    // --key alone turns it on
  kList,      // --key a,b (or the option repeated): one list
  kRepeated,  // --key k=v, repeated: each use adds one item, commas kept
};

// What a row says of its option beside how it is read and written.
struct OptionAttributes {
  std::string key;  // "max_inconsistency"; on a command line --max-inconsistency, unless `flag`
  std::string help;
  OptionForm form = OptionForm::kValue;
  // Part of the run record (what the result depends on, or what a reader of the record needs);
  // false for where progress goes, how many threads, whether to redo.
  bool recorded = true;
  // False: left out of the record while it holds its default (a key added after records were
  // first written, so that a record of the default stays what it was).
  bool recorded_at_default = true;
  // Part of the identity of what the run makes, which a resumed run must keep; false for what
  // may change between a run and its resumption (how long, how often, where the inputs are).
  bool identity = true;
  bool required = false;  // read() reads it even when absent, so that its reader says so
  // read() reads it even when absent: its default depends on what was read before (a run's name
  // is its manifest's), and its reader checks that default as a given value.
  bool derived_default = false;
  std::string flag;  // the command-line name where it is not the key's (--depth-param)
  // Given by its place on a command line, not by a flag (`upgrade-checkpoint A.ckpt B.ckpt`).
  bool positional = false;
  // Left out of the help and of the docs: for tests (--stop-after, which ends a run as a kill
  // would, so that its resumption can be tested).
  bool hidden = false;
  std::string value_name = "TEXT";  // what the help shows a value as: INT, NUMBER, NAME, ...
  std::optional<std::string> shown_default;  // where write()'s default would mislead (0: none)
};

template <typename T>
struct Option : OptionAttributes {
  // Reads `key` from `from` into `into`, whose current value is the default; a problem goes to
  // from.fail(). Empty: a value the run resolves and records, never given.
  std::function<void(SettingsReader& from, T& into)> read;
  // The value as the run record and the help's default show it.
  std::function<nlohmann::json(const T&)> write;

  // --key-with-dashes; a positional option's name alone (key-with-dashes).
  std::string flag_name() const {
    std::string name = flag.empty() ? key : flag;
    for (char& c : name)
      if (c == '_') c = '-';
    return positional ? name : "--" + name;
  }

  Option&& named_on_command_line(std::string name) && {
    flag = std::move(name);
    return std::move(*this);
  }
  Option&& not_recorded() && {
    recorded = false;
    return std::move(*this);
  }
  Option&& recorded_only_when_changed() && {
    recorded_at_default = false;
    return std::move(*this);
  }
  Option&& may_change_on_resume() && {
    identity = false;
    return std::move(*this);
  }
  Option&& showing_default(std::string text) && {
    shown_default = std::move(text);
    return std::move(*this);
  }
  Option&& required_option() && {
    required = true;
    return std::move(*this);
  }
  Option&& given_by_position() && {
    positional = true;
    return std::move(*this);
  }
  Option&& hidden_from_help() && {
    hidden = true;
    return std::move(*this);
  }
  Option&& value_shown_as(std::string name) && {
    value_name = std::move(name);
    return std::move(*this);
  }
};

template <typename T>
class OptionTable {
 public:
  // `what` names the settings in messages ("rose-synth run", "RAFT-Stereo config").
  OptionTable(std::string what, std::vector<Option<T>> options)
      : what_(std::move(what)), options_(std::move(options)) {
    std::set<std::string> keys;
    for (const Option<T>& option : options_)
      if (!keys.insert(option.key).second)
        throw std::logic_error(what_ + ": the option " + option.key + " is declared twice");
  }

  const std::string& what() const { return what_; }
  const std::vector<Option<T>>& options() const { return options_; }

  const Option<T>* find(const std::string& key) const {
    for (const Option<T>& option : options_)
      if (option.key == key) return &option;
    return nullptr;
  }

  // Applies the keys `from` holds onto `into`, in the table's order (absent keys keep their
  // values, but for required rows and rows of a derived default, which read their absence). What no
  // row read is the caller's to refuse (from.unread_keys(), with keys() in the message) or to pass
  // on to another table.
  void read(SettingsReader& from, T& into) const {
    for (const Option<T>& option : options_)
      if (option.read && (from.has(option.key) || option.required || option.derived_default))
        option.read(from, into);
  }

  // The recorded options, by key.
  nlohmann::json record(const T& value, const T& defaults = T{}) const {
    nlohmann::json record = nlohmann::json::object();
    for (const Option<T>& option : options_) {
      if (!option.recorded) continue;
      nlohmann::json written = option.write(value);
      if (option.recorded_at_default || written != option.write(defaults))
        record[option.key] = std::move(written);
    }
    return record;
  }

  // "a, b, c": the keys a file or --set may give.
  std::string keys() const {
    std::string listing;
    for (const Option<T>& option : options_)
      if (option.read) listing += (listing.empty() ? "" : ", ") + option.key;
    return listing;
  }

  // A Markdown table of the options that can be given (hidden ones aside): key (or flag), default,
  // meaning.
  std::string markdown(bool as_flags, const T& defaults = T{}) const {
    std::string table = "| option | default | meaning |\n|---|---|---|\n";
    for (const Option<T>& option : options_) {
      if (!option.read || option.hidden) continue;
      std::string shown = default_text(option, defaults);
      if (option.required) shown = "(required)";
      std::string help = option.help;
      if (!option.identity) help += " (a resumed run may change it)";
      for (char& c : help)
        if (c == '|') c = '/';
      table += "| `" + (as_flags ? option.flag_name() : option.key) + "` | " +
               (shown.empty() ? "" : "`" + shown + "`") + " | " + help + " |\n";
    }
    return table;
  }

  // The default as a command line would give it ("" where there is none to show).
  static std::string default_text(const Option<T>& option, const T& defaults) {
    if (option.shown_default) return *option.shown_default;
    if (!option.write) return "";
    const nlohmann::json value = option.write(defaults);
    if (value.is_null()) return "";
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "on" : "";
    if (value.is_array()) {
      std::string items;
      for (const nlohmann::json& item : value)
        items +=
            (items.empty() ? "" : ",") + (item.is_string() ? item.get<std::string>() : item.dump());
      return items;
    }
    if (value.is_object()) return value.empty() ? "" : value.dump();
    return value.dump();
  }

 private:
  std::string what_;
  std::vector<Option<T>> options_;
};

// A row from its parts (what the builders below and a table's own rows start from).
template <typename T>
Option<T> make_option(std::string key, std::string help, OptionForm form,
                      std::function<void(SettingsReader&, T&)> read,
                      std::function<nlohmann::json(const T&)> write) {
  Option<T> option;
  option.key = std::move(key);
  option.help = std::move(help);
  option.form = form;
  option.read = std::move(read);
  option.write = std::move(write);
  return option;
}

// Rows for the common kinds of member, given as a pointer to a member of T.

template <typename T, typename V>
Option<T> text_option(std::string key, V T::*member, std::string help) {
  const std::string name = key;
  return make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member](SettingsReader& from, T& into) {
        into.*member = from.text(name, into.*member);
      },
      [member](const T& value) { return nlohmann::json(value.*member); });
}

// A text, or none (null in the record) where it is not given.
template <typename T>
Option<T> optional_text_option(std::string key, std::optional<std::string> T::*member,
                               std::string help) {
  const std::string name = key;
  return make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member](SettingsReader& from, T& into) {
        into.*member = from.text(name, (into.*member).value_or(""));
      },
      [member](const T& value) {
        return value.*member ? nlohmann::json(*(value.*member)) : nlohmann::json();
      });
}

// One of `allowed`.
template <typename T>
Option<T> choice_option(std::string key, std::string T::*member, std::vector<std::string> allowed,
                        std::string help) {
  const std::string name = key;
  const std::string choices = "{" + joined(allowed, ",") + "}";
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member, allowed](SettingsReader& from, T& into) {
        into.*member = from.choice(name, into.*member, allowed);
      },
      [member](const T& value) { return nlohmann::json(value.*member); });
  option.value_name = choices;
  return option;
}

// One of `allowed`, or none (null in the record) where it is not given.
template <typename T>
Option<T> optional_choice_option(std::string key, std::optional<std::string> T::*member,
                                 std::vector<std::string> allowed, std::string help) {
  const std::string name = key;
  const std::string choices = "{" + joined(allowed, ",") + "}";
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member, allowed](SettingsReader& from, T& into) {
        into.*member = from.choice(name, (into.*member).value_or(allowed.front()), allowed);
      },
      [member](const T& value) {
        return value.*member ? nlohmann::json(*(value.*member)) : nlohmann::json();
      });
  option.value_name = choices;
  return option;
}

namespace detail {

template <typename V>
const char* number_name() {
  return std::is_integral_v<V> ? "INT" : "NUMBER";
}

// A number row whose reader is `read(from, key, current value)`.
template <typename T, typename V, typename Read>
Option<T> number_row(std::string key, V T::*member, std::string help, Read read) {
  const std::string name = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member, read](SettingsReader& from, T& into) {
        into.*member = read(from, name, into.*member);
      },
      [member](const T& value) { return nlohmann::json(value.*member); });
  option.value_name = number_name<V>();
  return option;
}

}  // namespace detail

// A whole or real number, checked by the struct's own validation.
template <typename T, typename V>
Option<T> number_option(std::string key, V T::*member, std::string help) {
  return detail::number_row(std::move(key), member, std::move(help),
                            [](SettingsReader& from, const std::string& name, V value) {
                              return from.number<V>(name, value);
                            });
}

// `count` whole or real numbers, given as a list or as one number for all.
template <typename T, typename V, std::size_t count>
Option<T> numbers_option(std::string key, std::array<V, count> T::*member, std::string help) {
  const std::string name = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kList,
      [name, member](SettingsReader& from, T& into) {
        const std::vector<V> values = from.numbers<V>(name, count);
        std::copy(values.begin(), values.end(), (into.*member).begin());
      },
      [member](const T& value) { return nlohmann::json(value.*member); });
  option.value_name = detail::number_name<V>() + std::string(",...");
  return option;
}

// A value of an enumeration given by name: `parse` turns a name into it (throwing
// std::invalid_argument with the problem), `name` back.
template <typename T, typename V, typename Parse, typename Name>
Option<T> named_option(std::string key, V T::*member, Parse parse, Name name, std::string help) {
  const std::string text = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [text, member, parse, name](SettingsReader& from, T& into) {
        into.*member = from.named(text, name(into.*member), parse);
      },
      [member, name](const T& value) { return nlohmann::json(name(value.*member)); });
  option.value_name = "NAME";
  return option;
}

// A whole or real number in [least, most].
template <typename T, typename V>
Option<T> number_option(std::string key, V T::*member, V least, V most, std::string help) {
  return detail::number_row(std::move(key), member, std::move(help),
                            [least, most](SettingsReader& from, const std::string& name, V value) {
                              return from.number_in<V>(name, value, least, most);
                            });
}

// A whole or real number in [least, most], or none (null in the record) where it is not given:
// the struct resolves it (a default that depends on other options).
template <typename T, typename V>
Option<T> optional_number_option(std::string key, std::optional<V> T::*member, V least, V most,
                                 std::string help) {
  const std::string name = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member, least, most](SettingsReader& from, T& into) {
        into.*member = from.number_in<V>(name, (into.*member).value_or(least), least, most);
      },
      [member](const T& value) {
        return value.*member ? nlohmann::json(*(value.*member)) : nlohmann::json();
      });
  option.value_name = detail::number_name<V>();
  return option;
}

// A number greater than 0, or none (null in the record) where it is not given.
template <typename T, typename V>
Option<T> optional_positive_option(std::string key, std::optional<V> T::*member, std::string help) {
  const std::string name = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kValue,
      [name, member](SettingsReader& from, T& into) {
        into.*member = from.positive<V>(name, (into.*member).value_or(V{1}));
      },
      [member](const T& value) {
        return value.*member ? nlohmann::json(*(value.*member)) : nlohmann::json();
      });
  option.value_name = detail::number_name<V>();
  return option;
}

// A number, 0 or more.
template <typename T, typename V>
Option<T> non_negative_option(std::string key, V T::*member, std::string help) {
  return detail::number_row(std::move(key), member, std::move(help),
                            [](SettingsReader& from, const std::string& name, V value) {
                              return from.non_negative<V>(name, value);
                            });
}

// A number greater than 0.
template <typename T, typename V>
Option<T> positive_option(std::string key, V T::*member, std::string help) {
  return detail::number_row(std::move(key), member, std::move(help),
                            [](SettingsReader& from, const std::string& name, V value) {
                              return from.positive<V>(name, value);
                            });
}

// A number in [0, 1].
template <typename T>
Option<T> probability_option(std::string key, double T::*member, std::string help) {
  return detail::number_row(std::move(key), member, std::move(help),
                            [](SettingsReader& from, const std::string& name, double value) {
                              return from.probability(name, value);
                            });
}

template <typename T>
Option<T> switch_option(std::string key, bool T::*member, std::string help) {
  const std::string name = key;
  return make_option<T>(
      std::move(key), std::move(help), OptionForm::kSwitch,
      [name, member](SettingsReader& from, T& into) {
        into.*member = from.flag(name, into.*member);
      },
      [member](const T& value) { return nlohmann::json(value.*member); });
}

// A comma-separated list; given, it replaces the default.
template <typename T>
Option<T> list_option(std::string key, std::vector<std::string> T::*member, std::string help) {
  const std::string name = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kList,
      [name, member](SettingsReader& from, T& into) { into.*member = from.list(name); },
      [member](const T& value) { return nlohmann::json(value.*member); });
  option.value_name = "NAME,...";
  return option;
}

// Texts given one per use (key=value assignments, whose values may hold commas).
template <typename T>
Option<T> repeated_option(std::string key, std::vector<std::string> T::*member, std::string help) {
  const std::string name = key;
  Option<T> option = make_option<T>(
      std::move(key), std::move(help), OptionForm::kRepeated,
      [name, member](SettingsReader& from, T& into) {
        nlohmann::json given = from.raw(name);
        if (!given.is_array()) given = nlohmann::json::array({given});
        for (const nlohmann::json& item : given) {
          if (!item.is_string()) from.fail(name, "must be a list of texts");
          (into.*member).push_back(item.get<std::string>());
        }
      },
      [member](const T& value) { return nlohmann::json(value.*member); });
  option.value_name = "KEY=VALUE";
  return option;
}

// The row `inner` of a struct that T holds at `member`, as a row of T: a table of T declares the
// options of its parts without a row of each part's own written twice.
template <typename T, typename V>
Option<T> within(V T::*member, Option<V> inner) {
  Option<T> outer;
  static_cast<OptionAttributes&>(outer) = static_cast<const OptionAttributes&>(inner);
  if (inner.read)
    outer.read = [read = std::move(inner.read), member](SettingsReader& from, T& into) {
      read(from, into.*member);
    };
  if (inner.write)
    outer.write = [write = std::move(inner.write), member](const T& value) {
      return write(value.*member);
    };
  return outer;
}

// A value the run resolves and records (the weathers a translator makes, the merged overrides):
// never given by that key.
template <typename T, typename Write>
Option<T> resolved_value(std::string key, Write write) {
  Option<T> option;
  option.key = std::move(key);
  option.write = std::move(write);
  return option;
}

}  // namespace rose::core
