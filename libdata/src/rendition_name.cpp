#include "rose/data/rendition_name.h"

#include <algorithm>
#include <cctype>

#include "rose/core/error.h"

namespace rose::data {

namespace {

RenditionName qualified(const std::string& weather, const std::string& qualifier) {
  // '_' ends the weather in a folder's name: night_turbo is night's network turbo, never a
  // weather "night_turbo" at its default severity.
  if (weather.find('_') != std::string::npos)
    throw core::UsageError("the weather name '" + weather +
                           "' holds '_', which separates a weather from its severity or network in "
                           "folder names; use '-' instead");
  // A stereo-rig corruption is no synthetic weather: its name ("rig-vshift") is its label.
  const std::string label = weather.rfind("rig-", 0) == 0 ? weather : "syn-" + weather;
  if (qualifier.empty()) return {weather, label};
  return {weather + "_" + qualifier, label + "-" + qualifier};
}

// "s" and digits: how preset_rendition_name qualifies a severity ("S5" too, which is the same
// folder on a case-insensitive file system).
bool reads_as_severity(const std::string& qualifier) {
  return qualifier.size() > 1 && (qualifier[0] == 's' || qualifier[0] == 'S') &&
         std::all_of(qualifier.begin() + 1, qualifier.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

RenditionName preset_rendition_name(const std::string& weather, int severity,
                                    int default_severity) {
  return qualified(weather, severity == default_severity ? "" : "s" + std::to_string(severity));
}

RenditionName network_rendition_name(const std::string& weather,
                                     const std::string& translator_name) {
  if (translator_name.empty()) throw core::UsageError("a network translator needs a name");
  if (reads_as_severity(translator_name))
    throw core::UsageError("the translator's name '" + translator_name + "' reads as a severity (" +
                           weather + "_" + translator_name + " is the folder of " + weather +
                           " at severity " + translator_name.substr(1) + "); give it another name");
  return qualified(weather, translator_name);
}

}  // namespace rose::data
