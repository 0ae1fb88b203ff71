#include "rose/data/disparity_io.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rose/core/error.h"
#include "rose/core/regular_file.h"
#include "rose/data/disparity_png.h"
#include "rose/data/image_io.h"
#include "rose/data/npy.h"
#include "rose/data/pfm.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

void non_finite_to_nan(cv::Mat1f& disparity) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  disparity.forEach([nan](float& d, const int*) {
    if (!std::isfinite(d)) d = nan;
  });
}

// Files store +inf for unknown (Middlebury's convention); NaN is written as +inf too.
cv::Mat1f nan_to_infinity(const cv::Mat1f& disparity) {
  cv::Mat1f stored = disparity.clone();
  const float inf = std::numeric_limits<float>::infinity();
  stored.forEach([inf](float& d, const int*) {
    if (std::isnan(d)) d = inf;
  });
  return stored;
}

}  // namespace

DisparityFormat disparity_format_for(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".png") return DisparityFormat::kPng16;
  if (extension == ".pfm") return DisparityFormat::kPfm;
  if (extension == ".npy") return DisparityFormat::kNpy;
  throw core::UsageError(path.string() + ": not a disparity format (expected .png, .pfm or .npy)");
}

cv::Mat1f read_disparity(const fs::path& path, const DisparityOptions& options) {
  core::regular_file_size(path, "a disparity map");
  switch (disparity_format_for(path)) {
    case DisparityFormat::kPng16:
      return read_disparity_png(path, options.png_scale);
    case DisparityFormat::kPfm: {
      const cv::Mat image = read_pfm(path);
      if (image.channels() != 1)
        throw core::FileError(path, "a disparity PFM must have one channel (Pf), this one is PF");
      cv::Mat1f disparity = image;
      non_finite_to_nan(disparity);
      return disparity;
    }
    case DisparityFormat::kNpy: {
      cv::Mat1f disparity = read_npy_matrix(path);
      non_finite_to_nan(disparity);
      return disparity;
    }
  }
  throw core::FileError(path, "unreachable disparity format");
}

cv::Size read_disparity_size(const fs::path& path) {
  switch (disparity_format_for(path)) {
    case DisparityFormat::kPng16: {
      const ImageInfo info = read_image_info(path);
      return {info.width, info.height};
    }
    case DisparityFormat::kPfm:
      return read_pfm_size(path);
    case DisparityFormat::kNpy: {
      const NpyHeader header = read_npy_header(path);
      if (header.shape.size() < 2) throw core::FileError(path, "expected a 2-D array");
      for (const std::int64_t extent : {header.shape[0], header.shape[1]})
        if (extent < 1 || extent > std::numeric_limits<int>::max())
          throw core::FileError(path,
                                "array extent " + std::to_string(extent) + " is out of range");
      return {static_cast<int>(header.shape[1]), static_cast<int>(header.shape[0])};
    }
  }
  throw core::FileError(path, "unreachable disparity format");
}

void write_disparity(const fs::path& path, const cv::Mat1f& disparity,
                     const DisparityOptions& options) {
  switch (disparity_format_for(path)) {
    case DisparityFormat::kPng16:
      write_disparity_png(path, disparity, options.png_scale);
      return;
    case DisparityFormat::kPfm:
      write_pfm(path, nan_to_infinity(disparity));
      return;
    case DisparityFormat::kNpy:
      write_npy_matrix(path, disparity);
      return;
  }
}

}  // namespace rose::data
