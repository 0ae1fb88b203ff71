#pragma once

// The camera every physics weather is photographed with, applied to each view on its own, with
// the view's own random draw (a real rig's two sensors are independent):
//   1. vignetting: light falls off towards the corners as 1 - vignetting * rho^2 (rho = 1 at the
//      corner);
//   2. auto-exposure: the view's mean luminance is metered and brought to exposure_target by a
//      longer exposure (up to max_exposure_s) and then by analogue gain (up to max_gain), each
//      view with a gain mismatch drawn from a normal of relative sigma gain_mismatch;
//   3. motion blur: the car moves forward by speed_m_s x exposure during the exposure, so the
//      point seen at pixel p slides along the ray from the view's principal point by
//      |p - c| s / Z; the same 3-D motion in both views (optional: speed 0 turns it off);
//   4. sensor noise, Poisson-Gaussian in electrons: full scale at base exposure is full_well_e
//      electrons, shot noise is Poisson in the electrons collected (a longer exposure collects
//      more), read noise read_noise_e electrons before the analogue gain, which amplifies both;
//      the sensor saturates at full well;
//   5. quantisation to adc_bits, sRGB encoding to 8 bit, and optionally JPEG at jpeg_quality.
// So fog's low contrast and night's low light cost signal-to-noise as they do in real footage.
//
// Clear daylight at base exposure (base_exposure_s, gain 1) is the clear image itself: the
// translators' light is in those units.
//
// A preset takes the camera with `camera: true`; its parameters are then the camera_* keys below
// (camera_parameter_defaults), which severities may override and --set may change.

#include <cstdint>
#include <functional>
#include <map>
#include <opencv2/core.hpp>
#include <string>

#include "rose/data/calibration.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/translator.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {

struct CameraModel {
  double exposure_target = 0.18;  // mean linear luminance auto-exposure aims for
  double base_exposure_s = 0.005;
  double max_exposure_s = 0.03;
  double max_gain = 16.0;
  double gain_mismatch = 0.02;
  double full_well_e = 6000.0;
  double read_noise_e = 10.0;
  double vignetting = 0.2;
  double speed_m_s = 0.0;
  int adc_bits = 10;
  int jpeg_quality = 0;  // 0: no compression

  // From a resolved spec's camera_* keys (the defaults where a key is absent).
  static CameraModel from(const WeatherSpec& weather);
};

// What auto-exposure chose for a view: the exposure time relative to base, and the analogue gain.
struct Exposure {
  double time_ratio = 1.0;
  double gain = 1.0;
};

// The exposure for a mean luminance (after vignetting) and the view's mismatch factor.
Exposure choose_exposure(const CameraModel& camera, double mean_luminance, double mismatch = 1.0);

// One view through the camera: `light` (linear RGB, the units above) -> CV_8UC3 sRGB. `disparity`
// is the view's dense disparity (motion blur needs depth; may be empty when speed is 0).
cv::Mat photograph(cv::Mat3f light, const cv::Mat1f& disparity, const CameraView& view,
                   const data::Calibration& rig, const CameraModel& camera, std::uint64_t seed);

// A weather's light in both views (linear RGB, in the units above), before the camera.
struct StereoLight {
  cv::Mat3f left, right;
  cv::Mat1b left_off_surface, right_off_surface;  // see TranslatedPair
  OffSurfaceContent left_content, right_content;  // see TranslatedPair
};

// Per-view optics between the scene and the sensor (drops on the lens), applied to one view's light
// in place; view 0 is the left camera, 1 the right one, each with its own seed.
using LensEffect = std::function<void(cv::Mat3f& light, int view, std::uint64_t seed)>;

// Both views through the camera, each with its own draw. The pair before any per-view effect is
// kept as the scene-attached part (TranslatedPair::scene_left / scene_right).
TranslatedPair photograph_pair(const StereoScene& scene, const StereoLight& light,
                               const WeatherSpec& weather, std::uint64_t seed,
                               const LensEffect& lens = {});

// The camera_* parameters with their defaults and valid ranges, merged into every preset that
// has `camera: true`.
struct CameraParameter {
  double value, min, max;
};
const std::map<std::string, CameraParameter>& camera_parameter_defaults();

}  // namespace rose::translate
