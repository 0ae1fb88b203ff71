#include "rose/translate/translator.h"

namespace rose::translate {

std::vector<TranslatedPair> Translator::translate_batch(
    const std::vector<const StereoScene*>& scenes, const WeatherSpec& weather,
    const std::vector<std::uint64_t>& seeds) const {
  std::vector<TranslatedPair> pairs;
  for (std::size_t i = 0; i < scenes.size(); ++i)
    pairs.push_back(translate(*scenes[i], weather, seeds.at(i)));
  return pairs;
}

}  // namespace rose::translate
