#include "rose/data/street_scene.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "rose/core/procedural_noise.h"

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

using Random = core::SplitMix64;

// Octave noise stretched to use most of [0, 1]: averaging octaves alone leaves too little
// contrast at fine scales for stereo matching.
double fractal_noise(Vec3 p, double scale, std::uint64_t seed) {
  const double n = core::fractal_noise(p.x, p.y, p.z, scale, seed);
  return std::clamp(0.5 + 3.0 * (n - 0.5), 0.0, 1.0);
}

enum class Material { kBuilding, kCar, kPole, kFoliage };
// How a building's facade is drawn: the city's blotchy render, or the suburb's bricks and boards.
enum class Facade { kRender, kBrick, kSiding };

struct Box {
  Vec3 low, high;
  Material material;
  Vec3 colour;        // base albedo, linear RGB
  int object_id = 0;  // cars: 1, 2, ...
  std::uint64_t seed = 0;
  Facade facade = Facade::kRender;
};

struct Scene {
  std::vector<Box> boxes;
  double dash_offset = 0.0;
  std::uint64_t seed = 0;
  Vec3 sun{-0.35, -0.8, 0.45};
  // The city's light: ambient + direct * cos(sun angle), tinted.
  double ambient = 0.45, direct = 0.75;
  Vec3 tint{1.0, 1.0, 1.0};
  double grain = 1.0;  // texture_scale
  StreetLook look = StreetLook::kCity;
  double road_half_width = kRoadHalfWidth;
};

// Cars along lanes, never overlapping within a lane: per lane, slots from `first` on, each taken
// with the lane's probability, separated by `gap`.
struct CarLayout {
  std::vector<std::pair<double, double>> lanes;  // x of the lane's centre, probability per slot
  std::pair<double, double> first{5.0, 14.0}, width{1.7, 1.95}, length{3.9, 4.8}, height{1.4, 1.75},
      gap{3.0, 12.0};
  double end_z = 70.0, x_jitter = 0.3;
  int max_cars = 12;
};

void add_cars(Scene& scene, Random& random, const CarLayout& layout) {
  int car_id = 0;
  for (const auto& [lane, probability] : layout.lanes) {
    double z = random.uniform(layout.first.first, layout.first.second);
    while (z < layout.end_z && car_id < layout.max_cars) {
      if (random.uniform(0.0, 1.0) < probability) {
        Box car;
        car.material = Material::kCar;
        const double width = random.uniform(layout.width.first, layout.width.second);
        const double length = random.uniform(layout.length.first, layout.length.second);
        const double height = random.uniform(layout.height.first, layout.height.second);
        const double x = lane + random.uniform(-layout.x_jitter, layout.x_jitter);
        car.low = {x - width / 2, kCameraHeight - height, z};
        car.high = {x + width / 2, kCameraHeight, z + length};
        car.colour = {random.uniform(0.05, 0.8), random.uniform(0.05, 0.8),
                      random.uniform(0.05, 0.8)};
        car.object_id = ++car_id;
        car.seed = random.next();
        scene.boxes.push_back(car);
        z += length;
      }
      z += random.uniform(layout.gap.first, layout.gap.second);
    }
  }
}

// The suburb: houses far back behind verges, hedges and trees, cars parked along both kerbs.
void add_suburb(Scene& scene, Random& random) {
  scene.road_half_width = 3.6;
  scene.sun = Vec3{0.75, -0.3, 0.6};  // low, from the right, ahead
  for (const double side : {-1.0, 1.0}) {
    double z = random.uniform(-2.0, 4.0);
    while (z < 120.0) {
      const double length = random.uniform(7.0, 13.0);
      const double inner = random.uniform(11.0, 17.0);
      const double height = random.uniform(4.5, 8.5);
      Box house;
      house.material = Material::kBuilding;
      house.facade = random.uniform(0.0, 1.0) < 0.5 ? Facade::kBrick : Facade::kSiding;
      house.low = {side < 0 ? -inner - 10.0 : inner, kCameraHeight - height, z};
      house.high = {side < 0 ? -inner : inner + 10.0, kCameraHeight, z + length};
      house.colour = house.facade == Facade::kBrick
                         ? Vec3{random.uniform(0.45, 0.6), random.uniform(0.18, 0.26),
                                random.uniform(0.12, 0.18)}
                         : Vec3{random.uniform(0.7, 0.85), random.uniform(0.7, 0.82),
                                random.uniform(0.62, 0.78)};
      house.seed = random.next();
      scene.boxes.push_back(house);
      z += length + random.uniform(4.0, 12.0);
    }
    // A hedge along the verge, with gaps for drives.
    for (double hz = random.uniform(0.0, 3.0); hz < 100.0;) {
      const double length = random.uniform(6.0, 18.0);
      Box hedge;
      hedge.material = Material::kFoliage;
      const double x = side * random.uniform(7.5, 8.5);
      hedge.low = {x - 0.45, kCameraHeight - random.uniform(0.8, 1.4), hz};
      hedge.high = {x + 0.45, kCameraHeight, hz + length};
      hedge.colour = {0.12, random.uniform(0.28, 0.38), 0.1};
      hedge.seed = random.next();
      scene.boxes.push_back(hedge);
      hz += length + random.uniform(2.5, 7.0);
    }
    // Trees on the verge: a trunk and a crown.
    for (double tz = random.uniform(4.0, 14.0); tz < 90.0; tz += random.uniform(10.0, 22.0)) {
      const double x = side * random.uniform(5.2, 6.2);
      const double crown = random.uniform(1.0, 1.8);
      Box trunk;
      trunk.material = Material::kPole;
      trunk.low = {x - 0.15, kCameraHeight - 3.0, tz - 0.15};
      trunk.high = {x + 0.15, kCameraHeight, tz + 0.15};
      trunk.colour = {0.22, 0.16, 0.11};
      trunk.seed = random.next();
      scene.boxes.push_back(trunk);
      Box leaves;
      leaves.material = Material::kFoliage;
      leaves.low = {x - crown, kCameraHeight - 3.0 - 2 * crown, tz - crown};
      leaves.high = {x + crown, kCameraHeight - 2.6, tz + crown};
      leaves.colour = {0.1, random.uniform(0.25, 0.4), 0.08};
      leaves.seed = random.next();
      scene.boxes.push_back(leaves);
    }
  }
  // Cars parked along both kerbs and a few driving, never overlapping within a lane.
  CarLayout cars;
  cars.lanes = {{-3.0, 0.55}, {-1.4, 0.2}, {1.4, 0.2}, {3.0, 0.55}};
  cars.first = {4.0, 12.0};
  cars.end_z = 60.0;
  cars.max_cars = 10;
  cars.width = {1.7, 1.9};
  cars.length = {3.9, 4.9};
  cars.height = {1.4, 1.7};
  cars.x_jitter = 0.15;
  cars.gap = {2.0, 10.0};
  add_cars(scene, random, cars);
}

// The appearance of a varied frame, from a generator of its own so that the layout stays the one
// the same seed gives without variation.
void vary_appearance(Scene& scene) {
  Random random(core::mix_seed(scene.seed, 0x7661726965640000ULL));
  scene.grain *= std::exp(random.uniform(std::log(0.5), std::log(2.0)));
  scene.sun = {random.uniform(-0.8, 0.8), -random.uniform(0.3, 1.0), random.uniform(-0.3, 0.8)};
  scene.ambient = random.uniform(0.25, 0.6);
  scene.direct = random.uniform(0.5, 1.1);
  const double warmth = random.uniform(-1.0, 1.0);  // cool daylight to a low warm sun
  scene.tint = {1.0 + 0.15 * warmth, 1.0, 1.0 - 0.25 * warmth};
}

Scene make_scene(std::uint64_t seed, int frame_index, double texture_scale, StreetLook look,
                 bool varied) {
  Random random(core::mix_seed(seed, static_cast<std::uint64_t>(frame_index) + 1));
  Scene scene;
  scene.grain = texture_scale;
  scene.look = look;
  scene.seed = random.next();
  scene.dash_offset = random.uniform(0.0, 9.0);
  if (varied) vary_appearance(scene);
  if (look == StreetLook::kSuburb) add_suburb(scene, random);
  const double sun_norm = std::sqrt(dot(scene.sun, scene.sun));
  scene.sun = scene.sun * (1.0 / sun_norm);
  if (look == StreetLook::kSuburb) return scene;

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
  CarLayout cars;
  cars.lanes = {{-5.4, 0.6}, {-1.75, 0.6}, {1.75, 0.6}, {5.4, 0.6}};
  add_cars(scene, random, cars);
  return scene;
}

struct Hit {
  double depth = std::numeric_limits<double>::infinity();  // Z in camera coordinates
  Vec3 point;
  Vec3 normal;
  int box = -1;  // index into scene.boxes, -1 for the ground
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
    if (axis_near == 0)
      hit.normal.x = sign;
    else if (axis_near == 1)
      hit.normal.y = sign;
    else
      hit.normal.z = sign;
  }
  if (!hit.sky) hit.point = origin + direction * hit.depth;
  return hit;
}

// Grass: fine blades (high-frequency noise stretched across the road) over patches.
Vec3 grass_albedo(const Scene& scene, Vec3 p) {
  const double patches = fractal_noise(p, 1.5 * scene.grain, scene.seed + 11);
  const double blades =
      fractal_noise(Vec3{p.x * 3.0, p.y, p.z * 0.7}, 0.08 * scene.grain, scene.seed + 12);
  const double tone = 0.5 + 0.35 * patches + 0.45 * (blades - 0.5);
  return Vec3{0.1, 0.24, 0.07} * tone;
}

Vec3 suburb_ground_albedo(const Scene& scene, Vec3 p) {
  const double ax = std::abs(p.x);
  if (ax > scene.road_half_width + 0.3) return grass_albedo(scene, p);
  if (ax > scene.road_half_width) return Vec3{0.5, 0.49, 0.46};  // kerb stones
  // Worn asphalt with patches of a darker repair.
  const double grain = fractal_noise(p, 0.15 * scene.grain, scene.seed);
  const double repair = fractal_noise(p, 3.0 * scene.grain, scene.seed + 5) > 0.72 ? 0.7 : 1.0;
  const double asphalt = (0.2 + 0.14 * grain) * repair;
  Vec3 albedo{asphalt, asphalt * 0.98, asphalt * 0.95};
  const double dash_phase = std::fmod(p.z + scene.dash_offset + 900.0, 6.0);
  if (std::abs(p.x) < 0.06 && dash_phase < 2.0)
    albedo = Vec3{0.7, 0.68, 0.55} * (0.85 + 0.3 * grain);
  return albedo;
}

Vec3 ground_albedo(const Scene& scene, Vec3 p) {
  if (scene.look == StreetLook::kSuburb) return suburb_ground_albedo(scene, p);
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
      const bool window =
          facade && u > 0.2 && u < 0.8 && v > 0.25 && v < 0.75 && p.y < kCameraHeight - 2.5;
      if (window) {
        const double glass = 0.1 + 0.25 * fractal_noise(p, 1.5 * scene.grain, box.seed + 7);
        return {glass * 0.8, glass * 0.9, glass * 1.1};
      }
      if (box.facade == Facade::kBrick) {
        // Running bond: 0.25 x 0.075 m bricks, every other course offset by half, light mortar.
        const double course = (p.y - box.low.y) / 0.075;
        const double row = std::floor(course);
        const double shifted = along / 0.25 + (static_cast<long>(row) % 2 == 0 ? 0.0 : 0.5);
        const bool mortar = course - row < 0.15 || shifted - std::floor(shifted) < 0.06;
        if (mortar) return Vec3{0.62, 0.6, 0.55};
        const double brick = fractal_noise(Vec3{std::floor(shifted), row, 0.0}, 0.5, box.seed + 3);
        return box.colour * (0.7 + 0.5 * brick + 0.3 * (grain - 0.5));
      }
      if (box.facade == Facade::kSiding) {
        // Horizontal boards 0.2 m high, a shadow line under each.
        const double board = (p.y - box.low.y) / 0.2;
        const double shade_line = board - std::floor(board) > 0.85 ? 0.65 : 1.0;
        return box.colour * shade_line * (0.85 + 0.3 * grain);
      }
      return box.colour * (0.55 + 0.9 * grain);
    }
    case Material::kFoliage: {
      // Leaves: fine noise at two scales, dark gaps between clusters.
      const double leaves = fractal_noise(p, 0.1 * scene.grain, box.seed + 9);
      const double clusters = fractal_noise(p, 0.6 * scene.grain, box.seed + 10);
      return box.colour * (0.35 + 0.9 * leaves * (0.5 + clusters));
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
  const bool evening = scene.look == StreetLook::kSuburb;
  if (hit.sky) {
    // A vertical gradient: horizon haze to blue; nothing to match, as with a real sky.
    const double elevation =
        std::clamp(-direction.y / std::sqrt(dot(direction, direction)), 0.0, 1.0);
    if (evening)
      return Vec3{0.95, 0.7, 0.45} * (1.0 - elevation) + Vec3{0.4, 0.45, 0.7} * elevation;
    return Vec3{0.72, 0.8, 0.9} * (1.0 - elevation) + Vec3{0.35, 0.52, 0.85} * elevation;
  }
  const Vec3 albedo =
      hit.box < 0 ? ground_albedo(scene, hit.point) : box_albedo(scene, scene.boxes[hit.box], hit);
  const double diffuse = std::max(0.0, -dot(hit.normal, scene.sun));
  if (evening) {
    // Warm direct light, a bluish sky fill: faces away from the sun turn cool and dim.
    const Vec3 sun{1.15, 0.85, 0.55}, fill{0.25, 0.3, 0.42};
    return Vec3{albedo.x * (fill.x + sun.x * diffuse), albedo.y * (fill.y + sun.y * diffuse),
                albedo.z * (fill.z + sun.z * diffuse)};
  }
  const double light = scene.ambient + scene.direct * diffuse;
  const Vec3 lit = albedo * light;
  return Vec3{lit.x * scene.tint.x, lit.y * scene.tint.y, lit.z * scene.tint.z};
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

// `camera_x` places the camera on the rig's baseline, `forward_m` moves the rig down the road.
ViewBuffers render_view(const Scene& scene, const Calibration& rig, int width, int height,
                        double camera_x, double forward_m = 0.0) {
  ViewBuffers view{cv::Mat(height, width, CV_8UC3), cv::Mat1f(height, width),
                   cv::Mat1b(height, width)};
  const Vec3 origin{camera_x, 0.0, forward_m};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tbb::parallel_for(0, height, [&](int v) {
    auto* row = view.image.ptr<cv::Vec3b>(v);
    for (int u = 0; u < width; ++u) {
      auto direction = [&](double su, double sv) {
        return Vec3{(su - rig.cx) / rig.fx, (sv - rig.cy) / rig.fy, 1.0};
      };
      const Hit centre = trace(scene, origin, direction(u, v));
      view.disparity(v, u) =
          centre.sky ? nan : static_cast<float>(rig.focal_baseline() / centre.depth);
      view.objects(v, u) =
          centre.box >= 0 ? static_cast<std::uint8_t>(scene.boxes[centre.box].object_id) : 0;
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

StreetLook street_look_from_name(const std::string& name) {
  if (name == "city") return StreetLook::kCity;
  if (name == "suburb") return StreetLook::kSuburb;
  throw std::invalid_argument("unknown street look '" + name + "' (city, suburb)");
}

std::string street_look_name(StreetLook look) {
  return look == StreetLook::kSuburb ? "suburb" : "city";
}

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
  const Scene scene =
      make_scene(options.seed, frame_index, options.texture_scale, options.look, options.varied);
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

cv::Mat render_street_scene_right_view(const StreetSceneOptions& options, int frame_index,
                                       double time_s) {
  const Scene scene =
      make_scene(options.seed, frame_index, options.texture_scale, options.look, options.varied);
  const Calibration rig = street_scene_rig(options);
  return render_view(scene, rig, options.width, options.height, rig.baseline_m,
                     options.speed_m_s * time_s)
      .image;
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
