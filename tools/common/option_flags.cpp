#include "option_flags.h"

#include <vector>

#include "rose/core/error.h"

namespace rose::tools {

namespace {

void apply_value(const std::string& flag, const std::string& key, nlohmann::json value,
                 const std::function<void(core::SettingsReader&)>& apply) {
  core::SettingsReader reader(nlohmann::json{{key, std::move(value)}},
                              [flag](const std::string&, const std::string& problem) {
                                throw core::UsageError(flag + ": " + problem);
                              });
  apply(reader);
}

}  // namespace

CLI::Option* add_option_flag(CLI::App& command, const OptionFlag& described,
                             std::function<void(core::SettingsReader&)> apply) {
  const std::string& flag = described.flag;
  const std::string& key = described.key;
  const std::string& help = described.help;
  CLI::Option* option = nullptr;
  switch (described.form) {
    case core::OptionForm::kSwitch:
      option = command.add_flag_callback(
          flag, [flag, key, apply] { apply_value(flag, key, true, apply); }, help);
      break;
    case core::OptionForm::kValue:
      option = command.add_option_function<std::string>(
          flag,
          [flag, key, apply](const std::string& text) { apply_value(flag, key, text, apply); },
          help);
      break;
    case core::OptionForm::kList:
    case core::OptionForm::kRepeated:
      option = command.add_option_function<std::vector<std::string>>(
          flag,
          [flag, key, apply](const std::vector<std::string>& items) {
            for (const std::string& item : items)
              if (item.find_first_not_of(' ') == std::string::npos)
                throw core::UsageError(flag + ": an empty item");
            apply_value(flag, key, items, apply);
          },
          help);
      if (described.form == core::OptionForm::kList) option->delimiter(',');
      break;
  }
  if (described.form != core::OptionForm::kSwitch) {
    option->type_name(described.value_name);
    if (!described.default_text.empty()) option->default_str(described.default_text);
  }
  if (described.required) option->required();
  if (described.hidden) option->group("");
  return option;
}

}  // namespace rose::tools
