#include "rose/data/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <istream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "png_decoder.h"
#include "rose/core/atomic_file.h"
#include "rose/core/error.h"
#include "rose/core/regular_file.h"

namespace rose::data {
namespace fs = std::filesystem;

namespace {

std::uint32_t big_endian_u32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}
std::uint16_t big_endian_u16(const unsigned char* p) {
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

// PNG: the 8-byte signature is followed by the IHDR chunk (length 13, "IHDR", width, height,
// depth, colour type, ...).
ImageInfo parse_png_header(const fs::path& path, std::istream& in) {
  std::array<unsigned char, 18> header{};  // after the signature
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  if (in.gcount() < static_cast<std::streamsize>(header.size()))
    throw core::FileError(path, "truncated PNG header");
  if (std::string_view(reinterpret_cast<const char*>(&header[4]), 4) != "IHDR")
    throw core::FileError(path, "corrupt PNG header (no IHDR chunk)");
  if (big_endian_u32(&header[0]) != 13)
    throw core::FileError(path, "corrupt PNG header (IHDR chunk length is not 13)");
  const std::uint32_t width = big_endian_u32(&header[8]);
  const std::uint32_t height = big_endian_u32(&header[12]);
  // The PNG specification limits both to 2^31 - 1.
  constexpr std::uint32_t kMaxExtent = 0x7FFFFFFFu;
  if (width == 0 || height == 0) throw core::FileError(path, "corrupt PNG header (size 0)");
  if (width > kMaxExtent || height > kMaxExtent)
    throw core::FileError(path, "corrupt PNG header (width or height above 2^31 - 1)");
  ImageInfo info;
  info.width = static_cast<int>(width);
  info.height = static_cast<int>(height);
  const int depth = header[16];
  info.bits_per_channel = depth;
  bool depth_allowed = false;
  switch (header[17]) {
    case 0:  // grey: 1, 2, 4, 8, 16
      info.channels = 1;
      depth_allowed = depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
      break;
    case 2:
      info.channels = 3;
      depth_allowed = depth == 8 || depth == 16;
      break;
    case 3:  // palette: 1, 2, 4, 8 bit indices, expanded to 8-bit RGB
      info.channels = 3;
      info.bits_per_channel = 8;
      depth_allowed = depth == 1 || depth == 2 || depth == 4 || depth == 8;
      break;
    case 4:
      info.channels = 2;
      depth_allowed = depth == 8 || depth == 16;
      break;
    case 6:
      info.channels = 4;
      depth_allowed = depth == 8 || depth == 16;
      break;
    default:
      throw core::FileError(path, "corrupt PNG header (unknown colour type)");
  }
  if (!depth_allowed)
    throw core::FileError(path, "corrupt PNG header (bit depth " + std::to_string(depth) +
                                    " is not allowed for colour type " +
                                    std::to_string(header[17]) + ")");
  return info;
}

// JPEG: walk the marker segments up to the first start-of-frame (SOF0..SOF15 except DHT, JPG,
// DAC), whose payload holds precision, height, width and component count. `in` is positioned
// just after the SOI marker.
ImageInfo parse_jpeg_header(const fs::path& path, std::istream& in) {
  while (true) {
    unsigned char marker[2];
    in.read(reinterpret_cast<char*>(marker), 2);
    if (in.gcount() < 2)
      throw core::FileError(path, "truncated JPEG header (no frame header found)");
    if (marker[0] != 0xFF) throw core::FileError(path, "corrupt JPEG header (bad marker)");
    int code = marker[1];
    while (code == 0xFF) {  // fill bytes before a marker
      const int next = in.get();
      if (next == EOF) throw core::FileError(path, "truncated JPEG header (no frame header found)");
      code = next;
    }
    if (code == 0x01 || (code >= 0xD0 && code <= 0xD7)) continue;  // TEM, RSTn: no length
    if (code == 0xD8 || code == 0xD9 || code == 0xDA)
      throw core::FileError(path, "corrupt JPEG header (no frame header before the image data)");
    unsigned char length_bytes[2];
    in.read(reinterpret_cast<char*>(length_bytes), 2);
    if (in.gcount() < 2)
      throw core::FileError(path, "truncated JPEG header (no frame header found)");
    const int length = big_endian_u16(length_bytes);
    if (length < 2) throw core::FileError(path, "corrupt JPEG header (bad segment length)");
    const bool is_frame =
        code >= 0xC0 && code <= 0xCF && code != 0xC4 && code != 0xC8 && code != 0xCC;
    if (is_frame) {
      unsigned char frame[6];
      in.read(reinterpret_cast<char*>(frame), 6);
      if (in.gcount() < 6) throw core::FileError(path, "truncated JPEG frame header");
      ImageInfo info;
      info.bits_per_channel = frame[0];
      info.height = big_endian_u16(&frame[1]);
      info.width = big_endian_u16(&frame[3]);
      info.channels = frame[5];
      if (info.width <= 0 || info.height <= 0)
        throw core::FileError(path, "corrupt JPEG header (size 0)");
      if (info.channels < 1 || info.channels > 4 || length != 8 + 3 * info.channels)
        throw core::FileError(path, "corrupt JPEG header (frame header with " +
                                        std::to_string(info.channels) + " components and length " +
                                        std::to_string(length) + ")");
      if (info.bits_per_channel != 8 && info.bits_per_channel != 12 && info.bits_per_channel != 16)
        throw core::FileError(path, "corrupt JPEG header (precision " +
                                        std::to_string(info.bits_per_channel) + " bits)");
      return info;
    }
    in.seekg(length - 2, std::ios::cur);
  }
}

// PNG or JPEG by their magic bytes; false when the stream is neither (the position is then
// undefined). Throws FileError for a truncated or corrupt header.
bool parse_known_header(const fs::path& path, std::istream& in, ImageInfo& info) {
  unsigned char magic[8] = {};
  in.read(reinterpret_cast<char*>(magic), 8);
  const auto got = in.gcount();
  static constexpr unsigned char kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (got == 8 && std::equal(magic, magic + 8, kPngMagic)) {
    info = parse_png_header(path, in);
    return true;
  }
  if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) {
    in.clear();
    in.seekg(2);
    info = parse_jpeg_header(path, in);
    return true;
  }
  if (got < 8) throw core::FileError(path, "truncated image header (file too short)");
  return false;
}

// A PNG ends with its IEND chunk: one cut after its header (a copy that stopped) is refused
// without decoding it, by looking at its last bytes (a little trailing data is tolerated).
void require_png_end(const fs::path& path, std::istream& in) {
  static const std::string kEnd("IEND\xAE\x42\x60\x82", 8);
  in.clear();
  in.seekg(0, std::ios::beg);
  char magic[4] = {};
  in.read(magic, 4);
  if (in.gcount() != 4 || magic[1] != 'P' || magic[2] != 'N' || magic[3] != 'G') return;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);
  std::string bytes(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(bytes.data(), tail);
  if (bytes.find(kEnd) == std::string::npos)
    throw core::FileError(path, "cut short: the PNG has no end chunk (IEND); copy it again");
}

// A device, a FIFO or a folder is never an image: /dev/zero would be read for ever.
void require_regular_image_file(const fs::path& path) { core::regular_file_size(path, "an image"); }

ImageInfo read_info_with_oiio(const fs::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw core::FileError(path, "unreadable image header: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  ImageInfo info;
  info.width = spec.width;
  info.height = spec.height;
  info.channels = spec.nchannels;
  info.bits_per_channel = static_cast<int>(spec.format.size() * 8);
  return info;
}

}  // namespace

ImageInfo read_image_info(const fs::path& path) {
  require_regular_image_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    throw core::FileError(path, fs::exists(path, ec) ? "cannot open" : "file does not exist");
  }
  ImageInfo info;
  if (parse_known_header(path, in, info)) {
    require_png_end(path, in);
    return info;
  }
  return read_info_with_oiio(path);
}

ImageInfo parse_image_info(const fs::path& path, const std::string& bytes) {
  std::istringstream in(bytes);
  ImageInfo info;
  if (!parse_known_header(path, in, info)) throw core::FileError(path, "not a PNG or JPEG header");
  return info;
}

namespace {

// A forged header must not make us allocate: the largest image a stereo dataset has is far below
// this (8K x 8K x 4 channels x 16 bit is 512 MiB).
std::string image_size_problem(long width, long height, int channels, int bytes_per_sample) {
  constexpr long kMaxSide = 1 << 15;
  constexpr long long kMaxBytes = 1LL << 30;
  if (width >= 1 && height >= 1 && width <= kMaxSide && height <= kMaxSide && channels >= 1 &&
      channels <= 4 && 1LL * width * height * channels * bytes_per_sample <= kMaxBytes)
    return "";
  return "image header declares " + std::to_string(width) + "x" + std::to_string(height) + "x" +
         std::to_string(channels) + ", beyond what the toolkit reads";
}

bool has_png_extension(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  return extension == ".png";
}

}  // namespace

cv::Mat read_image(const fs::path& path) {
  require_regular_image_file(path);
  // PNGs through libpng with quiet handlers (png_decoder.h); other formats through OpenImageIO.
  if (has_png_extension(path)) return decode_png_file(path, image_size_problem);
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) throw core::FileError(path, "unreadable image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  const bool sixteen_bit = spec.format.size() > 1;
  const OIIO::TypeDesc type = sixteen_bit ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  const int depth = sixteen_bit ? CV_16U : CV_8U;
  if (const std::string problem =
          image_size_problem(spec.width, spec.height, spec.nchannels, sixteen_bit ? 2 : 1);
      !problem.empty())
    throw core::FileError(path, problem);
  cv::Mat all(spec.height, spec.width, CV_MAKETYPE(depth, spec.nchannels));
  if (!input->read_image(0, 0, 0, spec.nchannels, type, all.data))
    throw core::FileError(path, "cannot decode image: " + input->geterror());
  // Drop alpha (RGBA -> RGB, grey+alpha -> grey).
  if (spec.nchannels == 4 || spec.nchannels == 2) {
    cv::Mat colour;
    const int keep = spec.nchannels - 1;
    colour.create(all.size(), CV_MAKETYPE(depth, keep));
    std::vector<int> pairs;
    for (int c = 0; c < keep; ++c) {
      pairs.push_back(c);
      pairs.push_back(c);
    }
    cv::mixChannels(&all, 1, &colour, 1, pairs.data(), keep);
    return colour;
  }
  if (spec.nchannels != 1 && spec.nchannels != 3)
    throw core::FileError(path, "unsupported channel count " + std::to_string(spec.nchannels));
  return all;
}

namespace {

void require_writable_image(const std::string& what, const cv::Mat& image) {
  if (image.empty()) throw core::FileError(what, "refusing to write an empty image");
  const int depth = image.depth();
  if ((depth != CV_8U && depth != CV_16U) || (image.channels() != 1 && image.channels() != 3))
    throw core::FileError(what, "images are written as 8/16-bit with 1 or 3 channels");
}

// Opens `output` on `name` (or its proxy), writes the image and closes it.
void write_with(OIIO::ImageOutput& output, const std::string& name, const cv::Mat& image,
                OIIO::ImageSpec spec) {
  const cv::Mat contiguous = image.isContinuous() ? image : image.clone();
  if (!output.open(name, spec) || !output.write_image(spec.format, contiguous.data) ||
      !output.close())
    throw core::FileError(name, "cannot write image: " + output.geterror());
}

OIIO::ImageSpec spec_of(const cv::Mat& image) {
  return OIIO::ImageSpec(image.cols, image.rows, image.channels(),
                         image.depth() == CV_8U ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
}

}  // namespace

void write_image(const fs::path& path, const cv::Mat& image, int jpeg_quality) {
  require_writable_image(path.string(), image);
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension == ".png" || extension == ".jpg" || extension == ".jpeg") {
    // Encoded in memory, then written with every write checked: OpenImageIO's file writers do not
    // all report a full disk, and a cut PNG must never be taken for a written one.
    std::string bytes;
    try {
      bytes = encode_image(image, extension == ".png" ? "png" : "jpg", jpeg_quality);
    } catch (const core::FileError& error) {
      throw core::FileError(path, error.problem());
    }
    core::write_file_atomically(path, bytes);
    return;
  }
  core::write_atomically(path, [&](const fs::path& temporary) {
    auto output = OIIO::ImageOutput::create(temporary.string());
    if (!output)
      throw core::FileError(path, "no image writer for this extension: " + OIIO::geterror());
    OIIO::ImageSpec spec = spec_of(image);
    if (extension == ".jpg" || extension == ".jpeg")
      spec.attribute("Compression", "jpeg:" + std::to_string(jpeg_quality));
    write_with(*output, temporary.string(), image, spec);
  });
}

cv::Mat as_rgb8(const cv::Mat& image) {
  cv::Mat eight = image;
  if (image.depth() != CV_8U)
    image.convertTo(eight, CV_8U, image.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
  if (eight.channels() == 1) {
    cv::Mat rgb;
    cv::cvtColor(eight, rgb, cv::COLOR_GRAY2RGB);
    return rgb;
  }
  return eight;
}

std::string encode_image(const cv::Mat& image, const std::string& format, int jpeg_quality) {
  require_writable_image("a " + format + " image in memory", image);
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  auto output = OIIO::ImageOutput::create(format);
  if (!output || !output->set_ioproxy(&proxy))
    throw std::runtime_error("OpenImageIO cannot write " + format +
                             " to memory: " + OIIO::geterror());
  OIIO::ImageSpec spec = spec_of(image);
  if (format == "jpg" || format == "jpeg")
    spec.attribute("Compression", "jpeg:" + std::to_string(jpeg_quality));
  // zlib's level 1, not OpenImageIO's 6: on the noisy images a weather makes, 3x faster to write
  // for a few percent more bytes (bench/synthesis_throughput: the encode was 60 % of a run).
  if (format == "png") spec.attribute("png:compressionLevel", 1);
  write_with(*output, "memory." + format, image, spec);
  return std::string(bytes.begin(), bytes.end());
}

std::string encode_png(const cv::Mat& image) { return encode_image(image, "png"); }

cv::Mat decode_image(const std::string& bytes, const std::string& format, const std::string& what) {
  OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
  auto input = OIIO::ImageInput::create(format);
  if (!input || !input->set_ioproxy(&proxy))
    throw std::runtime_error("OpenImageIO cannot read " + format +
                             " from memory: " + OIIO::geterror());
  OIIO::ImageSpec spec;
  if (!input->open("memory." + format, spec))
    throw core::FileError(what, "not a " + format + " image: " + input->geterror());
  if (const std::string problem = image_size_problem(spec.width, spec.height, spec.nchannels,
                                                     static_cast<int>(spec.format.size()));
      !problem.empty() || (spec.nchannels != 1 && spec.nchannels != 3))
    throw core::FileError(what, problem.empty() ? "an image of " + std::to_string(spec.nchannels) +
                                                      " channels (1 or 3 are kept)"
                                                : problem);
  const bool sixteen_bit = spec.format.size() > 1;
  cv::Mat image(spec.height, spec.width, CV_MAKETYPE(sixteen_bit ? CV_16U : CV_8U, spec.nchannels));
  if (!input->read_image(0, 0, 0, spec.nchannels,
                         sixteen_bit ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8, image.data))
    throw core::FileError(what, "cannot decode the image: " + input->geterror());
  return image;
}

cv::Mat decode_png(const std::string& bytes, const std::string& what) {
  return decode_image(bytes, "png", what);
}

}  // namespace rose::data
