#include "rose/translate/lens_drops.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "rose/core/procedural_noise.h"

namespace rose::translate {

void add_lens_drops(cv::Mat3f& light, const LensDrops& drops, std::uint64_t seed) {
  const double area = static_cast<double>(light.cols) * light.rows / (1242.0 * 375.0);
  core::SplitMix64 random(seed);
  // A fractional count keeps its expectation: the remainder is the chance of one more drop.
  const double expected = drops.count * area;
  const int count =
      static_cast<int>(expected) + (random.uniform() < expected - std::floor(expected));
  if (count <= 0) return;
  cv::Mat3f scene;
  cv::GaussianBlur(light, scene, cv::Size(), std::max(0.5, drops.blur_px));
  const double edge = std::max(1.0, drops.blur_px);  // the rim is as soft as the defocus
  for (int i = 0; i < count; ++i) {
    const double cx = random.uniform(0.0, light.cols), cy = random.uniform(0.0, light.rows);
    const double radius = std::max(
        2.0, drops.radius_fraction * light.rows * std::exp(drops.radius_spread * random.normal()));
    const int x0 = std::max(0, static_cast<int>(cx - radius - edge));
    const int x1 = std::min(light.cols - 1, static_cast<int>(cx + radius + edge));
    const int y0 = std::max(0, static_cast<int>(cy - radius - edge));
    const int y1 = std::min(light.rows - 1, static_cast<int>(cy + radius + edge));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double dx = x - cx, dy = y - cy;
        const double distance = std::hypot(dx, dy);
        const double alpha = std::clamp((radius + 0.5 * edge - distance) / edge, 0.0, 1.0);
        if (alpha <= 0.0) continue;
        const double rho = std::min(1.0, distance / radius);
        // Flipped and magnified: the drop's far side shows what lies on this side of it.
        const double sx = std::clamp(cx - dx * drops.magnification, 0.0, light.cols - 1.0);
        const double sy = std::clamp(cy - dy * drops.magnification, 0.0, light.rows - 1.0);
        const auto rim = static_cast<float>(1.0 - 0.6 * std::pow(rho, 6.0));
        const cv::Vec3f seen = scene(static_cast<int>(sy), static_cast<int>(sx)) * rim;
        const auto a = static_cast<float>(alpha);
        light(y, x) = light(y, x) * (1.0f - a) + seen * a;
      }
  }
}

}  // namespace rose::translate
