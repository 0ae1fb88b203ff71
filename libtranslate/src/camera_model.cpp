#include "rose/translate/camera_model.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "rose/core/procedural_noise.h"
#include "rose/data/image_io.h"
#include "rose/translate/photometry.h"

namespace rose::translate {

namespace {

constexpr int kNormalBits = 12;

// Standard normal quantiles at (i + 0.5) / 4096: a sensor-noise draw is a 12-bit index into it,
// five per 64-bit random number, which keeps the noise of a KITTI frame (1.4 M draws) to a few
// milliseconds; the tails are cut at 3.5 sigma, well beyond what an 8-bit image resolves.
const std::array<float, 1 << kNormalBits>& normal_quantiles() {
  static const std::array<float, 1 << kNormalBits> table = [] {
    std::array<float, 1 << kNormalBits> t{};
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double p = (static_cast<double>(i) + 0.5) / static_cast<double>(t.size());
      double low = -8.0, high = 8.0;  // Phi(x) = erfc(-x / sqrt 2) / 2, inverted by bisection
      for (int step = 0; step < 60; ++step) {
        const double mid = 0.5 * (low + high);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? low : high) = mid;
      }
      t[i] = static_cast<float>(0.5 * (low + high));
    }
    return t;
  }();
  return table;
}

class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : random_(seed) {}
  float next() {
    if (left_ == 0) {
      bits_ = random_.next();
      left_ = 64 / kNormalBits;
    }
    const auto index = static_cast<std::size_t>(bits_ & ((1u << kNormalBits) - 1));
    bits_ >>= kNormalBits;
    --left_;
    return table_[index];
  }

 private:
  core::SplitMix64 random_;
  const std::array<float, 1 << kNormalBits>& table_ = normal_quantiles();
  std::uint64_t bits_ = 0;
  int left_ = 0;
};

void vignette(cv::Mat3f& image, const CameraView& view, double strength) {
  if (strength <= 0.0) return;
  const double corner2 =
      std::max({view.cx * view.cx, (image.cols - 1 - view.cx) * (image.cols - 1 - view.cx)}) +
      std::max({view.cy * view.cy, (image.rows - 1 - view.cy) * (image.rows - 1 - view.cy)});
  for (int v = 0; v < image.rows; ++v) {
    const double dv2 = (v - view.cy) * (v - view.cy);
    cv::Vec3f* row = image[v];
    for (int u = 0; u < image.cols; ++u) {
      const double rho2 = ((u - view.cx) * (u - view.cx) + dv2) / corner2;
      row[u] *= static_cast<float>(std::max(0.0, 1.0 - strength * rho2));
    }
  }
}

double mean_luminance(const cv::Mat3f& image) {
  double sum = 0.0;
  std::size_t count = 0;
  for (int v = 0; v < image.rows; v += 4) {
    const cv::Vec3f* row = image[v];
    for (int u = 0; u < image.cols; u += 4, ++count)
      sum += 0.2126 * row[u][0] + 0.7152 * row[u][1] + 0.0722 * row[u][2];
  }
  return count ? sum / static_cast<double>(count) : 0.0;
}

// Half of a blurred pixel's sources lie beyond it, seen from the principal point, and may fall
// outside the image: they take its border.
cv::Vec3f bilinear(const cv::Mat3f& image, float x, float y) {
  x = std::clamp(x, 0.0f, static_cast<float>(image.cols - 1));
  y = std::clamp(y, 0.0f, static_cast<float>(image.rows - 1));
  const int x0 = std::min(static_cast<int>(x), image.cols - 2);
  const int y0 = std::min(static_cast<int>(y), image.rows - 2);
  const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
  const cv::Vec3f* top = image[y0] + x0;
  const cv::Vec3f* bottom = image[y0 + 1] + x0;
  return (top[0] * (1.0f - fx) + top[1] * fx) * (1.0f - fy) +
         (bottom[0] * (1.0f - fx) + bottom[1] * fx) * fy;
}

// Forward motion by `travel_m` during the exposure, centred on the labelled instant: the point
// seen at p then is seen at c + (p - c)(1 + travel t / Z) at time t, and the pixel averages over
// t in [-1/2, 1/2]. Centred, a blurred point's centroid stays where its disparity says to first
// order; an exposure that ended at the labelled instant would put it half a streak away.
cv::Mat3f motion_blur(const cv::Mat3f& image, const cv::Mat1f& disparity, const CameraView& view,
                      const data::Calibration& rig, double travel_m) {
  cv::Mat3f blurred = image.clone();
  if (image.cols < 2 || image.rows < 2) return blurred;
  // travel / Z = travel (d + doffs) / (f B), without a division per pixel.
  const double per_disparity = travel_m / rig.focal_baseline();
  const auto cx = static_cast<float>(std::clamp(view.cx, 0.0, image.cols - 1.0));
  const auto cy = static_cast<float>(std::clamp(view.cy, 0.0, image.rows - 1.0));
  for (int v = 0; v < image.rows; ++v) {
    const float* d = disparity[v];
    cv::Vec3f* out = blurred[v];
    const float dv = static_cast<float>(v) - cy;
    for (int u = 0; u < image.cols; ++u) {
      const double shifted = d[u] + rig.doffs;
      if (shifted <= 1e-6) continue;  // the sky does not move
      const auto shrink = static_cast<float>(std::min(0.5, per_disparity * shifted));  // over t
      const float du = static_cast<float>(u) - cx;
      const float length = std::sqrt(du * du + dv * dv) * shrink;
      if (length < 0.5f) continue;
      // A sample every 2 px of the streak: bilinear samples that close leave no visible steps
      // under the sensor noise that follows.
      const int samples = std::min(10, static_cast<int>(std::ceil(length / 2.0f)) + 1);
      // The samples sit at scale 1 + shrink (1/2 - (k + 1/2) / samples) along p - c.
      const float step = shrink / static_cast<float>(samples);
      const float first = 1.0f + 0.5f * shrink - 0.5f * step;
      float x = cx + du * first, y = cy + dv * first;
      const float dx = -du * step, dy = -dv * step;
      cv::Vec3f sum(0, 0, 0);
      for (int k = 0; k < samples; ++k, x += dx, y += dy) sum += bilinear(image, x, y);
      out[u] = sum / static_cast<float>(samples);
    }
  }
  return blurred;
}

}  // namespace

const std::map<std::string, CameraParameter>& camera_parameter_defaults() {
  static const std::map<std::string, CameraParameter> defaults = [] {
    const CameraModel camera;
    return std::map<std::string, CameraParameter>{
        {"camera_exposure_target", {camera.exposure_target, 0.001, 1.0}},
        {"camera_base_exposure_s", {camera.base_exposure_s, 1e-5, 1.0}},
        {"camera_max_exposure_s", {camera.max_exposure_s, 1e-5, 1.0}},
        {"camera_max_gain", {camera.max_gain, 1.0, 1024.0}},
        {"camera_gain_mismatch", {camera.gain_mismatch, 0.0, 0.5}},
        {"camera_full_well_e", {camera.full_well_e, 10.0, 1e7}},
        {"camera_read_noise_e", {camera.read_noise_e, 0.0, 1000.0}},
        {"camera_vignetting", {camera.vignetting, 0.0, 1.0}},
        {"camera_speed_m_s", {camera.speed_m_s, 0.0, 100.0}},
        {"camera_adc_bits", {static_cast<double>(camera.adc_bits), 6.0, 16.0}},
        {"camera_jpeg_quality", {static_cast<double>(camera.jpeg_quality), 0.0, 100.0}},
        // 1: each camera photographs its own draw of the weather (independent_views.h).
        {"camera_independent_views", {0.0, 0.0, 1.0}}};
  }();
  return defaults;
}

CameraModel CameraModel::from(const WeatherSpec& weather) {
  CameraModel camera;
  camera.exposure_target = weather.get("camera_exposure_target");
  camera.base_exposure_s = weather.get("camera_base_exposure_s");
  camera.max_exposure_s = std::max(camera.base_exposure_s, weather.get("camera_max_exposure_s"));
  camera.max_gain = weather.get("camera_max_gain");
  camera.gain_mismatch = weather.get("camera_gain_mismatch");
  camera.full_well_e = weather.get("camera_full_well_e");
  camera.read_noise_e = weather.get("camera_read_noise_e");
  camera.vignetting = weather.get("camera_vignetting");
  camera.speed_m_s = weather.get("camera_speed_m_s");
  camera.adc_bits = static_cast<int>(std::lround(weather.get("camera_adc_bits")));
  camera.jpeg_quality = static_cast<int>(std::lround(weather.get("camera_jpeg_quality")));
  return camera;
}

Exposure choose_exposure(const CameraModel& camera, double mean_luminance, double mismatch) {
  const double wanted = camera.exposure_target * mismatch / std::max(mean_luminance, 1e-6);
  Exposure exposure;
  exposure.time_ratio = std::clamp(wanted, 1e-3, camera.max_exposure_s / camera.base_exposure_s);
  exposure.gain = std::clamp(wanted / exposure.time_ratio, 1.0, camera.max_gain);
  return exposure;
}

cv::Mat photograph(cv::Mat3f image, const cv::Mat1f& disparity, const CameraView& view,
                   const data::Calibration& rig, const CameraModel& camera, std::uint64_t seed) {
  core::SplitMix64 random(seed);
  const double mismatch = std::max(0.1, 1.0 + camera.gain_mismatch * random.normal());
  vignette(image, view, camera.vignetting);
  const Exposure exposure = choose_exposure(camera, mean_luminance(image), mismatch);
  const double travel = camera.speed_m_s * camera.base_exposure_s * exposure.time_ratio;
  if (travel > 0.0 && !disparity.empty()) image = motion_blur(image, disparity, view, rig, travel);

  NormalStream normals(random.next());
  const auto full_well = static_cast<float>(camera.full_well_e);
  const auto electrons_per_unit = static_cast<float>(camera.full_well_e * exposure.time_ratio);
  const auto read2 = static_cast<float>(camera.read_noise_e * camera.read_noise_e);
  const auto output_per_electron = static_cast<float>(exposure.gain / camera.full_well_e);
  const auto levels = static_cast<float>((1 << camera.adc_bits) - 1);
  float* values = reinterpret_cast<float*>(image.data);
  const std::size_t count = image.total() * 3;
  for (std::size_t i = 0; i < count; ++i) {
    const float electrons = std::min(full_well, std::max(0.0f, values[i]) * electrons_per_unit);
    const float noisy = electrons + std::sqrt(electrons + read2) * normals.next();
    const float output = std::clamp(noisy * output_per_electron, 0.0f, 1.0f);
    values[i] = std::round(output * levels) / levels;
  }
  cv::Mat srgb = linear_to_srgb(image);
  if (camera.jpeg_quality > 0)
    srgb = data::decode_image(data::encode_image(srgb, "jpg", camera.jpeg_quality), "jpg",
                              "the camera model's JPEG");
  return srgb;
}

TranslatedPair photograph_pair(const StereoScene& scene, const StereoLight& light,
                               const WeatherSpec& weather, std::uint64_t seed,
                               const LensEffect& lens) {
  const CameraModel camera = CameraModel::from(weather);
  const data::Calibration& rig = scene.calibration;
  TranslatedPair pair;
  pair.scene_left = light.left;
  pair.scene_right = light.right;
  pair.left_off_surface = light.left_off_surface;
  pair.right_off_surface = light.right_off_surface;
  pair.left_content = light.left_content;
  pair.right_content = light.right_content;
  const cv::Mat1f* disparities[2] = {&scene.left_disparity, &scene.right_disparity};
  const CameraView views[2] = {CameraView::left(rig), CameraView::right(rig)};
  cv::Mat* outputs[2] = {&pair.left, &pair.right};
  const cv::Mat3f* lights[2] = {&light.left, &light.right};
  for (int view = 0; view < 2; ++view) {
    // The clone is the sensor's copy: `light` stays the scene's.
    cv::Mat3f optics = lights[view]->clone();
    if (lens) lens(optics, view, core::mix_seed(seed, 100 + view));
    *outputs[view] = photograph(std::move(optics), *disparities[view], views[view], rig, camera,
                                core::mix_seed(seed, 200 + view));
  }
  return pair;
}

}  // namespace rose::translate
