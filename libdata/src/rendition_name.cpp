#include "rose/data/rendition_name.h"

namespace rose::data {

namespace {

RenditionName qualified(const std::string& weather, const std::string& qualifier) {
  if (qualifier.empty()) return {weather, "syn-" + weather};
  return {weather + "_" + qualifier, "syn-" + weather + "-" + qualifier};
}

}  // namespace

RenditionName preset_rendition_name(const std::string& weather, int severity,
                                    int default_severity) {
  return qualified(weather, severity == default_severity ? "" : "s" + std::to_string(severity));
}

RenditionName network_rendition_name(const std::string& weather,
                                     const std::string& translator_name) {
  return qualified(weather, translator_name);
}

}  // namespace rose::data
