#pragma once

// Image files through OpenImageIO.
//
// Channel order: images in memory are cv::Mat in **RGB** order (not OpenCV's usual BGR), 8-bit
// (CV_8UC3) or 16-bit (CV_16UC3); single-channel images are CV_8UC1 / CV_16UC1. Every reader and
// writer of the toolkit keeps to this, so a Mat can go to a network or a file unchanged.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace rose::data {

struct ImageInfo {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bits_per_channel = 0;  // 8 or 16 for the formats the toolkit writes
};

// Reads only the header (no pixel decoding). PNG and JPEG headers are parsed directly, which is
// what makes indexing hundreds of thousands of files fast; other formats go through OpenImageIO.
// Throws FileError for a missing file or an unreadable or truncated header.
ImageInfo read_image_info(const std::filesystem::path& path);
// The PNG/JPEG part of read_image_info for the leading bytes of a file (`path` names the source in
// errors); anything that is neither is a FileError.
ImageInfo parse_image_info(const std::filesystem::path& path, const std::string& bytes);

// Reads the whole image in its own bit depth (8 or 16 bit), RGB order, alpha dropped.
cv::Mat read_image(const std::filesystem::path& path);

// `image` as 8-bit RGB, what stereo predictors take: grey becomes three equal channels, 16-bit
// values are scaled by 1/257.
cv::Mat as_rgb8(const cv::Mat& image);

// Writes an 8- or 16-bit image with 1 or 3 channels (RGB order) atomically. The format follows the
// extension (.png, .jpg/.jpeg, .tif, ...). `jpeg_quality` is used for JPEG only.
void write_image(const std::filesystem::path& path, const cv::Mat& image, int jpeg_quality = 95);

// The same as PNG bytes in memory (reports embed them; the catalog keeps a few), and back. `what`
// names the bytes' source in errors.
// PNGs are written at zlib's level 1 (here and by write_image): a few percent larger than level 6,
// about 3x faster to encode, which every batch job does for every output.
std::string encode_png(const cv::Mat& image);
cv::Mat decode_png(const std::string& bytes, const std::string& what);
// Any format OpenImageIO writes and reads from memory ("png", "jpg", ...); `jpeg_quality` is used
// for JPEG only.
std::string encode_image(const cv::Mat& image, const std::string& format, int jpeg_quality = 95);
cv::Mat decode_image(const std::string& bytes, const std::string& format, const std::string& what);

}  // namespace rose::data
