#include "config_reader.h"

#include <stdexcept>
#include <vector>

namespace rose::model {

core::SettingsReader config_reader(const std::string& what, const nlohmann::json& config) {
  return core::SettingsReader(config, [what](const std::string& key, const std::string& problem) {
    throw std::invalid_argument(what + ": " + (key.empty() ? "" : key + ": ") + problem);
  });
}

void refuse_unknown_config_keys(const core::SettingsReader& read, const std::string& what,
                                const std::string& known) {
  const std::vector<std::string> unread = read.unread_keys();
  if (!unread.empty())
    throw std::invalid_argument(what + ": unknown key '" + unread.front() + "' (" + known + ")");
}

}  // namespace rose::model
