#pragma once

// A right camera that does not match the left one: its exposure, its white balance, its focus.
// Each changes the right view's linear light only (rig_corruption.h), so the scene stays where
// the labels put it: the consistency score judges the scene-attached part, the clear pair's
// light, and the pair score shows the mismatch. Not photographed by camera_model.h: its
// auto-exposure would meter the right view and undo an exposure mismatch, and its noise would
// blur what the corruption alone does. No seed: the mismatch is the same for every pair.

#include "rose/translate/translator.h"

namespace rose::translate {

// rig-exposure: the right view's linear light times 2^exposure_ev before the sRGB curve (so +1 EV
// doubles it, and what goes past white clips as a saturated sensor does).
class ExposureMismatchTranslator : public Translator {
 public:
  std::string id() const override { return "rig-exposure"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

// rig-white-balance: the right camera's red gain times 2^(white_balance_stops / 2) and its blue
// gain times 2^(-white_balance_stops / 2), green unchanged: its red/blue ratio is off by
// white_balance_stops stops (positive: warmer), as a white balance set for another colour
// temperature does.
class WhiteBalanceMismatchTranslator : public Translator {
 public:
  std::string id() const override { return "rig-white-balance"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

// rig-defocus: the right view out of focus, its light spread over a circle of confusion of
// coc_diameter_px pixels (a disc, its rim anti-aliased) at every depth: a lens whose focus slipped
// far enough that the whole scene is blurred alike (the depth dependence of a real lens's circle
// is not modelled).
class DefocusTranslator : public Translator {
 public:
  std::string id() const override { return "rig-defocus"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
