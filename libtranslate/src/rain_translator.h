#pragma once

#include "rose/translate/translator.h"

namespace rose::translate {

// Rain as drops in 3-D, seen by both cameras:
//   - drops fill the view frustum between near_m and far_m with a density that grows with the
//     rain rate R (drops_per_m3 = density_coefficient * R^0.67); diameters follow Marshall-Palmer
//     (exponential, Lambda = 4.1 R^-0.21 per mm), fall speeds Atlas' v = 9.65 - 10.3 exp(-0.6 D);
//   - during the exposure a drop moves by (wind, v) * exposure_s: its streak is that 3-D segment,
//     projected into each camera with the rig's calibration (u_R = u_L - fx B / Z), drawn with a
//     width of its projected diameter and hidden wherever the scene is nearer than the drop;
//   - the rain's extinction beta = 0.312 R^0.67 per km attenuates the scene (Koschmieder);
//   - wet surfaces darken: points near the road plane (camera_height_m below the camera) by
//     `wetness`, others by a third of it, and the road mirrors the scene (wet_road.h:
//     road_reflectance, ripple_m, ripple_scale_m);
//   - each camera carries its own drops on the lens (lens_drops.h: lens_drops, lens_drop_radius,
//     lens_drop_blur_px), then the camera model (camera_model.h).
// Everything but the lens and the camera is shared by the pair, so streaks and reflections have
// their true disparity.
//
// Parameters: rain_rate_mm_h, density_coefficient, exposure_s, wind_m_s, near_m, far_m,
// streak_opacity, wetness, camera_height_m, road_reflectance, ripple_m, ripple_scale_m,
// lens_drops, lens_drop_radius, lens_drop_blur_px, and the camera's camera_*.
class RainTranslator : public Translator {
 public:
  std::string id() const override { return "rain"; }
  std::string version() const override { return "2"; }
  bool needs_depth() const override { return true; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
