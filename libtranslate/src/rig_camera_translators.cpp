#include "rig_camera_translators.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rig_corruption.h"

namespace rose::translate {

namespace {

TranslatedPair with_right_gains(const StereoScene& scene, const cv::Scalar& gains) {
  return with_changed_right_view(
      scene, [&](cv::Mat3f& light) { cv::multiply(light, gains, light); }, /*camera_only=*/true);
}

// The normalised disc kernel of a circle of confusion (odd size): each tap weighs how much of its
// pixel lies inside the disc, so the blur grows smoothly with the diameter; 1 px or less is the
// identity.
cv::Mat1f circle_of_confusion_kernel(double diameter_px) {
  const double radius = std::max(diameter_px, 0.0) / 2.0;
  const int reach = static_cast<int>(std::ceil(radius));
  cv::Mat1f kernel(2 * reach + 1, 2 * reach + 1);
  for (int y = -reach; y <= reach; ++y)
    for (int x = -reach; x <= reach; ++x)
      kernel(y + reach, x + reach) =
          static_cast<float>(std::clamp(radius + 0.5 - std::hypot(x, y), 0.0, 1.0));
  kernel /= cv::sum(kernel)[0];
  return kernel;
}

}  // namespace

TranslatedPair ExposureMismatchTranslator::translate(const StereoScene& scene,
                                                     const WeatherSpec& weather,
                                                     std::uint64_t) const {
  const double gain = std::exp2(weather.get("exposure_ev"));
  return with_right_gains(scene, cv::Scalar(gain, gain, gain));
}

TranslatedPair WhiteBalanceMismatchTranslator::translate(const StereoScene& scene,
                                                         const WeatherSpec& weather,
                                                         std::uint64_t) const {
  const double half = weather.get("white_balance_stops") / 2.0;
  return with_right_gains(scene, cv::Scalar(std::exp2(half), 1.0, std::exp2(-half)));  // RGB
}

TranslatedPair DefocusTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                            std::uint64_t) const {
  const cv::Mat1f kernel = circle_of_confusion_kernel(weather.get("coc_diameter_px"));
  return with_changed_right_view(
      scene,
      [&](cv::Mat3f& light) {
        cv::filter2D(light, light, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REFLECT);
      },
      /*camera_only=*/true);
}

}  // namespace rose::translate
