#pragma once

// Reads a predictor's --param key=value settings, checks their types and ranges, and rejects the
// keys nobody asked for (a typo must not silently fall back to a default).

#include <map>
#include <set>
#include <string>
#include <vector>

#include "rose/data/error.h"

namespace rose::eval {

class ParameterReader {
 public:
  ParameterReader(std::string predictor, const std::map<std::string, std::string>& parameters)
      : predictor_(std::move(predictor)), parameters_(parameters) {}

  int integer(const std::string& key, int fallback, int minimum, int maximum);
  double number(const std::string& key, double fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // Throws UsageError listing the keys that no read asked for.
  void reject_unused() const;

 private:
  const std::string* find(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  std::string predictor_;
  const std::map<std::string, std::string>& parameters_;
  std::set<std::string> used_;
};

}  // namespace rose::eval
