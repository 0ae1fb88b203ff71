#include "rose/translate/rain_streaks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rose/core/error.h"
#include "rose/core/procedural_noise.h"

namespace rose::translate {

std::vector<RainDrop> place_rain_drops(const data::Calibration& rig, cv::Size size,
                                       const WeatherSpec& w, std::uint64_t seed) {
  const double rate = w.get("rain_rate_mm_h");
  if (rate <= 0.0) throw core::UsageError("rain: rain_rate_mm_h must be positive");
  ParticleField field;
  field.per_m3 = w.get("density_coefficient") * std::pow(rate, 0.67);
  field.exposure_s = w.get("exposure_s");
  field.wind_m_s = w.get("wind_m_s");
  field.near_m = w.get("near_m");
  field.far_m = w.get("far_m");
  const double lambda = 4.1 * std::pow(rate, -0.21);  // Marshall-Palmer, per mm
  field.diameter_mm = [lambda](core::SplitMix64& random) {
    return std::min(4.0, 0.5 - std::log(1.0 - random.uniform()) / lambda);
  };
  field.fall_speed_m_s = [](double diameter_mm) {  // Atlas et al.
    return 9.65 - 10.3 * std::exp(-0.6 * diameter_mm);
  };
  return place_particles(rig, size, field, seed);
}

std::vector<RainDrop> place_particles(const data::Calibration& rig, cv::Size size,
                                      const ParticleField& field, std::uint64_t seed) {
  const double near = field.near_m, far = field.far_m;

  // The frustum of both views, padded so that streaks can enter from the edges.
  const double half_width = (std::max(rig.cx, size.width - rig.cx) + 0.5 * size.width) / rig.fx;
  const double top = (rig.cy + 0.3 * size.height) / rig.fy;
  const double bottom = (size.height - rig.cy) / rig.fy;
  const double cube = far * far * far - near * near * near;
  const double volume = 2.0 * half_width * (top + bottom) * cube / 3.0;
  const auto count = static_cast<std::size_t>(std::min(field.per_m3 * volume, 200000.0));

  core::SplitMix64 random(seed);
  std::vector<RainDrop> drops(count);
  for (RainDrop& drop : drops) {
    // Uniform in volume: Z has a density proportional to Z^2.
    drop.z = std::cbrt(near * near * near + random.uniform() * cube);
    drop.x = random.uniform(-half_width, half_width) * drop.z + 0.5 * rig.baseline_m;
    drop.y = random.uniform(-top, bottom) * drop.z;
    const double diameter_mm = field.diameter_mm(random);
    drop.dx = field.wind_m_s * field.exposure_s;
    drop.dy = field.fall_speed_m_s(diameter_mm) * field.exposure_s;
    drop.diameter_m = diameter_mm / 1000.0;
  }
  return drops;
}

cv::Mat1f render_rain_streaks(const std::vector<RainDrop>& drops, const cv::Mat1f& disparity,
                              const CameraView& view, const data::Calibration& rig,
                              double streak_opacity, bool discs, ParticleCover* strongest) {
  cv::Mat1f coverage(disparity.size(), 0.0f);
  // A drop's samples are drawn one after another, so a pixel's `own` coverage by the drop now
  // drawn (`owner`) is complete when the next drop reaches it; the largest one so far is kept.
  cv::Mat1f own;
  cv::Mat1i owner;
  if (strongest) {
    strongest->disparity = cv::Mat1f(disparity.size(), std::numeric_limits<float>::quiet_NaN());
    strongest->coverage = cv::Mat1f(disparity.size(), 0.0f);
    own = cv::Mat1f(disparity.size(), 0.0f);
    owner = cv::Mat1i(disparity.size(), -1);
  }
  const int width = disparity.cols, height = disparity.rows;
  auto project = [&](double x, double y, double z, double& u, double& v) {
    u = view.fx * (x - view.camera_x) / z + view.cx;
    v = view.fy * y / z + view.cy;
  };
  for (std::size_t index = 0; index < drops.size(); ++index) {
    const RainDrop& drop = drops[index];
    const auto id = static_cast<int>(index);
    const auto drop_disparity = static_cast<float>(rig.focal_baseline() / drop.z - rig.doffs);
    double u0, v0, u1, v1;
    project(drop.x, drop.y, drop.z, u0, v0);
    project(drop.x + drop.dx, drop.y + drop.dy, drop.z, u1, v1);
    const double length = std::hypot(u1 - u0, v1 - v0);
    // A drop narrower than a pixel covers only part of it.
    const double drop_width = view.fx * drop.diameter_m / drop.z;
    const double thickness = std::max(1.0, drop_width);
    const double alpha =
        std::min(0.9, streak_opacity * std::min(1.0, drop_width) / (0.15 * length + 1.0));
    // Two samples per pixel of length; each sample carries half of the pixel's opacity.
    const int samples = std::max(2, static_cast<int>(2.0 * length));
    const auto per_sample = static_cast<float>(1.0 - std::sqrt(1.0 - alpha));
    const int half = static_cast<int>(std::ceil(thickness / 2.0)) - 1;
    const int vertical_half = discs ? half : 0;
    for (int s = 0; s < samples; ++s) {
      const double t = s / static_cast<double>(samples - 1);
      const int u = static_cast<int>(std::lround(u0 + t * (u1 - u0)));
      const int v_centre = static_cast<int>(std::lround(v0 + t * (v1 - v0)));
      for (int v = std::max(0, v_centre - vertical_half);
           v <= std::min(height - 1, v_centre + vertical_half); ++v) {
        for (int x = std::max(0, u - half); x <= std::min(width - 1, u + half); ++x) {
          if (discs && (x - u) * (x - u) + (v - v_centre) * (v - v_centre) > half * half) continue;
          if (depth_of(disparity(v, x), rig) <= drop.z) continue;  // behind a nearer surface
          float& a = coverage(v, x);
          a += per_sample * (1.0f - a);
          if (!strongest) continue;
          if (owner(v, x) != id) {
            owner(v, x) = id;
            own(v, x) = 0.0f;
          }
          float& mine = own(v, x);
          mine += per_sample * (1.0f - mine);
          float& best = strongest->coverage(v, x);
          float& best_disparity = strongest->disparity(v, x);
          if (mine > best || (mine == best && drop_disparity > best_disparity)) {
            best = mine;
            best_disparity = drop_disparity;
          }
        }
      }
    }
  }
  return coverage;
}

}  // namespace rose::translate
