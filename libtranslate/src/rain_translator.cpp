#include "rain_translator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "particle_weather.h"
#include "rose/core/procedural_noise.h"
#include "rose/translate/lens_drops.h"
#include "rose/translate/photometry.h"
#include "rose/translate/rain_streaks.h"

namespace rose::translate {

TranslatedPair RainTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                         std::uint64_t seed) const {
  const data::Calibration& rig = scene.calibration;
  const double rate = weather.get("rain_rate_mm_h");
  const double beta = 0.312 * std::pow(rate, 0.67) / 1000.0;  // per metre
  const double wetness = weather.get("wetness");
  const double camera_height = weather.get("camera_height_m");
  const double opacity = weather.get("streak_opacity");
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

  WetRoad road;
  road.reflectance = weather.get("road_reflectance");
  road.ripple_m = weather.get("ripple_m");
  road.ripple_scale_m = weather.get("ripple_scale_m");
  road.camera_height_m = camera_height;
  look.wet_road = road;
  look.seed = core::mix_seed(seed, 3);

  LensDrops lens;
  lens.count = weather.get("lens_drops");
  lens.radius_fraction = weather.get("lens_drop_radius");
  lens.blur_px = weather.get("lens_drop_blur_px");
  const LensEffect on_lens = [&lens](cv::Mat3f& view_light, int, std::uint64_t view_seed) {
    add_lens_drops(view_light, lens, view_seed);
  };
  return photograph_pair(scene, render_particle_weather(scene, drops, look), weather, seed,
                         on_lens);
}

}  // namespace rose::translate
