#include "rig_delay_translator.h"

#include <stdexcept>

#include "rose/core/error.h"

namespace rose::translate {

TranslatedPair DelayTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                          std::uint64_t) const {
  if (!scene.right_view_later)
    throw core::UsageError(id() +
                           " renders the right view again at a later instant, which only "
                           "the built-in sample (rose-synth sample) can");
  TranslatedPair pair;
  pair.left = scene.left.clone();
  pair.right = scene.right_view_later(weather.get("delay_ms") / 1000.0);
  if (pair.right.size() != scene.right.size() || pair.right.type() != scene.right.type())
    throw std::runtime_error(id() + ": the later right view does not have the clear view's size");
  return pair;
}

}  // namespace rose::translate
