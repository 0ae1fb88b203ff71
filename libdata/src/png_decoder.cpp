#include "png_decoder.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "rose/core/error.h"

namespace rose::data {

namespace {

// Everything the decode changes after setjmp lives here, on the heap: automatic objects changed
// between setjmp and longjmp would have indeterminate values afterwards.
struct PngDecode {
  std::string error;    // libpng's message
  std::string refused;  // size_problem's verdict
  cv::Mat image;
  std::vector<png_bytep> rows;
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  static_cast<PngDecode*>(png_get_error_ptr(png))->error = message;
  png_longjmp(png, 1);
}

// Warnings (an sRGB profile libpng finds odd, a text chunk too long) do not change the pixels.
void on_warning(png_structp, png_const_charp) {}

}  // namespace

cv::Mat decode_png_file(const std::filesystem::path& path, ImageSizeCheck size_problem) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw core::FileError(path, "cannot open");
  const auto state = std::make_unique<PngDecode>();
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, state.get(), on_error, on_warning);
  if (!png) throw core::FileError(path, "cannot decode PNG: out of memory");
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (!state->refused.empty()) throw core::FileError(path, state->refused);
    throw core::FileError(path, "cannot decode image: " + state->error);
  }
  png_init_io(png, file.get());
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  const int colour_type = png_get_color_type(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (colour_type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) {
    png_set_tRNS_to_alpha(png);
    png_set_strip_alpha(png);
  }
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  if (bit_depth == 16) png_set_swap(png);
#endif
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const int channels = png_get_channels(png, info);
  const int bytes_per_sample = png_get_bit_depth(png, info) == 16 ? 2 : 1;
  state->refused =
      size_problem(static_cast<long>(width), static_cast<long>(height), channels, bytes_per_sample);
  if (!state->refused.empty()) png_longjmp(png, 1);
  state->image.create(static_cast<int>(height), static_cast<int>(width),
                      CV_MAKETYPE(bytes_per_sample == 2 ? CV_16U : CV_8U, channels));
  state->rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) state->rows[y] = state->image.ptr(static_cast<int>(y));
  png_read_image(png, state->rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return std::move(state->image);
}

}  // namespace rose::data
