#include "rain_translator.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

  const cv::Mat3f left_linear = srgb_to_linear(scene.left);
  const cv::Vec3f light = estimate_atmospheric_light(scene.left);
  const cv::Vec3f streak_colour = light * 1.15f;

  auto render = [&](cv::Mat3f linear, const cv::Mat1f& disparity, const CameraView& view) {
    const cv::Mat1f distance = ray_distance(disparity, view, rig);
    cv::Mat1f transmission(distance.size());
    for (int v = 0; v < linear.rows; ++v) {
      for (int u = 0; u < linear.cols; ++u) {
        const float l = distance(v, u);
        transmission(v, u) = std::isfinite(l) ? static_cast<float>(std::exp(-beta * l)) : 0.0f;
        if (!std::isfinite(l)) continue;
        // Wet surfaces: strongest on the road plane, found from the 3-D point's height.
        const double road = road_plane_weight(disparity(v, u), v, view, rig, camera_height);
        linear(v, u) *= static_cast<float>(1.0 - wetness * (road + (1.0 - road) / 3.0));
      }
    }
    apply_scattering(linear, transmission, light);
    const cv::Mat1f coverage = render_rain_streaks(drops, disparity, view, rig, opacity);
    for (int v = 0; v < linear.rows; ++v)
      for (int u = 0; u < linear.cols; ++u) {
        const float a = coverage(v, u);
        if (a > 0.0f) linear(v, u) = linear(v, u) * (1.0f - a) + streak_colour * a;
      }
    return linear_to_srgb(linear);
  };

  TranslatedPair pair;
  pair.left = render(left_linear, scene.left_disparity, CameraView::left(rig));
  pair.right = render(srgb_to_linear(scene.right), scene.right_disparity, CameraView::right(rig));
  return pair;
}

}  // namespace rose::translate
