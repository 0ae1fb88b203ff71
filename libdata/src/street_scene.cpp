#include "rose/data/street_scene.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "rose/data/procedural_noise.h"

namespace rose::data {

namespace {

constexpr double kCameraHeight = 1.65;  // metres above the road (the y axis points down)
constexpr double kFarLimit = 160.0;     // the road ends here; beyond is sky
constexpr double kRoadHalfWidth = 7.0;
constexpr double kSidewalkOuter = 10.0;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

using Random = SplitMix64;

// Octave noise stretched to use most of [0, 1]: averaging octaves alone leaves too little
// contrast at fine scales for stereo matching.
double fractal_noise(Vec3 p, double scale, std::uint64_t seed) {
  const double n = data::fractal_noise(p.x, p.y, p.z, scale, seed);
  return std::clamp(0.5 + 3.0 * (n - 0.5), 0.0, 1.0);
}

enum class Material { kBuilding, kCar, kPole };

struct Box {
  Vec3 low, high;
  Material material;
  Vec3 colour;        // base albedo, linear RGB
  int object_id = 0;  // cars: 1, 2, ...
  std::uint64_t seed = 0;
};

struct Scene {
  std::vector<Box> boxes;
  double dash_offset = 0.0;
  std::uint64_t seed = 0;
  Vec3 sun{-0.35, -0.8, 0.45};
  double grain = 1.0;  // texture_scale
};

Scene make_scene(std::uint64_t seed, int frame_index, double texture_scale) {
  Random random(mix_seed(seed, static_cast<std::uint64_t>(frame_index) + 1));
  Scene scene;
  scene.grain = texture_scale;
  scene.seed = random.next();
  scene.dash_offset = random.uniform(0.0, 9.0);
  const double sun_norm = std::sqrt(dot(scene.sun, scene.sun));
  scene.sun = scene.sun * (1.0 / sun_norm);

  // Buildings on both sides, in blocks with gaps, different setbacks and heights.
  for (const double side : {-1.0, 1.0}) {
    double z = random.uniform(-4.0, 2.0);
    while (z < 130.0) {
      const double length = random.uniform(8.0, 22.0);
      const double setback = random.uniform(0.0, 3.0);
      const double height = random.uniform(7.0, 24.0);
      const double inner = kSidewalkOuter + setback;
      Box box;
      box.material = Material::kBuilding;
      box.low = {side < 0 ? -inner - 14.0 : inner, kCameraHeight - height, z};
      box.high = {side < 0 ? -inner : inner + 14.0, kCameraHeight, z + length};
      box.colour = {random.uniform(0.25, 0.7), random.uniform(0.2, 0.6), random.uniform(0.15, 0.5)};
      box.seed = random.next();
      scene.boxes.push_back(box);
      z += length + random.uniform(0.5, 6.0);
    }
  }
  // Lamp posts along both sidewalks.
  for (const double side : {-1.0, 1.0}) {
    for (double z = random.uniform(3.0, 12.0); z < 110.0; z += random.uniform(14.0, 26.0)) {
      Box pole;
      pole.material = Material::kPole;
      const double x = side * 8.2;
      pole.low = {x - 0.1, kCameraHeight - 6.5, z - 0.1};
      pole.high = {x + 0.1, kCameraHeight, z + 0.1};
      pole.colour = {0.35, 0.36, 0.38};
      pole.seed = random.next();
      scene.boxes.push_back(pole);
    }
  }
  // Cars in four lanes (two of them parking lanes), never overlapping within a lane.
  const std::array<double, 4> lanes = {-5.4, -1.75, 1.75, 5.4};
  int car_id = 0;
  for (const double lane : lanes) {
    double z = random.uniform(5.0, 14.0);
    while (z < 70.0 && car_id < 12) {
      if (random.uniform(0.0, 1.0) < 0.6) {
        Box car;
        car.material = Material::kCar;
        const double width = random.uniform(1.7, 1.95);
        const double length = random.uniform(3.9, 4.8);
        const double height = random.uniform(1.4, 1.75);
        const double x = lane + random.uniform(-0.3, 0.3);
        car.low = {x - width / 2, kCameraHeight - height, z};
        car.high = {x + width / 2, kCameraHeight, z + length};
        car.colour = {random.uniform(0.05, 0.8), random.uniform(0.05, 0.8), random.uniform(0.05, 0.8)};
        car.object_id = ++car_id;
        car.seed = random.next();
        scene.boxes.push_back(car);
        z += length;
      }
      z += random.uniform(3.0, 12.0);
    }
  }
  return scene;
}

struct Hit {
  double depth = std::numeric_limits<double>::infinity();  // Z in camera coordinates
  Vec3 point;
  Vec3 normal;
  int box = -1;          // index into scene.boxes, -1 for the ground
  bool sky = true;
};

// Rays have direction (dx, dy, 1), so the ray parameter is the depth Z itself.
Hit trace(const Scene& scene, Vec3 origin, Vec3 direction) {
  Hit hit;
  if (direction.y > 1e-9) {
    const double t = (kCameraHeight - origin.y) / direction.y;
    if (t > 0.0 && t < kFarLimit) {
      hit.depth = t;
      hit.sky = false;
      hit.normal = {0, -1, 0};
      hit.box = -1;
    }
  }
  for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
    const Box& box = scene.boxes[i];
    double t_near = 0.0, t_far = hit.depth;
    int axis_near = -1;
    bool missed = false;
    const double o[3] = {origin.x, origin.y, origin.z};
    const double d[3] = {direction.x, direction.y, direction.z};
    const double lo[3] = {box.low.x, box.low.y, box.low.z};
    const double hi[3] = {box.high.x, box.high.y, box.high.z};
    for (int axis = 0; axis < 3 && !missed; ++axis) {
      if (std::abs(d[axis]) < 1e-12) {
        if (o[axis] < lo[axis] || o[axis] > hi[axis]) missed = true;
        continue;
      }
      double t0 = (lo[axis] - o[axis]) / d[axis];
      double t1 = (hi[axis] - o[axis]) / d[axis];
      if (t0 > t1) std::swap(t0, t1);
      if (t0 > t_near) {
        t_near = t0;
        axis_near = axis;
      }
      t_far = std::min(t_far, t1);
      if (t_near > t_far) missed = true;
    }
    if (missed || axis_near < 0 || t_near >= hit.depth) continue;
    hit.depth = t_near;
    hit.sky = false;
    hit.box = static_cast<int>(i);
    hit.normal = {0, 0, 0};
    const double sign = d[axis_near] > 0 ? -1.0 : 1.0;
    if (axis_near == 0) hit.normal.x = sign;
    else if (axis_near == 1) hit.normal.y = sign;
    else hit.normal.z = sign;
  }
  if (!hit.sky) hit.point = origin + direction * hit.depth;
  return hit;
}

Vec3 ground_albedo(const Scene& scene, Vec3 p) {
  const double grain = fractal_noise(p, 0.6 * scene.grain, scene.seed);
  const double ax = std::abs(p.x);
  if (ax > kRoadHalfWidth) {  // sidewalk pavers: a 0.5 m grid with dark joints
    const double u = p.x / 0.5 - std::floor(p.x / 0.5);
    const double v = p.z / 0.5 - std::floor(p.z / 0.5);
    const double joint = (u < 0.06 || v < 0.06) ? 0.6 : 1.0;
    const double tone = 0.42 + 0.25 * grain;
    return Vec3{tone, tone * 0.97, tone * 0.92} * joint;
  }
  const double asphalt = 0.12 + 0.16 * grain;
  Vec3 albedo{asphalt, asphalt, asphalt * 1.05};
  const bool edge_line = std::abs(ax - (kRoadHalfWidth - 0.3)) < 0.08;
  const double dash_phase = std::fmod(p.z + scene.dash_offset + 900.0, 9.0);
  const bool centre_dash = std::abs(p.x) < 0.08 && dash_phase < 3.0;
  const bool lane_dash = std::abs(ax - 3.5) < 0.07 && dash_phase > 4.5 && dash_phase < 7.0;
  if (edge_line || centre_dash || lane_dash) albedo = Vec3{0.75, 0.75, 0.72} * (0.85 + 0.3 * grain);
  return albedo;
}

Vec3 box_albedo(const Scene& scene, const Box& box, const Hit& hit) {
  const Vec3 p = hit.point;
  const double grain = fractal_noise(p, 0.8 * scene.grain, box.seed);
  switch (box.material) {
    case Material::kBuilding: {
      // Windows on the facade that faces the street: a grid of darker, bluish rectangles.
      const bool facade = std::abs(hit.normal.x) > 0.5 || std::abs(hit.normal.z) > 0.5;
      const double along = std::abs(hit.normal.x) > 0.5 ? p.z : p.x;
      const double u = along / 2.6 - std::floor(along / 2.6);
      const double v = (p.y - box.low.y) / 3.1 - std::floor((p.y - box.low.y) / 3.1);
      const bool window = facade && u > 0.2 && u < 0.8 && v > 0.25 && v < 0.75 &&
                          p.y < kCameraHeight - 2.5;
      if (window) {
        const double glass = 0.1 + 0.25 * fractal_noise(p, 1.5 * scene.grain, box.seed + 7);
        return {glass * 0.8, glass * 0.9, glass * 1.1};
      }
      return box.colour * (0.55 + 0.9 * grain);
    }
    case Material::kCar: {
      const double height = box.high.y - box.low.y;
      const bool glass = (p.y - box.low.y) < 0.35 * height && std::abs(hit.normal.y) < 0.5;
      const bool tyre_band = (box.high.y - p.y) < 0.25;
      if (glass) return Vec3{0.08, 0.09, 0.11} * (0.8 + 0.5 * grain);
      if (tyre_band) return Vec3{0.04, 0.04, 0.04} * (0.8 + 0.5 * grain);
      return box.colour * (0.75 + 0.5 * grain);
    }
    case Material::kPole:
      return box.colour * (0.8 + 0.4 * grain);
  }
  return box.colour;
}

Vec3 shade(const Scene& scene, const Hit& hit, Vec3 direction) {
  if (hit.sky) {
    // A vertical gradient: horizon haze to blue; nothing to match, as with a real sky.
    const double elevation = std::clamp(-direction.y / std::sqrt(dot(direction, direction)), 0.0, 1.0);
    return Vec3{0.72, 0.8, 0.9} * (1.0 - elevation) + Vec3{0.35, 0.52, 0.85} * elevation;
  }
  const Vec3 albedo =
      hit.box < 0 ? ground_albedo(scene, hit.point) : box_albedo(scene, scene.boxes[hit.box], hit);
  const double diffuse = std::max(0.0, -dot(hit.normal, scene.sun));
  const double light = 0.45 + 0.75 * diffuse;
  return albedo * light;
}

std::uint8_t to_srgb8(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  const double encoded = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0));
}

struct ViewBuffers {
  cv::Mat image;
  cv::Mat1f disparity;
  cv::Mat1b objects;
};

ViewBuffers render_view(const Scene& scene, const Calibration& rig, int width, int height,
                        double camera_x) {
  ViewBuffers view{cv::Mat(height, width, CV_8UC3), cv::Mat1f(height, width),
                   cv::Mat1b(height, width)};
  const Vec3 origin{camera_x, 0.0, 0.0};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tbb::parallel_for(0, height, [&](int v) {
    auto* row = view.image.ptr<cv::Vec3b>(v);
    for (int u = 0; u < width; ++u) {
      auto direction = [&](double su, double sv) {
        return Vec3{(su - rig.cx) / rig.fx, (sv - rig.cy) / rig.fy, 1.0};
      };
      const Hit centre = trace(scene, origin, direction(u, v));
      view.disparity(v, u) = centre.sky ? nan : static_cast<float>(rig.focal_baseline() / centre.depth);
      view.objects(v, u) = centre.box >= 0 ? static_cast<std::uint8_t>(scene.boxes[centre.box].object_id) : 0;
      Vec3 colour;
      for (const double du : {-0.25, 0.25})
        for (const double dv : {-0.25, 0.25}) {
          const Vec3 d = direction(u + du, v + dv);
          colour = colour + shade(scene, trace(scene, origin, d), d) * 0.25;
        }
      row[u] = {to_srgb8(colour.x), to_srgb8(colour.y), to_srgb8(colour.z)};
    }
  });
  return view;
}

}  // namespace

Calibration street_scene_rig(int width, int height) {
  Calibration rig;
  rig.fx = rig.fy = 721.5377 * width / 1242.0;
  rig.cx = (width - 1) / 2.0;
  rig.cy = (height - 1) / 2.0;
  rig.baseline_m = 0.54;
  return rig;
}

Calibration street_scene_rig(const StreetSceneOptions& options) {
  Calibration rig = street_scene_rig(options.width, options.height);
  if (options.focal_px > 0.0) rig.fx = rig.fy = options.focal_px;
  rig.baseline_m = options.baseline_m;
  return rig;
}

StreetSceneFrame render_street_scene(const StreetSceneOptions& options, int frame_index) {
  const Scene scene = make_scene(options.seed, frame_index, options.texture_scale);
  const Calibration rig = street_scene_rig(options);
  ViewBuffers left = render_view(scene, rig, options.width, options.height, 0.0);
  ViewBuffers right = render_view(scene, rig, options.width, options.height, rig.baseline_m);

  StreetSceneFrame frame;
  frame.calibration = rig;
  frame.left = left.image;
  frame.right = right.image;
  frame.disparity = left.disparity;
  frame.disparity_right = right.disparity;
  frame.object_map = left.objects;

  // A left pixel is non-occluded when the right camera's ray towards its 3-D point reaches that
  // point first.
  frame.disparity_noc = left.disparity.clone();
  const Vec3 right_origin{rig.baseline_m, 0.0, 0.0};
  tbb::parallel_for(0, options.height, [&](int v) {
    for (int u = 0; u < options.width; ++u) {
      float& d = frame.disparity_noc(v, u);
      if (std::isnan(d)) continue;
      const double depth = rig.focal_baseline() / d;
      const double right_u = u - static_cast<double>(d);
      bool visible = right_u >= 0.0 && right_u <= options.width - 1;
      if (visible) {
        const Vec3 direction{(right_u - rig.cx) / rig.fx, (v - rig.cy) / rig.fy, 1.0};
        const Hit hit = trace(scene, right_origin, direction);
        visible = !hit.sky && std::abs(hit.depth - depth) <= 1e-3 * depth;
      }
      if (!visible) d = std::numeric_limits<float>::quiet_NaN();
    }
  });
  return frame;
}

StereoFrame to_stereo_frame(const StreetSceneFrame& frame) {
  StereoFrame stereo;
  stereo.left = frame.left;
  stereo.right = frame.right;
  stereo.disparity = frame.disparity;
  stereo.disparity_noc = frame.disparity_noc;
  stereo.disparity_right = frame.disparity_right;
  stereo.object_map = frame.object_map;
  stereo.calibration = frame.calibration;
  return stereo;
}

}  // namespace rose::data
