#pragma once

// What rain and snow do to one view, given their particles: Koschmieder attenuation along the
// view's rays, a change of the road and other surfaces (wet darkening, snow cover), then the
// particles over everything, each drawn where the scene is farther than it.

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "rose/translate/camera_model.h"
#include "rose/translate/rain_streaks.h"
#include "rose/translate/wet_road.h"

namespace rose::translate {

struct ParticleWeatherLook {
  double extinction_per_m = 0.0;  // beta
  cv::Vec3f airlight;             // linear RGB
  // Surfaces blend towards surface_colour (black: darkening) by surface_amount on the road plane
  // (camera_height_m below the camera) and by a third of it elsewhere.
  double surface_amount = 0.0;
  cv::Vec3f surface_colour;
  double camera_height_m = 1.65;
  cv::Vec3f particle_colour;
  double particle_opacity = 1.0;
  bool discs = false;               // flakes; false: streaks
  std::optional<WetRoad> wet_road;  // reflections on the road, after the darkening
  std::uint64_t seed = 0;           // of the ripples
};

// The light of both views under the same particles, each with its own camera and dense disparity,
// and each view's off-surface pixels with what they show (a particle or a reflection).
StereoLight render_particle_weather(const StereoScene& scene,
                                    const std::vector<RainDrop>& particles,
                                    const ParticleWeatherLook& look);

}  // namespace rose::translate
