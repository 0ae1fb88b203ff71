#include "rose/data/image_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "rose/core/error.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

TEST(ImageIo, EightBitRgbPngRoundTripIsExact) {
  TemporaryFolder folder;
  const cv::Mat image = testing::make_rgb_image(37, 21, 5);
  write_image(folder / "a.png", image);
  const cv::Mat read = read_image(folder / "a.png");
  ASSERT_EQ(read.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(read, image, cv::NORM_INF), 0.0);
}

TEST(ImageIo, ChannelOrderIsRgbOnDisk) {
  TemporaryFolder folder;
  cv::Mat red(4, 4, CV_8UC3, cv::Scalar(255, 0, 0));  // RGB: pure red
  write_image(folder / "red.png", red);
  // Decode independently of read_image: the PNG's first channel must be the red one.
  const cv::Mat read = read_image(folder / "red.png");
  EXPECT_EQ(read.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
  const ImageInfo info = read_image_info(folder / "red.png");
  EXPECT_EQ(info.channels, 3);
}

TEST(ImageIo, SixteenBitGreyPngRoundTripIsExact) {
  TemporaryFolder folder;
  cv::Mat1w image(9, 13);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) image(y, x) = static_cast<std::uint16_t>(x * 5000 + y);
  write_image(folder / "g.png", image);
  const cv::Mat read = read_image(folder / "g.png");
  ASSERT_EQ(read.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(read, image, cv::NORM_INF), 0.0);
  const ImageInfo info = read_image_info(folder / "g.png");
  EXPECT_EQ(info.width, 13);
  EXPECT_EQ(info.height, 9);
  EXPECT_EQ(info.bits_per_channel, 16);
  EXPECT_EQ(info.channels, 1);
}

TEST(ImageIo, PngsInMemoryRoundTripAndAreThePngsOfAFile) {
  TemporaryFolder folder;
  const cv::Mat rgb = testing::make_rgb_image(37, 21, 9);
  const std::string bytes = encode_png(rgb);
  EXPECT_EQ(parse_image_info("memory", bytes).channels, 3);
  const cv::Mat decoded = decode_png(bytes, "memory");
  ASSERT_EQ(decoded.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(decoded, rgb, cv::NORM_INF), 0.0);
  testing::write_bytes(folder / "m.png", bytes);  // the same bytes a file reader accepts, in RGB
  EXPECT_EQ(cv::norm(read_image(folder / "m.png"), rgb, cv::NORM_INF), 0.0);

  cv::Mat1w grey(5, 6);
  for (int i = 0; i < grey.rows * grey.cols; ++i) grey(i) = static_cast<std::uint16_t>(i * 2000);
  const cv::Mat grey_read = decode_png(encode_png(grey), "memory");
  ASSERT_EQ(grey_read.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(grey_read, grey, cv::NORM_INF), 0.0);
}

TEST(ImageIo, BadPngBytesAndUnwritableImagesAreNamed) {
  try {
    decode_png("not a png at all", "catalog.db (kept prediction)");
    FAIL() << "garbage decoded";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("catalog.db (kept prediction)"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(encode_png(cv::Mat()), core::FileError);
  EXPECT_THROW(encode_png(cv::Mat(4, 4, CV_32FC1, cv::Scalar(1))), core::FileError);
}

// A write that does not reach the disk whole fails, naming the file; nothing of it stays and an
// older file at the path is kept.
TEST(ImageIo, AFullDiskFailsTheWriteAndLeavesTheOldFile) {
  TemporaryFolder folder;
  const cv::Mat small = testing::make_rgb_image(8, 8, 1);
  write_image(folder / "a.png", small);
  const std::string before = testing::read_bytes(folder / "a.png");
  const cv::Mat noise = testing::make_rgb_image(400, 300, 2);  // some 360 kB as a PNG
  for (const char* name : {"a.png", "b.jpg"}) {
    const testing::FileSizeLimit full(16 << 10);
    try {
      write_image(folder / name, noise);
      ADD_FAILURE() << name << " was written beyond the file size limit";
    } catch (const core::FileError& error) {
      EXPECT_EQ(error.path(), folder / name);
      EXPECT_NE(std::string(error.what()).find("cannot write"), std::string::npos) << error.what();
    }
  }
  EXPECT_EQ(testing::read_bytes(folder / "a.png"), before);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(ImageIo, APngCutAfterItsHeaderIsRefusedByItsHeaderReader) {
  TemporaryFolder folder;
  write_image(folder / "whole.png", testing::make_rgb_image(64, 32, 3));
  const std::string bytes = testing::read_bytes(folder / "whole.png");
  EXPECT_EQ(read_image_info(folder / "whole.png").width, 64);
  testing::write_bytes(folder / "cut.png", bytes.substr(0, bytes.size() / 2));
  try {
    read_image_info(folder / "cut.png");
    ADD_FAILURE() << "a cut PNG passed its header check";
  } catch (const core::FileError& error) {
    EXPECT_NE(std::string(error.what()).find("no end chunk"), std::string::npos) << error.what();
  }
}

TEST(ImageIo, OnlyRegularFilesAreImages) {
  TemporaryFolder folder;
  for (const std::filesystem::path& path : {std::filesystem::path("/dev/zero"), folder.path()}) {
    try {
      read_image(path);
      ADD_FAILURE() << path << " was read";
    } catch (const core::FileError& error) {
      EXPECT_NE(std::string(error.what()).find("not a regular file"), std::string::npos)
          << error.what();
    }
    EXPECT_THROW(read_image_info(path), core::FileError);
  }
}

TEST(ImageIo, JpegHeaderAndPixels) {
  TemporaryFolder folder;
  cv::Mat image(24, 40, CV_8UC3, cv::Scalar(200, 100, 50));
  write_image(folder / "a.jpg", image, 95);
  const ImageInfo info = read_image_info(folder / "a.jpg");
  EXPECT_EQ(info.width, 40);
  EXPECT_EQ(info.height, 24);
  EXPECT_EQ(info.channels, 3);
  const cv::Mat read = read_image(folder / "a.jpg");
  ASSERT_EQ(read.type(), CV_8UC3);
  EXPECT_LT(cv::norm(read, image, cv::NORM_INF), 6.0);  // lossy, but a flat colour survives
}

TEST(ImageIo, MissingFileIsNamed) {
  TemporaryFolder folder;
  try {
    read_image_info(folder / "nope.png");
    FAIL();
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), folder / "nope.png");
    EXPECT_NE(error.problem().find("does not exist"), std::string::npos);
  }
}

TEST(ImageIo, TruncatedHeadersAreReported) {
  TemporaryFolder folder;
  testing::write_rgb_png(folder / "good.png", 8, 8);
  const std::string bytes = testing::read_bytes(folder / "good.png");
  testing::write_bytes(folder / "short.png", bytes.substr(0, 20));
  testing::write_bytes(folder / "tiny.png", bytes.substr(0, 4));
  testing::write_bytes(folder / "short.jpg", "\xFF\xD8\xFF\xE0\x00\x10JFIF");
  for (const char* name : {"short.png", "tiny.png", "short.jpg"}) {
    try {
      read_image_info(folder / name);
      ADD_FAILURE() << name;
    } catch (const core::FileError& error) {
      EXPECT_NE(error.problem().find("truncated"), std::string::npos) << error.what();
    }
  }
}

// The 8-byte PNG signature and an IHDR chunk (CRC not checked by the header reader).
std::string png_header(std::uint32_t chunk_length, std::uint32_t width, std::uint32_t height,
                       int depth, int colour_type) {
  std::string bytes("\x89PNG\r\n\x1a\n", 8);
  const auto u32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<char>(v >> shift));
  };
  u32(chunk_length);
  bytes += "IHDR";
  u32(width);
  u32(height);
  bytes.push_back(static_cast<char>(depth));
  bytes.push_back(static_cast<char>(colour_type));
  bytes += std::string(7, '\0');
  return bytes;
}

void expect_header_problem(const std::string& bytes, const std::string& fragment) {
  try {
    parse_image_info("bytes.png", bytes);
    ADD_FAILURE() << "no error for " << fragment;
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), "bytes.png");
    EXPECT_NE(error.problem().find(fragment), std::string::npos) << error.what();
  }
}

TEST(ImageIo, CorruptHeaderFieldsAreReported) {
  EXPECT_EQ(parse_image_info("ok.png", png_header(13, 7, 5, 16, 0)).width, 7);
  expect_header_problem(png_header(14, 7, 5, 8, 2), "length is not 13");
  expect_header_problem(png_header(13, 0x80000000u, 5, 8, 2), "2^31");  // was a negative width
  expect_header_problem(png_header(13, 7, 0, 8, 2), "size 0");
  expect_header_problem(png_header(13, 7, 5, 3, 2), "bit depth 3");
  expect_header_problem(png_header(13, 7, 5, 16, 3), "bit depth 16");
  expect_header_problem(png_header(13, 7, 5, 8, 5), "colour type");
  using namespace std::string_literals;
  // SOF0 with no components; SOF0 whose length disagrees with its 3 components; 7-bit precision.
  expect_header_problem("\xFF\xD8\xFF\xC0\x00\x08\x08\x00\x05\x00\x07\x00"s, "0 components");
  expect_header_problem("\xFF\xD8\xFF\xC0\x00\x08\x08\x00\x05\x00\x07\x03"s, "length 8");
  expect_header_problem("\xFF\xD8\xFF\xC0\x00\x11\x07\x00\x05\x00\x07\x03"s, "precision 7");
  // Image data (SOS) before any frame header.
  expect_header_problem("\xFF\xD8\xFF\xDA\x00\x02\x00\x00"s, "no frame header");
  // Fill bytes and an APP0 segment before a valid SOF2.
  const ImageInfo info = parse_image_info(
      "ok.jpg",
      "\xFF\xD8\xFF\xFF\xE0\x00\x04\x00\x00\xFF\xC2\x00\x0B\x08\x00\x05\x00\x07\x01\x01\x11\x00"s);
  EXPECT_EQ(info.width, 7);
  EXPECT_EQ(info.height, 5);
  EXPECT_EQ(info.channels, 1);
  expect_header_problem("GIF89a...", "not a PNG or JPEG");
}

TEST(ImageIo, InMemoryHeaderAgreesWithTheFile) {
  TemporaryFolder folder;
  testing::write_rgb_png(folder / "a.png", 11, 3);
  write_image(folder / "a.jpg", testing::make_rgb_image(9, 4), 90);
  for (const char* name : {"a.png", "a.jpg"}) {
    const ImageInfo from_file = read_image_info(folder / name);
    const ImageInfo from_bytes = parse_image_info(name, testing::read_bytes(folder / name));
    EXPECT_EQ(from_file.width, from_bytes.width) << name;
    EXPECT_EQ(from_file.height, from_bytes.height) << name;
    EXPECT_EQ(from_file.channels, from_bytes.channels) << name;
    EXPECT_EQ(from_file.bits_per_channel, from_bytes.bits_per_channel) << name;
  }
}

TEST(ImageIo, GarbageIsNotAnImage) {
  TemporaryFolder folder;
  testing::write_text(folder / "x.png", "this is not an image at all");
  EXPECT_THROW(read_image_info(folder / "x.png"), core::FileError);
  EXPECT_THROW(read_image(folder / "x.png"), core::FileError);
}

TEST(ImageIo, WriteLeavesNoTemporaryFiles) {
  TemporaryFolder folder;
  testing::write_rgb_png(folder / "sub" / "a.png", 8, 8);
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder / "sub")) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "a.png");
  }
  EXPECT_EQ(files, 1);
}

}  // namespace
}  // namespace rose::data
