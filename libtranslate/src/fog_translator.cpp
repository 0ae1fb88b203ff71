#include "fog_translator.h"

#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "rose/data/error.h"
#include "rose/data/procedural_noise.h"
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
  if (visibility <= 0.0) throw data::UsageError("fog: visibility_m must be positive");
  const double beta = 2.996 / visibility;
  const double heterogeneity = weather.get("heterogeneity", 0.0);
  const double scale = weather.get("heterogeneity_scale_m", 40.0);
  const int radius = static_cast<int>(weather.get("guided_radius", 20.0));
  const double eps = weather.get("guided_eps", 1e-3);
  const data::Calibration& rig = scene.calibration;

  const cv::Mat3f left_linear = srgb_to_linear(scene.left);
  const cv::Vec3f light = estimate_atmospheric_light(left_linear);

  auto render = [&](const cv::Mat& image, cv::Mat3f linear, const cv::Mat1f& disparity,
                    const CameraView& view) {
    const cv::Mat1f distance = ray_distance(disparity, view, rig);
    cv::Mat1f transmission(distance.size());
    for (int v = 0; v < distance.rows; ++v) {
      for (int u = 0; u < distance.cols; ++u) {
        const float l = distance(v, u);
        if (!std::isfinite(l)) {
          transmission(v, u) = 0.0f;
          continue;
        }
        double local_beta = beta;
        if (heterogeneity > 0.0) {
          // The surface point in the rig's (left camera) frame: the same point for both views.
          const double z = depth_of(disparity(v, u), rig);
          const double x = (u - view.cx) * z / view.fx + view.camera_x;
          const double y = (v - view.cy) * z / view.fy;
          const double n = 0.65 * data::value_noise(x / scale, y / scale, z / scale, seed) +
                           0.35 * data::value_noise(2.7 * x / scale, 2.7 * y / scale,
                                                    2.7 * z / scale, seed + 1);
          local_beta *= std::max(0.0, 1.0 + heterogeneity * (2.0 * n - 1.0));
        }
        transmission(v, u) = static_cast<float>(std::exp(-local_beta * l));
      }
    }
    cv::Mat1f refined;
    cv::ximgproc::guidedFilter(grey_guide(image), transmission, refined, radius, eps);
    apply_scattering(linear, refined, light);
    return linear_to_srgb(linear);
  };

  TranslatedPair pair;
  pair.left = render(scene.left, left_linear, scene.left_disparity, CameraView::left(rig));
  pair.right = render(scene.right, srgb_to_linear(scene.right), scene.right_disparity,
                      CameraView::right(rig));
  return pair;
}

}  // namespace rose::translate
