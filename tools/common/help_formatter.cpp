#include "help_formatter.h"

#include <sstream>

namespace rose::tools {

std::string wrap_text(const std::string& text, std::size_t width) {
  std::string wrapped;
  std::istringstream lines(text);
  std::string line;
  bool first_line = true;
  while (std::getline(lines, line)) {
    if (!first_line) wrapped += '\n';
    first_line = false;
    std::istringstream words(line);
    std::string word;
    std::size_t column = 0;
    while (words >> word) {
      if (column > 0 && column + 1 + word.size() > width) {
        wrapped += '\n';
        column = 0;
      } else if (column > 0) {
        wrapped += ' ';
        ++column;
      }
      wrapped += word;
      column += word.size();
    }
  }
  if (!text.empty() && text.back() == '\n') wrapped += '\n';
  return wrapped;
}

std::string WrappingFormatter::make_description(const CLI::App* app) const {
  return wrap_text(CLI::Formatter::make_description(app), kWidth);
}

std::string WrappingFormatter::make_subcommand(const CLI::App* subcommand) const {
  std::stringstream out;
  CLI::detail::format_help(out, subcommand->get_display_name(true),
                           wrap_text(subcommand->get_description(), kWidth - get_column_width()),
                           get_column_width());
  return out.str();
}

std::string WrappingFormatter::make_option_desc(const CLI::Option* option) const {
  return wrap_text(CLI::Formatter::make_option_desc(option), kWidth - get_column_width());
}

void use_wrapping_help(CLI::App& app) {
  const auto formatter = std::make_shared<WrappingFormatter>();
  app.formatter(formatter);
  for (CLI::App* subcommand : app.get_subcommands([](CLI::App*) { return true; }))
    use_wrapping_help(*subcommand);
}

}  // namespace rose::tools
