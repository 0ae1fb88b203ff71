#pragma once

// A rig whose rectification drifted: the right view is warped away from where the calibration
// puts it, the left view and its labels stay (rig_corruption.h). Both translators warp the right
// view's linear light bilinearly, borders replicated, and are inconsistent with the labels by
// design (keeps_stereo_geometry() is false). No seed: the drift is the same for every pair.

#include "rose/translate/translator.h"

namespace rose::translate {

// rig-vshift: the right view moved down by vertical_shift_px rows (negative: up), so a point the
// labels put on row v is seen on row v + vertical_shift_px.
class VerticalShiftTranslator : public Translator {
 public:
  std::string id() const override { return "rig-vshift"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  bool keeps_stereo_geometry() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

// rig-rotation: the right camera rolled about its optical axis by rotation_deg, so its view turns
// about its principal point (cx + doffs, cy), counter-clockwise as displayed for a positive angle:
// a point at radius r from it moves by 2 r sin(rotation / 2).
class RotationTranslator : public Translator {
 public:
  std::string id() const override { return "rig-rotation"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  bool keeps_stereo_geometry() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
