#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>

#include "rose/core/atomic_file.h"
#include "rose/core/json_text.h"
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
  // Only another look, variation and speed are named, so that samples written before they
  // existed stay current.
  if (options.look != StreetLook::kCity) marker["look"] = street_look_name(options.look);
  if (options.varied) marker["varied"] = true;
  if (options.speed_m_s != StreetSceneOptions().speed_m_s) marker["speed_m_s"] = options.speed_m_s;
  return marker;
}

// The options a marker records (marker_of's inverse); empty for a marker that is not one.
std::optional<StreetSceneOptions> options_of(const nlohmann::json& marker) {
  try {
    StreetSceneOptions options;
    options.frames = marker.at("frames").get<int>();
    options.width = marker.at("width").get<int>();
    options.height = marker.at("height").get<int>();
    options.seed = marker.at("seed").get<std::uint64_t>();
    options.focal_px = marker.at("focal_px").get<double>();
    options.baseline_m = marker.at("baseline_m").get<double>();
    options.texture_scale = marker.at("texture_scale").get<double>();
    if (marker.contains("look"))
      options.look = street_look_from_name(marker["look"].get<std::string>());
    options.varied = marker.value("varied", false);
    options.speed_m_s = marker.value("speed_m_s", options.speed_m_s);
    // Exactly what marker_of writes, nothing more: anything else is another program's file.
    if (marker_of(options) != marker) return std::nullopt;
    return options;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::optional<StreetSceneSource> street_scene_source(const fs::path& root,
                                                     const StereoSample& sample) {
  std::ifstream in(root / kMarker);
  if (!in) return std::nullopt;
  const nlohmann::json marker = core::parse_json_or_discarded(
      std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  const std::optional<StreetSceneOptions> options = options_of(marker);
  if (!options) return std::nullopt;
  // The frame is known by its files' names, as write_street_scene_dataset names them.
  const std::string name = fs::path(sample.files.left).filename().string();
  int index = -1;
  if (std::sscanf(name.c_str(), "%d_10.png", &index) != 1 || index < 0 || index >= options->frames)
    return std::nullopt;
  const std::string image = frame_name(index) + "_10.png";
  if (sample.files.left != "training/image_2/" + image ||
      sample.files.right != "training/image_3/" + image)
    return std::nullopt;
  return StreetSceneSource{*options, index};
}

SampleFolderState street_scene_folder_state(const fs::path& folder,
                                            const StreetSceneOptions& options) {
  std::error_code ec;
  if (!fs::exists(folder, ec) || (fs::is_directory(folder, ec) && fs::is_empty(folder, ec)))
    return SampleFolderState::kEmpty;
  nlohmann::json marker;
  try {
    std::ifstream in(folder / kMarker);
    if (!in) return SampleFolderState::kForeign;
    marker = core::parse_json(in, folder / kMarker);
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
