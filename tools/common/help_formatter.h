#pragma once

// --help that reads well in an 100-column terminal: CLI11 2.1 prints each description on one
// line, however long; this formatter wraps descriptions at word boundaries, indented under their
// column.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace rose::tools {

// Greedy word wrap of `text` to lines of at most `width` characters (a longer word gets a line of
// its own); line breaks already in the text are kept.
std::string wrap_text(const std::string& text, std::size_t width);

class WrappingFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kWidth = 100;

  std::string make_description(const CLI::App* app) const override;
  std::string make_subcommand(const CLI::App* subcommand) const override;
  std::string make_option_desc(const CLI::Option* option) const override;
};

// Gives `app` and every subcommand below it the wrapping formatter.
void use_wrapping_help(CLI::App& app);

}  // namespace rose::tools
