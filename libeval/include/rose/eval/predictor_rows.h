#pragma once

// The rows that every command running a predictor shares (rose-bench run, rose-bench predict):
// the predictor spec and its --param assignments, each declared once.

#include <string>
#include <vector>

#include "rose/core/option_table.h"
#include "rose/eval/predictor_registry.h"

namespace rose::eval {

// --predictor SPEC (required): one of predictor_registry.h's specs.
template <typename T>
core::Option<T> predictor_spec_option(std::string T::*member) {
  return core::text_option("predictor", member, predictor_spec_help()).required_option();
}

// --param key=value, repeatable: the predictor's parameters (predictor_parameters.h).
template <typename T>
core::Option<T> predictor_parameter_option(std::vector<std::string> T::*member) {
  return core::repeated_option("params", member,
                               "Predictor parameter key=value (repeatable; see docs/benchmark.md)")
      .named_on_command_line("param");
}

}  // namespace rose::eval
