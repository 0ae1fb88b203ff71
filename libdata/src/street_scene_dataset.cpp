#include <cstdio>

#include "rose/data/atomic_file.h"
#include "rose/data/calibration_io.h"
#include "rose/data/disparity_io.h"
#include "rose/data/image_io.h"
#include "rose/data/street_scene.h"

namespace rose::data {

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
    write_file_atomically(training / "calib_cam_to_cam" / (std::string(name) + ".txt"),
                          format_kitti2015_calibration(frame.calibration));
  }
}

}  // namespace rose::data
