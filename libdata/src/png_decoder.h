#pragma once

// PNG decoding through libpng with the toolkit's own error and warning handlers (private to
// libdata): libpng's defaults print "libpng error: ..." / "libpng warning: ..." lines to stderr,
// which a batch job's output must not carry; its errors come back here as FileErrors instead.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace rose::data {

// Why an image of this size is refused, or "" when it may be decoded.
using ImageSizeCheck = std::string (*)(long width, long height, int channels, int bytes_per_sample);

// RGB (3 channels) or grey (1), 8 or 16 bit: palettes and low bit depths are expanded, alpha is
// dropped. `size_problem` runs on the header before any allocation. Throws FileError naming the
// file.
cv::Mat decode_png_file(const std::filesystem::path& path, ImageSizeCheck size_problem);

}  // namespace rose::data
