#include "snow_translator.h"

#include <algorithm>
#include <cmath>

#include "particle_weather.h"
#include "rose/core/error.h"
#include "rose/translate/photometry.h"

namespace rose::translate {

namespace {

ParticleField snow_field(const WeatherSpec& w) {
  const double rate = w.get("snowfall_mm_h");
  if (rate <= 0.0) throw core::UsageError("snow: snowfall_mm_h must be positive");
  ParticleField field;
  field.per_m3 = w.get("flakes_per_m3");
  field.exposure_s = w.get("exposure_s");
  field.wind_m_s = w.get("wind_m_s");
  field.near_m = w.get("near_m");
  field.far_m = w.get("far_m");
  const double lambda = 2.55 * std::pow(rate, -0.48);  // Gunn-Marshall, per mm
  field.diameter_mm = [lambda](core::SplitMix64& random) {
    return std::clamp(1.0 - std::log(1.0 - random.uniform()) / lambda, 1.0, 12.0);
  };
  field.fall_speed_m_s = [](double diameter_mm) { return 0.8 * std::pow(diameter_mm, 0.16); };
  return field;
}

}  // namespace

TranslatedPair SnowTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                         std::uint64_t seed) const {
  const data::Calibration& rig = scene.calibration;
  const double beta = 2.996 / weather.get("visibility_m");
  const double ground_cover = weather.get("ground_cover");
  const double camera_height = weather.get("camera_height_m");
  const double opacity = weather.get("flake_opacity");
  const std::vector<RainDrop> flakes =
      place_particles(rig, scene.left.size(), snow_field(weather), seed);

  const cv::Vec3f light = estimate_atmospheric_light(scene.left);
  // Snow is white under the sky's light: the airlight's brightness, without its tint.
  const float brightness = std::max({light[0], light[1], light[2]});
  const cv::Vec3f snow_colour = cv::Vec3f::all(std::min(1.0f, 1.2f * brightness));

  ParticleWeatherLook look;
  look.extinction_per_m = beta;
  look.airlight = light;
  look.surface_amount = ground_cover;
  look.surface_colour = snow_colour;
  look.camera_height_m = camera_height;
  look.particle_colour = snow_colour;
  look.particle_opacity = opacity;
  look.discs = true;

  return photograph_pair(scene, render_particle_weather(scene, flakes, look), weather, seed);
}

}  // namespace rose::translate
