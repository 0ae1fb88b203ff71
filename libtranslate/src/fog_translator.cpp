#include "fog_translator.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rose/core/error.h"
#include "rose/core/procedural_noise.h"
#include "rose/translate/camera_model.h"
#include "rose/translate/photometry.h"

namespace rose::translate {

namespace {

cv::Mat1f grey_guide(const cv::Mat& rgb8) {
  cv::Mat grey;
  cv::cvtColor(rgb8, grey, cv::COLOR_RGB2GRAY);
  cv::Mat1f guide;
  grey.convertTo(guide, CV_32F, 1.0 / 255.0);
  return guide;
}

}  // namespace

TranslatedPair FogTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                        std::uint64_t seed) const {
  const double visibility = weather.get("visibility_m");
  if (visibility <= 0.0) throw core::UsageError("fog: visibility_m must be positive");
  const double beta = 2.996 / visibility;
  const double heterogeneity = weather.get("heterogeneity");
  const double scale = weather.get("heterogeneity_scale_m");
  const int radius = static_cast<int>(weather.get("guided_radius"));
  const double eps = weather.get("guided_eps");
  const data::Calibration& rig = scene.calibration;

  const cv::Mat3f left_linear = srgb_to_linear(scene.left);
  const cv::Vec3f light = estimate_atmospheric_light(scene.left);

  auto render = [&](const cv::Mat& image, cv::Mat3f linear, const cv::Mat1f& disparity,
                    const CameraView& view) {
    const cv::Mat1f distance = ray_distance(disparity, view, rig);
    // The density field varies over tens of metres: one sample per 2x2 pixels is plenty, and a
    // point seen by both views lands within a few centimetres of the same field sample.
    cv::Mat1f density(distance.size(), static_cast<float>(beta));
    if (heterogeneity > 0.0) {
      for (int v = 0; v < distance.rows; v += 2)
        for (int u = 0; u < distance.cols; u += 2) {
          const double z = depth_of(disparity(v, u), rig);
          if (!std::isfinite(z)) continue;
          const double x = (u - view.cx) * z / view.fx + view.camera_x;
          const double y = (v - view.cy) * z / view.fy;
          const double n =
              0.65 * core::value_noise(x / scale, y / scale, z / scale, seed) +
              0.35 * core::value_noise(2.7 * x / scale, 2.7 * y / scale, 2.7 * z / scale, seed + 1);
          const auto b =
              static_cast<float>(beta * std::max(0.0, 1.0 + heterogeneity * (2.0 * n - 1.0)));
          for (int dv = 0; dv < 2 && v + dv < distance.rows; ++dv)
            for (int du = 0; du < 2 && u + du < distance.cols; ++du) density(v + dv, u + du) = b;
        }
    }
    cv::Mat1f transmission(distance.size());
    for (int v = 0; v < distance.rows; ++v) {
      const float* l = distance[v];
      const float* b = density[v];
      float* t = transmission[v];
      for (int u = 0; u < distance.cols; ++u)
        t[u] = std::isfinite(l[u]) ? std::exp(-b[u] * l[u]) : 0.0f;
    }
    if (radius > 0) transmission = guided_filter(grey_guide(image), transmission, radius, eps);
    apply_scattering(linear, transmission, light);
    return linear;
  };

  StereoLight fogged;
  fogged.left = render(scene.left, left_linear, scene.left_disparity, CameraView::left(rig));
  fogged.right = render(scene.right, srgb_to_linear(scene.right), scene.right_disparity,
                        CameraView::right(rig));
  return photograph_pair(scene, fogged, weather, seed);
}

}  // namespace rose::translate
