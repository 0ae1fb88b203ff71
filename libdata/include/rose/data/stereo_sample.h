#pragma once

// What the catalog knows about one stereo pair (StereoSample) and its loaded pixels (StereoFrame).

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rose/data/calibration.h"

namespace rose::data {

// The files a sample can have besides its left and right images. Paths are relative to the
// dataset root, with '/' separators.
struct SampleFiles {
  std::string left;
  std::string right;
  std::optional<std::string> disparity;        // left GT, all pixels with GT (KITTI "occ")
  std::optional<std::string> disparity_noc;    // left GT without occluded pixels (KITTI "noc")
  std::optional<std::string> disparity_right;  // right-view GT
  std::optional<std::string> noc_mask;         // 8-bit, 255 = not occluded (Middlebury)
  std::optional<std::string> object_map;       // 8-bit, 0 = background (KITTI 2015)
  std::optional<std::string> depth;            // metric depth map (PNG, metres x 256)
  std::optional<std::string> calibration;      // the calibration file the sample was read with
};

struct StereoSample {
  std::int64_t id = 0;            // catalog row id, 0 before insertion
  std::string dataset;            // adapter name, e.g. "kitti2015"
  std::string split;              // "training", "testing", "train", "test_night", ...
  std::string sequence;           // drive / scene / sequence, "" when the dataset has none
  std::string frame;              // frame id within the sequence, e.g. "000012_10"
  std::string weather = "clear";  // the weather the data itself shows
  SampleFiles files;
  int width = 0;
  int height = 0;
  Calibration calibration;
  double disparity_scale = 256.0;  // PNG disparity scale of this sample's GT files
};

// Loaded pixels of a sample. Images are RGB (see image_io.h); disparity is NaN where unknown.
struct StereoFrame {
  cv::Mat left;
  cv::Mat right;
  cv::Mat1f disparity;        // empty when the sample has no GT
  cv::Mat1f disparity_noc;    // empty when the dataset has no separate noc map
  cv::Mat1f disparity_right;  // empty when the dataset has no right GT
  cv::Mat1b noc_mask;         // empty when the dataset has none
  cv::Mat1b object_map;       // empty when the dataset has none
  Calibration calibration;
};

// Every file of a sample with the role it plays ("left", "right", "disparity", ...).
struct SampleFileRef {
  std::string role;
  std::string path;
};
std::vector<SampleFileRef> list_files(const SampleFiles& files);

// Whether the sample has ground truth: a disparity map, or depth its adapter turns into one
// (Virtual KITTI 2, MS2).
bool has_ground_truth(const SampleFiles& files);

// What identifies a sample in every catalog: a hash of its dataset (adapter name) and the relative
// path of its left image. Seeds and shards derive from it, never from a catalog's row ids, so the
// same image gets the same bytes and the same shard whichever catalog indexed it.
std::uint64_t sample_identity(const StereoSample& sample);
// An identity (this one or frame_identity) as 16 lower-case hex digits, and back
// (std::invalid_argument for anything else).
std::string identity_hex(std::uint64_t identity);
std::uint64_t parse_identity_hex(const std::string& text);

}  // namespace rose::data
