#pragma once

// The one reader of the toolkit's maps of settings: a training recipe and each of its sections,
// a predictor's --param values, a network configuration, a weather preset. It reads key by key,
// typed and checked in the text forms of setting_text.h (numbers read whole and finite, one set
// of boolean words), and remembers the keys it was asked for, so that a key nobody asked for (a
// typo) is refused rather than left to fall back on a default. Every problem goes to the owner's
// `fail`, which throws the error its input calls for: a FileError naming the manifest, a
// UsageError naming the predictor, an std::invalid_argument naming the configuration.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rose::core {

class SettingsReader {
 public:
  // Throws; `key` is empty for a problem of the whole map. `problem` reads after the key
  // ("'320abc' is not a whole number", "must be positive").
  using Fail = std::function<void(const std::string& key, const std::string& problem)>;

  // `settings`: a map (null: no settings) whose values are text, numbers or booleans (a number or
  // a boolean reads as the text it is written as: 3, 0.5, true), lists of those, or maps (raw()).
  // Anything else fails "must be a map of keys".
  SettingsReader(nlohmann::json settings, Fail fail);

  // Whether the key is there (not null); asking counts as reading it.
  bool has(const std::string& key);
  // A single value as text.
  std::string text(const std::string& key, const std::string& fallback);
  // A file name: present and not empty (`--set init=` names no file).
  std::string file(const std::string& key);
  // The whole value as a T: int, std::int64_t, std::uint64_t or double (finite).
  template <typename T>
  T number(const std::string& key, T fallback);
  template <typename T>
  T number_in(const std::string& key, T fallback, T least, T most);  // least <= value <= most
  template <typename T>
  T positive(const std::string& key, T fallback);
  template <typename T>
  T non_negative(const std::string& key, T fallback);
  double probability(const std::string& key, double fallback);  // in [0, 1]
  bool flag(const std::string& key, bool fallback);
  // One of `allowed`.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // A list, or one comma-separated value ("night,fog" from --set); empty when absent.
  std::vector<std::string> list(const std::string& key);
  // `count` numbers given as a list, or one number for all of them.
  template <typename T>
  std::vector<T> numbers(const std::string& key, std::size_t count);
  // A name that `parse` turns into a value, or throws std::invalid_argument whose message is
  // the problem.
  template <typename Parse>
  auto named(const std::string& key, const std::string& fallback, Parse parse) {
    const std::string value = text(key, fallback);
    try {
      return parse(value);
    } catch (const std::invalid_argument& error) {
      fail(key, error.what());
    }
  }
  // The value as it is (null when absent): a nested map another reader reads.
  nlohmann::json raw(const std::string& key);

  // The keys of the map that no read asked for, in the map's order.
  std::vector<std::string> unread_keys() const;
  // fail() for the first of them with "unknown key".
  void refuse_unread_keys() const;

  // Parses `value` as a T for `key` (what number() does with a value it has read).
  template <typename T>
  T parse_number(const std::string& key, const std::string& value) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  nlohmann::json settings_;
  Fail fail_;
  std::set<std::string> read_;
};

// A reader of a map read from `file` (a recipe, a preset): each problem is a FileError naming
// the file and the key by its place in it ("loss.tau: must be positive"). `where` is the map's
// own place, empty for the file's top level.
SettingsReader file_settings_reader(const std::filesystem::path& file, nlohmann::json settings,
                                    const std::string& where = "");

}  // namespace rose::core
