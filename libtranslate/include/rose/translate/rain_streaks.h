#pragma once

// Falling particles placed in 3-D (rain drops, snow flakes) and their motion-blurred images as each
// camera of the rig sees them (the geometry of the rain and snow translators, public so that it
// can be checked on its own).

#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "rose/core/procedural_noise.h"
#include "rose/translate/scene_geometry.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {

struct RainDrop {
  double x, y, z;  // position at the start of the exposure, rig (left camera) frame, metres
  double dx, dy;   // motion during the exposure, metres
  double diameter_m;
};

// What fills the air: particles per m^3 in the frustum between near_m and far_m, how a diameter is
// drawn and how fast a particle of that diameter falls; wind and exposure move it sideways/down.
struct ParticleField {
  double per_m3 = 0.0;
  double near_m = 1.0, far_m = 20.0;
  double exposure_s = 0.008, wind_m_s = 1.0;
  std::function<double(core::SplitMix64&)> diameter_mm;
  std::function<double(double diameter_mm)> fall_speed_m_s;
};

// Particles uniform in the volume of both views' frustum (padded so that streaks can enter from
// the edges), at most 200,000.
std::vector<RainDrop> place_particles(const data::Calibration& rig, cv::Size image_size,
                                      const ParticleField& field, std::uint64_t seed);

// Drops in the frustum between near_m and far_m: density_coefficient * R^0.67 per m^3 for a rain
// rate R (rain_rate_mm_h), Marshall-Palmer diameters, Atlas fall speeds, wind_m_s and exposure_s.
std::vector<RainDrop> place_rain_drops(const data::Calibration& rig, cv::Size image_size,
                                       const WeatherSpec& weather, std::uint64_t seed);

// Of each pixel of a view, the particle that covers it most (the nearer one of two alike): what
// the pixel shows off the surface (TranslatedPair::left_content).
struct ParticleCover {
  cv::Mat1f disparity;  // the rig's, f B / Z - doffs, of the particle; NaN where none covers
  cv::Mat1f coverage;   // that particle's own coverage (0..1), the same at its match in each view
};

// The streaks' coverage (0..1) in one view. A streak is the drop's 3-D segment projected with the
// view's camera, as wide as the drop's projected diameter (at least 1 px; a narrower drop covers
// that fraction of the pixel), with an opacity that falls as the same light spreads over a longer
// streak; pixels where the scene (the view's dense
// disparity) is nearer than the drop are not covered. With `discs`, each sample covers a disc
// of the projected diameter instead of a horizontal run (snow flakes, wider than they fall).
// `strongest`, when given, receives of each pixel the particle that covers it most.
cv::Mat1f render_rain_streaks(const std::vector<RainDrop>& drops, const cv::Mat1f& disparity,
                              const CameraView& view, const data::Calibration& rig,
                              double streak_opacity, bool discs = false,
                              ParticleCover* strongest = nullptr);

}  // namespace rose::translate
