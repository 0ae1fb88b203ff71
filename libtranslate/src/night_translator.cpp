#include "night_translator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "rose/core/procedural_noise.h"
#include "rose/translate/camera_model.h"
#include "rose/translate/photometry.h"

namespace rose::translate {

namespace {

// A halo making up more than this share of a pixel's light moves what the pixel shows to the
// lamp's depth.
constexpr float kVisibleHalo = 0.02f;

struct Light {
  cv::Vec3d position;  // rig frame, metres
  double intensity;
};

std::vector<Light> place_lamps(const WeatherSpec& w, std::uint64_t seed) {
  const double spacing = w.get("lamp_spacing_m");
  const double offset = w.get("lamp_offset_m");
  const double height = w.get("lamp_height_m") - w.get("camera_height_m");
  const double intensity = w.get("lamp_intensity");
  core::SplitMix64 random(seed);
  std::vector<Light> lamps;
  if (spacing <= 0.0 || intensity <= 0.0) return lamps;
  for (const double side : {-1.0, 1.0}) {
    for (double z = random.uniform(2.0, spacing); z < 120.0;
         z += spacing * random.uniform(0.8, 1.2))
      lamps.push_back({{side * offset, -height, z}, intensity * random.uniform(0.7, 1.0)});
  }
  return lamps;
}

}  // namespace

TranslatedPair NightTranslator::translate(const StereoScene& scene, const WeatherSpec& weather,
                                          std::uint64_t seed) const {
  const data::Calibration& rig = scene.calibration;
  const double darkness = weather.get("darkness");
  const double sky_darkness = weather.get("sky_darkness");
  const double sodium = std::clamp(weather.get("sodium_fraction"), 0.0, 1.0);
  const double headlight = weather.get("headlight_intensity");
  const double glow_intensity = weather.get("glow_intensity");
  const double glow_radius = weather.get("glow_radius_m");
  const double bloom = weather.get("bloom_intensity");
  const double bloom_radius = weather.get("bloom_radius_px");
  const double camera_height = weather.get("camera_height_m");

  const cv::Vec3d sodium_colour(1.0, 0.62, 0.28), led_colour(1.0, 0.97, 0.92);
  const cv::Vec3d lamp_colour = sodium_colour * sodium + led_colour * (1.0 - sodium);
  const cv::Vec3d ambient_colour =
      cv::Vec3d(0.75, 0.8, 1.0) * (1.0 - 0.5 * sodium) + lamp_colour * (0.5 * sodium);
  const cv::Vec3d headlight_colour(1.0, 0.95, 0.85);
  const std::vector<Light> lamps = place_lamps(weather, seed);
  // Headlights: two sources 0.7 m above the road, 0.75 m either side of the camera.
  const std::vector<Light> headlights = {
      {{-0.75, camera_height - 0.7, 0.0}, headlight},
      {{0.75 + rig.baseline_m, camera_height - 0.7, 0.0}, headlight}};

  // `halo_share` receives the share of each pixel's light that is a lamp's halo, `content` the
  // lamp whose halo gives the pixel most light: its disparity and that light.
  auto render = [&](const cv::Mat& image, const cv::Mat1f& disparity, const CameraView& view,
                    cv::Mat1f* halo_share, OffSurfaceContent* content) {
    cv::Mat3f linear = srgb_to_linear(image);
    for (int v = 0; v < linear.rows; ++v) {
      for (int u = 0; u < linear.cols; ++u) {
        const double z = depth_of(disparity(v, u), rig);
        cv::Vec3f& pixel = linear(v, u);
        if (!std::isfinite(z)) {
          pixel *= static_cast<float>(darkness * sky_darkness);
          continue;
        }
        const cv::Vec3d point((u - view.cx) * z / view.fx + view.camera_x,
                              (v - view.cy) * z / view.fy, z);
        cv::Vec3d light = ambient_colour * darkness;
        for (const Light& lamp : lamps) {
          const cv::Vec3d offset = point - lamp.position;
          // Street lamps shine down: a cos^3 lobe about the vertical (y points down).
          const double distance2 = offset.dot(offset) + 4.0;
          const double down = std::max(0.0, offset[1]) / std::sqrt(distance2);
          light += lamp_colour * (lamp.intensity * down * down * down / distance2);
        }
        for (const Light& lamp : headlights) {
          const cv::Vec3d offset = point - lamp.position;
          const double distance2 = offset.dot(offset) + 1.0;
          const double forward = offset[2] / std::sqrt(distance2);
          const double cone = std::exp(-std::pow((1.0 - std::max(forward, 0.0)) / 0.06, 2.0));
          light += headlight_colour * (lamp.intensity * cone / distance2);
        }
        for (int c = 0; c < 3; ++c) pixel[c] = static_cast<float>(pixel[c] * light[c]);
      }
    }
    // Halos around the lamps this view can see: light scattered near the lamp, at its depth.
    cv::Mat1f halo(linear.size(), 0.0f);
    content->disparity = cv::Mat1f(linear.size(), std::numeric_limits<float>::quiet_NaN());
    content->amount = cv::Mat1f(linear.size(), 0.0f);
    for (const Light& lamp : lamps) {
      const double z = lamp.position[2];
      const double u = view.fx * (lamp.position[0] - view.camera_x) / z + view.cx;
      const double v = view.fy * lamp.position[1] / z + view.cy;
      const int ui = static_cast<int>(std::lround(u)), vi = static_cast<int>(std::lround(v));
      if (ui < 0 || vi < 0 || ui >= linear.cols || vi >= linear.rows) continue;
      if (depth_of(disparity(vi, ui), rig) < z - 0.5) continue;  // behind a nearer surface
      const double sigma = std::max(1.0, view.fx * glow_radius / z);
      const int reach = static_cast<int>(std::ceil(3.0 * sigma));
      const auto lamp_disparity = static_cast<float>(rig.focal_baseline() / z - rig.doffs);
      for (int y = std::max(0, vi - reach); y <= std::min(linear.rows - 1, vi + reach); ++y)
        for (int x = std::max(0, ui - reach); x <= std::min(linear.cols - 1, ui + reach); ++x) {
          const double r2 = (x - u) * (x - u) + (y - v) * (y - v);
          const auto glow =
              static_cast<float>(glow_intensity * std::exp(-r2 / (2.0 * sigma * sigma)));
          halo(y, x) += glow;
          if (glow > content->amount(y, x)) {
            content->amount(y, x) = glow;
            content->disparity(y, x) = lamp_disparity;
          }
        }
    }
    for (int y = 0; y < linear.rows; ++y)
      for (int x = 0; x < linear.cols; ++x) {
        const float g = halo(y, x);
        if (g <= 0.0f) continue;
        cv::Vec3f& pixel = linear(y, x);
        const float before = pixel[0] + pixel[1] + pixel[2];
        for (int c = 0; c < 3; ++c) pixel[c] += g * static_cast<float>(lamp_colour[c]);
        halo(y, x) = 1.0f - before / std::max(pixel[0] + pixel[1] + pixel[2], 1e-12f);
      }
    *halo_share = halo;
    // Only where the halo is a visible part of the light is it what the pixel shows.
    content->disparity.setTo(std::numeric_limits<float>::quiet_NaN(), halo <= kVisibleHalo);
    content->amount.setTo(0.0f, halo <= kVisibleHalo);
    return linear;
  };

  StereoLight night;
  cv::Mat1f left_halo, right_halo;
  night.left = render(scene.left, scene.left_disparity, CameraView::left(rig), &left_halo,
                      &night.left_content);
  night.right = render(scene.right, scene.right_disparity, CameraView::right(rig), &right_halo,
                       &night.right_content);
  // Where a halo is a visible part of the light, a view shows the lamp's depth, not the surface's.
  night.left_off_surface = left_halo > kVisibleHalo;
  night.right_off_surface = right_halo > kVisibleHalo;
  // Bloom and glare: light above the sensor's full scale spreads into a wide halo by the lens's
  // own scatter, so lamps and lit surfaces veil their surroundings in each view.
  LensEffect glare;
  if (bloom > 0.0)
    glare = [&](cv::Mat3f& light, int, std::uint64_t) { add_bloom(light, bloom_radius, bloom); };
  return photograph_pair(scene, night, weather, seed, glare);
}

}  // namespace rose::translate
