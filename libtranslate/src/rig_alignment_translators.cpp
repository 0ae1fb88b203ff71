#include "rig_alignment_translators.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rig_corruption.h"
#include "rose/translate/scene_geometry.h"

namespace rose::translate {

namespace {

// The pair with its right view mapped by `affine` (source pixel -> destination pixel).
TranslatedPair with_warped_right_view(const StereoScene& scene, const cv::Matx23d& affine) {
  return with_changed_right_view(
      scene,
      [&](cv::Mat3f& light) {
        cv::Mat3f warped;
        cv::warpAffine(light, warped, cv::Mat(affine), light.size(), cv::INTER_LINEAR,
                       cv::BORDER_REPLICATE);
        light = warped;
      },
      /*camera_only=*/false);
}

}  // namespace

TranslatedPair VerticalShiftTranslator::translate(const StereoScene& scene,
                                                  const WeatherSpec& weather, std::uint64_t) const {
  const double shift = weather.get("vertical_shift_px");
  return with_warped_right_view(scene, cv::Matx23d(1, 0, 0, 0, 1, shift));
}

TranslatedPair RotationTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                             std::uint64_t) const {
  const CameraView right = CameraView::right(scene.calibration);
  // With y pointing down, this turns the view counter-clockwise as displayed for a positive angle
  // (OpenCV's getRotationMatrix2D convention, in double precision about the principal point).
  const double angle = weather.get("rotation_deg") * CV_PI / 180.0;
  const double c = std::cos(angle), s = std::sin(angle);
  return with_warped_right_view(scene, cv::Matx23d(c, s, (1 - c) * right.cx - s * right.cy,  //
                                                   -s, c, s * right.cx + (1 - c) * right.cy));
}

}  // namespace rose::translate
