#include <functional>
#include <map>

#include "fog_translator.h"
#include "identity_translator.h"
#include "night_translator.h"
#include "rain_translator.h"
#include "snow_translator.h"
#include "rose/data/error.h"
#include "rose/translate/translator.h"

namespace rose::translate {

namespace {

const std::map<std::string, std::function<std::unique_ptr<Translator>()>>& physics_registry() {
  static const std::map<std::string, std::function<std::unique_ptr<Translator>()>> registry{
      {"fog", [] { return std::make_unique<FogTranslator>(); }},
      {"identity", [] { return std::make_unique<IdentityTranslator>(); }},
      {"night", [] { return std::make_unique<NightTranslator>(); }},
      {"rain", [] { return std::make_unique<RainTranslator>(); }},
      {"snow", [] { return std::make_unique<SnowTranslator>(); }},
  };
  return registry;
}

}  // namespace

std::vector<std::string> physics_weathers() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : physics_registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Translator> make_physics_translator(const std::string& weather) {
  const auto it = physics_registry().find(weather);
  if (it == physics_registry().end()) {
    std::string known;
    for (const std::string& name : physics_weathers()) known += (known.empty() ? "" : ", ") + name;
    throw data::UsageError("no physics translator for weather '" + weather + "' (known: " + known +
                           ")");
  }
  return it->second();
}

}  // namespace rose::translate
