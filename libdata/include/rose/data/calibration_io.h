#pragma once

// Calibration file readers, one per dataset convention. Each throws FileError naming the file and
// the missing or malformed entry.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rose/data/calibration.h"

namespace rose::data {

// "key: v1 v2 ..." lines (KITTI, DrivingStereo). Lines whose values are not all numbers (dates)
// are kept with no values.
using KeyValueCalibration = std::map<std::string, std::vector<double>>;
KeyValueCalibration read_key_value_calibration(const std::filesystem::path& path);

// Left/right calibration from two 3x4 rectified projection matrices P = K [I | t]:
// baseline = (P_left[3] - P_right[3]) / fx.
Calibration calibration_from_projections(const std::filesystem::path& path,
                                         const KeyValueCalibration& values,
                                         const std::string& left_key, const std::string& right_key);

// KITTI 2012 `calib/%06d.txt`: P2 (left colour) and P3 (right colour); P0/P1 if the colour
// matrices are missing (grey cameras share the rig's geometry).
Calibration read_kitti2012_calibration(const std::filesystem::path& path);
// KITTI 2015 `calib_cam_to_cam/%06d.txt`: P_rect_02 and P_rect_03.
Calibration read_kitti2015_calibration(const std::filesystem::path& path);
// DrivingStereo `calib_*/<sequence>.txt`: P_rect_101 and P_rect_103; when the projections carry no
// translation, the baseline comes from |T_103|.
Calibration read_drivingstereo_calibration(const std::filesystem::path& path);
// Middlebury 2014 `calib.txt`: cam0=[f 0 cx; 0 f cy; 0 0 1], cam1, doffs, baseline (mm). ETH3D's
// two-view `calib.txt` is written in the same format.
Calibration read_middlebury_calibration(const std::filesystem::path& path);
// MS2 `calib.npy`: a pickled dict with K_rgbL (3x3) and T_rgbR (translation, millimetres).
Calibration read_ms2_calibration(const std::filesystem::path& path);
// Virtual KITTI 2 `SceneNN/<variation>/intrinsic.txt` and the `extrinsic.txt` beside it, tables
// with a header line and one row per frame and camera (0 left, 1 right): "frame cameraID K[0,0]
// K[1,1] K[0,2] K[1,2]" and "frame cameraID" with the row-major 4x4 world-to-camera matrix. The
// rig at `frame`: camera 0's intrinsics, doffs from camera 1's K[0,2], and the baseline as the
// distance between the two camera centres (-R^T t). The two files share one table reader.
Calibration read_vkitti2_calibration(const std::filesystem::path& intrinsics,
                                     const std::filesystem::path& extrinsics, int frame);

// Writes KITTI 2015 style `calib_cam_to_cam` text for a rig (used by the built-in sample).
std::string format_kitti2015_calibration(const Calibration& calibration);

}  // namespace rose::data
