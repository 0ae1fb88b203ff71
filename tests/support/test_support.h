#pragma once

// Small fixtures for the test suite: a temporary folder per test and writers for tiny files.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "rose/catalog/catalog.h"

namespace rose::testing {

// A fresh folder under the system temp folder, removed with everything in it on destruction.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& relative) const { return path_ / relative; }

 private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::string& bytes);

// A textured RGB image (deterministic for a seed).
cv::Mat make_rgb_image(int width, int height, unsigned seed = 1);
void write_rgb_png(const std::filesystem::path& path, int width, int height, unsigned seed = 1);
// A disparity map with values in (0, 64) and some NaN holes.
cv::Mat1f make_disparity(int width, int height, unsigned seed = 1);

// Writes a textured left/right PNG pair of the same size (root-relative paths).
void write_pair(const std::filesystem::path& root, const std::string& left,
                const std::string& right, int width = 8, int height = 6);
// Writes make_disparity() in the format of the extension (.png uses `png_scale`).
void write_disparity_file(const std::filesystem::path& path, int width = 8, int height = 6,
                          double png_scale = 256.0);

// Writes frame `index` of a KITTI 2015 tree: image_2, image_3 (and an *_11 next frame),
// disp_occ_0, disp_noc_0 and obj_map when `ground_truth`, and calib_cam_to_cam.
void write_kitti2015_frame(const std::filesystem::path& root, const std::string& split, int index,
                           bool ground_truth = true, int width = 8, int height = 6);

// Writes an ETH3D two-view scene folder (root-relative `scene`, e.g.
// "two_view_training/delivery_area_1l"): im0.png, im1.png and a calib.txt of ETH3D's rig
// (fx 541.764, cx 553.869, cy 232.396, doffs 0, baseline 59.8896 mm).
void write_eth3d_scene(const std::filesystem::path& root, const std::string& scene, int width,
                       int height);
// Writes an ETH3D scene's ground truth into `folder`: disp0GT.pfm (the values as given; ETH3D
// writes +inf where it has none) and mask0nocc.png (8-bit grey).
void write_eth3d_ground_truth(const std::filesystem::path& folder, const cv::Mat1f& disparity,
                              const cv::Mat1b& noc_mask);

// Makes this process, and every program it starts, obey file permissions even as root (drops
// CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH for good), so that tests of unreadable files also run
// in CI, which runs as root. Returns false when permissions still are not enforced.
bool enforce_file_permissions();

struct CommandResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};
// Runs a shell command line and captures both streams.
CommandResult run_command(const std::string& command_line);

// As a full disk does: while it lives, writes that would make a file larger than `bytes` fail
// (EFBIG, SIGXFSZ ignored) in this process.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(std::uint64_t bytes);
  ~FileSizeLimit();
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  std::uint64_t soft_ = 0, hard_ = 0;
};

// Whether /usr/bin/python3 can import torch (scripts/setup installs python3-torch).
bool python_torch_available();

// Writes, with python3-torch, a TorchScript archive whose __setstate__ creates `marker` when
// torch::jit::load opens it (as a crafted checkpoint would, to write any file it likes). It holds
// a string "header" naming a rose checkpoint and a tensor "t0". Returns false (its error on stderr)
// when python3-torch could not write it.
bool write_code_running_archive(const std::filesystem::path& path,
                                const std::filesystem::path& marker);

// Scripts and saves, with python3-torch, a module whose forward is `forward` (Python source of a
// `def forward(self, ...)` method, unindented), for what the C++ front end cannot script, such as
// `raise`. Returns false (its error on stderr) when python3-torch could not write it.
bool script_with_python(const std::filesystem::path& path, const std::string& forward);

// Renders `frames` street-scene frames (width x height) into folder/sample and indexes them into a
// new catalog folder/<catalog_name>.
std::unique_ptr<catalog::Catalog> index_street_scene(const std::filesystem::path& folder,
                                                     int frames, int width = 160, int height = 64,
                                                     const std::string& catalog_name = "c.db");

// KITTI 2015 calib_cam_to_cam text with the real rig of KITTI's first training frames.
std::string kitti2015_calibration_text();

// The catalog record of KITTI 2015 training frame `frame` (paths, 1242x375, calibration), for
// tests that fill a catalog without files on disk.
data::StereoSample kitti2015_sample(const std::string& frame);

}  // namespace rose::testing
