#include "rain_translator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "particle_weather.h"
#include "rose/translate/photometry.h"
#include "rose/translate/rain_streaks.h"

namespace rose::translate {


TranslatedPair RainTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                         std::uint64_t seed) const {
  const data::Calibration& rig = scene.calibration;
  const double rate = weather.get("rain_rate_mm_h");
  const double beta = 0.312 * std::pow(rate, 0.67) / 1000.0;  // per metre
  const double wetness = weather.get("wetness", 0.25);
  const double camera_height = weather.get("camera_height_m", 1.65);
  const double opacity = weather.get("streak_opacity", 2.0);
  const std::vector<RainDrop> drops = place_rain_drops(rig, scene.left.size(), weather, seed);

  const cv::Vec3f light = estimate_atmospheric_light(scene.left);
  ParticleWeatherLook look;
  look.extinction_per_m = beta;
  look.airlight = light;
  look.surface_amount = wetness;  // wet surfaces darken: a blend towards black
  look.surface_colour = cv::Vec3f(0.0f, 0.0f, 0.0f);
  look.camera_height_m = camera_height;
  look.particle_colour = light * 1.15f;
  look.particle_opacity = opacity;

  return render_particle_weather(scene, drops, look);
}

}  // namespace rose::translate
