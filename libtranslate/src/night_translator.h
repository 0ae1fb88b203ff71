#pragma once

#include "rose/translate/translator.h"

namespace rose::translate {

// Night, in linear light:
//   - the daylight image (taken as albedo x daylight) is scaled down by `darkness`, the sky by a
//     further `sky_darkness`, with a white balance shifted towards sodium street light
//     (`sodium_fraction`);
//   - street lamps stand in 3-D along both sides of the road (lamp_offset_m, lamp_height_m above
//     the road, every lamp_spacing_m, shared by the pair) and shine down (a cos^3 lobe); the ego
//     car's headlights sit at the camera; each lights the 3-D surface points with inverse-square
//     falloff (headlights in a forward cone), so both views see the same pools of light;
//   - lamps visible in a view (not behind a nearer surface) glow: a halo whose size follows 1/Z,
//     at the lamp's depth (pixels where it is a tenth or more of the light are off the surface);
//   - light above full scale spreads into glare (bloom_intensity, bloom_radius_px): the lens's
//     scatter, so a per-view effect, not part of the scene;
//   - then the camera model (camera_model.h): auto-exposure, the gain's noise, drawn
//     independently per camera, and the longer exposure's motion blur.
//
// Parameters: darkness, sky_darkness, sodium_fraction, lamp_spacing_m, lamp_offset_m,
// lamp_height_m, lamp_intensity, headlight_intensity, glow_intensity, glow_radius_m,
// bloom_intensity, bloom_radius_px, camera_height_m, and the camera's camera_*.
class NightTranslator : public Translator {
 public:
  std::string id() const override { return "night"; }
  std::string version() const override { return "3"; }
  bool needs_depth() const override { return true; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
