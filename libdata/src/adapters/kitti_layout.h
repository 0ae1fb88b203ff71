#pragma once

// KITTI 2012 and 2015 share one layout shape: <split>/<left folder>/%06d_10.png with sibling
// folders for the right image, ground truth and per-frame calibration. Only folder names differ.

#include <filesystem>
#include <string>

#include "rose/data/dataset_adapter.h"

namespace rose::data::adapters {

struct KittiLayout {
  std::string dataset;             // "kitti2015"
  std::string left_folder;         // "image_2"
  std::string right_folder;        // "image_3"
  std::string disparity_folder;    // "disp_occ_0"
  std::string noc_folder;          // "disp_noc_0"
  std::string object_map_folder;   // "obj_map", or "" when the dataset has none
  std::string calibration_folder;  // "calib_cam_to_cam"
};

// Scans training/ and testing/ (whichever exist). Only the reference frames (*_10.png) are
// stereo-evaluation samples; the *_11 frames are the next time step, not a second pair.
ScanResult scan_kitti_layout(const std::filesystem::path& root, const KittiLayout& layout);

}  // namespace rose::data::adapters
