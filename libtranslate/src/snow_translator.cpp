#include "snow_translator.h"

#include <algorithm>
#include <cmath>

#include "rose/data/error.h"
#include "rose/translate/photometry.h"
#include "rose/translate/rain_streaks.h"

namespace rose::translate {

namespace {

ParticleField snow_field(const WeatherSpec& w) {
  const double rate = w.get("snowfall_mm_h");
  if (rate <= 0.0) throw data::UsageError("snow: snowfall_mm_h must be positive");
  ParticleField field;
  field.per_m3 = w.get("flakes_per_m3");
  field.exposure_s = w.get("exposure_s", 0.008);
  field.wind_m_s = w.get("wind_m_s", 1.5);
  field.near_m = w.get("near_m", 0.8);
  field.far_m = w.get("far_m", 15.0);
  const double lambda = 2.55 * std::pow(rate, -0.48);  // Gunn-Marshall, per mm
  field.diameter_mm = [lambda](data::SplitMix64& random) {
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
  const double ground_cover = weather.get("ground_cover", 0.3);
  const double camera_height = weather.get("camera_height_m", 1.65);
  const double opacity = weather.get("flake_opacity", 0.8);
  const std::vector<RainDrop> flakes = place_particles(rig, scene.left.size(), snow_field(weather), seed);

  const cv::Vec3f light = estimate_atmospheric_light(scene.left);
  // Snow is white under the sky's light: the airlight's brightness, without its tint.
  const float brightness = std::max({light[0], light[1], light[2]});
  const cv::Vec3f snow_colour = cv::Vec3f::all(std::min(1.0f, 1.2f * brightness));

  auto render = [&](cv::Mat3f linear, const cv::Mat1f& disparity, const CameraView& view) {
    const cv::Mat1f distance = ray_distance(disparity, view, rig);
    cv::Mat1f transmission(distance.size());
    for (int v = 0; v < linear.rows; ++v) {
      for (int u = 0; u < linear.cols; ++u) {
        const float l = distance(v, u);
        transmission(v, u) = std::isfinite(l) ? static_cast<float>(std::exp(-beta * l)) : 0.0f;
        if (!std::isfinite(l)) continue;
        const double road = road_plane_weight(disparity(v, u), v, view, rig, camera_height);
        const auto cover = static_cast<float>(ground_cover * (road + (1.0 - road) / 3.0));
        linear(v, u) = linear(v, u) * (1.0f - cover) + snow_colour * cover;
      }
    }
    apply_scattering(linear, transmission, light);
    const cv::Mat1f coverage = render_rain_streaks(flakes, disparity, view, rig, opacity, true);
    for (int v = 0; v < linear.rows; ++v)
      for (int u = 0; u < linear.cols; ++u) {
        const float a = coverage(v, u);
        if (a > 0.0f) linear(v, u) = linear(v, u) * (1.0f - a) + snow_colour * a;
      }
    return linear_to_srgb(linear);
  };

  TranslatedPair pair;
  pair.left = render(srgb_to_linear(scene.left), scene.left_disparity, CameraView::left(rig));
  pair.right = render(srgb_to_linear(scene.right), scene.right_disparity, CameraView::right(rig));
  return pair;
}

}  // namespace rose::translate
