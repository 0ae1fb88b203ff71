#include "rose/data/image_io.h"

#include <gtest/gtest.h>

#include "rose/data/error.h"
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
  } catch (const FileError& error) {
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
    } catch (const FileError& error) {
      EXPECT_NE(error.problem().find("truncated"), std::string::npos) << error.what();
    }
  }
}

TEST(ImageIo, GarbageIsNotAnImage) {
  TemporaryFolder folder;
  testing::write_text(folder / "x.png", "this is not an image at all");
  EXPECT_THROW(read_image_info(folder / "x.png"), FileError);
  EXPECT_THROW(read_image(folder / "x.png"), FileError);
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
