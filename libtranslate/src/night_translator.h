#pragma once

#include "rose/translate/translator.h"

namespace rose::translate {

// Night, in linear light:
//   - the daylight image (taken as albedo x daylight) is scaled down by `darkness`, the sky by a
//     further `sky_darkness`, with a white balance shifted towards sodium street light
//     (`sodium_fraction`);
//   - street lamps stand in 3-D along both sides of the road (lamp_offset_m, lamp_height_m above
//     the road, every lamp_spacing_m, shared by the pair) and the ego car's headlights sit at the
//     camera; each lights the 3-D surface points with inverse-square falloff (headlights in a
//     forward cone), so both views see the same pools of light;
//   - lamps visible in a view (not behind a nearer surface) glow: a halo whose size follows 1/Z;
//   - Poisson-Gaussian sensor noise, variance = shot x + read, drawn independently per camera
//     (shot from `shot_noise`, read = exp(2.18 ln shot + 1.2) as in camera noise models);
//   - back to sRGB.
//
// Parameters: darkness, sky_darkness, sodium_fraction, lamp_spacing_m, lamp_offset_m,
// lamp_height_m, lamp_intensity, headlight_intensity, glow_intensity, glow_radius_m,
// shot_noise, camera_height_m.
class NightTranslator : public Translator {
 public:
  std::string id() const override { return "night"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return true; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
