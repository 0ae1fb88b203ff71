#pragma once

#include "rose/translate/translator.h"

namespace rose::translate {

// Snow in the particle framework of rain (rain_streaks.h), seen by both cameras:
//   - flakes fill the view frustum between near_m and far_m (flakes_per_m3); diameters are
//     exponential with the Gunn-Marshall slope Lambda = 2.55 S^-0.48 per mm for a snowfall rate S
//     (snowfall_mm_h, water equivalent), clipped to [1, 12] mm; they fall at the Locatelli-Hobbs
//     speed of aggregates, v = 0.8 D^0.16 m/s, and drift with the wind;
//   - each flake is drawn as a disc of its projected diameter along its short motion blur, in each
//     camera with the rig's calibration (so it has its true disparity), hidden behind nearer
//     surfaces, in the colour of the (brightened) atmospheric light;
//   - falling snow scatters like fog: Koschmieder attenuation with beta = 2.996 / visibility_m
//     along each view's rays;
//   - snow cover: points on the road plane (camera_height_m below the camera) blend towards the
//     snow's white by ground_cover, others by a third of it.
// Parameters: snowfall_mm_h, flakes_per_m3, visibility_m, ground_cover, exposure_s, wind_m_s,
// near_m, far_m, flake_opacity, camera_height_m, and the camera model's camera_* (camera_model.h).
class SnowTranslator : public Translator {
 public:
  std::string id() const override { return "snow"; }
  std::string version() const override { return "2"; }
  bool needs_depth() const override { return true; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
