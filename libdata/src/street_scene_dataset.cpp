#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "rose/core/atomic_file.h"
#include "rose/data/calibration_io.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"
#include "rose/data/street_scene.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = "rose-sample.json";

std::string frame_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d", index);
  return name;
}

nlohmann::json marker_of(const StreetSceneOptions& options) {
  nlohmann::json marker = {{"frames", options.frames},
                           {"width", options.width},
                           {"height", options.height},
                           {"seed", options.seed},
                           {"focal_px", options.focal_px},
                           {"baseline_m", options.baseline_m},
                           {"texture_scale", options.texture_scale}};
  // Only another look and variation are named, so that samples written before looks existed stay current.
  if (options.look != StreetLook::kCity) marker["look"] = street_look_name(options.look);
  if (options.varied) marker["varied"] = true;
  return marker;
}

}  // namespace

SampleFolderState street_scene_folder_state(const fs::path& folder,
                                            const StreetSceneOptions& options) {
  std::error_code ec;
  if (!fs::exists(folder, ec) || (fs::is_directory(folder, ec) && fs::is_empty(folder, ec)))
    return SampleFolderState::kEmpty;
  nlohmann::json marker;
  try {
    std::ifstream in(folder / kMarker);
    if (!in) return SampleFolderState::kForeign;
    marker = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return SampleFolderState::kForeign;
  }
  if (marker != marker_of(options)) return SampleFolderState::kOtherSample;
  for (int index = 0; index < options.frames; ++index)
    for (const char* part : {"image_2", "image_3", "disp_occ_0", "disp_noc_0", "obj_map"})
      if (!fs::exists(folder / "training" / part / (frame_name(index) + "_10.png"), ec))
        return SampleFolderState::kOtherSample;
  return SampleFolderState::kSameSample;
}

void write_street_scene_dataset(const std::filesystem::path& folder,
                                const StreetSceneOptions& options) {
  const std::filesystem::path training = folder / "training";
  for (int index = 0; index < options.frames; ++index) {
    const StreetSceneFrame frame = render_street_scene(options, index);
    char name[32];
    std::snprintf(name, sizeof name, "%06d", index);
    const std::string image = std::string(name) + "_10.png";
    write_image(training / "image_2" / image, frame.left);
    write_image(training / "image_3" / image, frame.right);
    write_disparity(training / "disp_occ_0" / image, frame.disparity);
    write_disparity(training / "disp_noc_0" / image, frame.disparity_noc);
    write_image(training / "obj_map" / image, frame.object_map);
    core::write_file_atomically(training / "calib_cam_to_cam" / (std::string(name) + ".txt"),
                          format_kitti2015_calibration(frame.calibration));
  }
  core::write_file_atomically(folder / kMarker, marker_of(options).dump(2) + "\n");
}

}  // namespace rose::data
