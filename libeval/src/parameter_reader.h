#pragma once

// A predictor's --param key=value settings, read by the toolkit's settings reader: every problem
// is a UsageError naming the predictor and the key, and the keys nobody asked for are refused (a
// typo must not silently fall back to a default).

#include <map>
#include <string>

#include "rose/core/option_table.h"
#include "rose/core/settings_reader.h"

namespace rose::eval {

class ParameterReader : public core::SettingsReader {
 public:
  ParameterReader(std::string predictor, const std::map<std::string, std::string>& parameters);

  // The rows of `table` read onto `into` (absent keys keep its values).
  template <typename T>
  T read(const core::OptionTable<T>& table, T into = T{}) {
    table.read(*this, into);
    return into;
  }

  // Throws UsageError listing the keys that no read asked for.
  void reject_unused() const;

 private:
  std::string predictor_;
};

}  // namespace rose::eval
