#pragma once

// The built-in sample: a procedural street scene rendered by ray casting from a calibrated,
// rectified stereo rig, with exact dense ground truth. The scene has a road with lane markings,
// sidewalks, building facades with windows, lamp posts, car-sized boxes and a sky; every surface
// carries a texture defined in 3-D (so both cameras see the same texture and stereo matching has
// something to match). Same options -> identical pixels.

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "rose/data/calibration.h"
#include "rose/data/stereo_sample.h"

namespace rose::data {

// The scene's look. `city`, the sample: a wide street between tall facades under a high sun.
// `suburb`, a second domain for checks that must not be tuned to the sample (bench/adaptation):
// a narrow road with grass verges, hedges and trees before low brick and sided houses set far
// back, parked cars, and a low, warm evening sun; its textures are fine and structured (bricks,
// boards, leaves) where the city's are blotchy.
enum class StreetLook { kCity, kSuburb };
StreetLook street_look_from_name(const std::string& name);  // "city", "suburb"
std::string street_look_name(StreetLook look);

struct StreetSceneOptions {
  int frames = 4;
  int width = 1242;
  int height = 375;
  std::uint64_t seed = 1;
  // Another rig and finer textures make a second scene for checks that must not be tuned to the
  // sample (bench/weather_calibration): 0 keeps KITTI's field of view.
  double focal_px = 0.0;
  double baseline_m = 0.54;
  double texture_scale = 1.0;  // the size of every texture's grain, relative to the sample's
  StreetLook look = StreetLook::kCity;
  // Each frame draws its own texture grain (0.5 to 2 times texture_scale) and, in the city, its
  // own sun direction, light level and colour from the seed (the suburb keeps its evening light):
  // a source set that covers more than one appearance of its scene, so that what a network
  // learns from it is less tied to one.
  bool varied = false;
  // The rig drives straight ahead (+Z) at this speed through a world that stands still; each
  // frame is the instant t = 0 of its own drive, so the frames on disk do not depend on it, only
  // a view rendered at another instant (render_street_scene_right_view) does. 50 km/h.
  double speed_m_s = 50.0 / 3.6;
};

// The rig: KITTI's field of view (fx = 721.5377 px at 1242 px width, scaled with the width), the
// principal point at the image centre, a 0.54 m baseline, cameras 1.65 m above the road.
Calibration street_scene_rig(int width, int height);
// The same with the options' focal length and baseline.
Calibration street_scene_rig(const StreetSceneOptions& options);

struct StreetSceneFrame {
  cv::Mat left;               // CV_8UC3, RGB
  cv::Mat right;              // CV_8UC3, RGB
  cv::Mat1f disparity;        // left view; NaN on the sky
  cv::Mat1f disparity_noc;    // as disparity, and NaN where the right camera cannot see the point
  cv::Mat1f disparity_right;  // right view; NaN on the sky
  cv::Mat1b object_map;       // left view; 0 background, k > 0 the k-th car
  Calibration calibration;
};

StreetSceneFrame render_street_scene(const StreetSceneOptions& options, int frame_index);

// The right view of a frame `time_s` after its instant, the rig options.speed_m_s x time_s further
// down the road: what a right camera triggered late sees. time_s = 0 gives the frame's right view.
cv::Mat render_street_scene_right_view(const StreetSceneOptions& options, int frame_index,
                                       double time_s);

// The frame as a dataset adapter would load it (both views, left/noc/right GT, objects, rig).
StereoFrame to_stereo_frame(const StreetSceneFrame& frame);

// Renders options.frames frames into `folder` in the KITTI 2015 training layout: training/
// image_2, image_3, disp_occ_0, disp_noc_0, obj_map (%06d_10.png) and calib_cam_to_cam (%06d.txt),
// then the marker file rose-sample.json with the options.
void write_street_scene_dataset(const std::filesystem::path& folder,
                                const StreetSceneOptions& options);

// What a folder holds, for `rose-synth sample`: nothing (absent or empty), the sample these options
// make (marker and every frame present: nothing to write, so files and their times stay as they
// are and catalogs that index them stay current), another rendering of the sample (its marker with
// other options: it may be replaced), or anything else (never overwritten).
// Where a sample's pair came from when `root` holds a sample written by
// write_street_scene_dataset (its marker file) and `sample` is one of its frames: the options the
// marker records and the frame's index. Empty for anything else, which cannot be rendered again.
struct StreetSceneSource {
  StreetSceneOptions options;
  int frame_index = 0;
};
std::optional<StreetSceneSource> street_scene_source(const std::filesystem::path& root,
                                                     const StereoSample& sample);

enum class SampleFolderState { kEmpty, kSameSample, kOtherSample, kForeign };
SampleFolderState street_scene_folder_state(const std::filesystem::path& folder,
                                            const StreetSceneOptions& options);

}  // namespace rose::data
