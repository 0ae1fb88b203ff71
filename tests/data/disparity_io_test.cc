#include "rose/data/disparity_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "rose/core/error.h"
#include "rose/data/disparity_png.h"
#include "rose/data/image_io.h"
#include "rose/data/npy.h"
#include "rose/data/pfm.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

// Same NaN pattern, and finite values within `tolerance`.
void expect_same_disparity(const cv::Mat1f& a, const cv::Mat1f& b, float tolerance) {
  ASSERT_EQ(a.size(), b.size());
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      ASSERT_EQ(std::isnan(a(y, x)), std::isnan(b(y, x))) << "at " << x << "," << y;
      if (!std::isnan(a(y, x))) {
        ASSERT_NEAR(a(y, x), b(y, x), tolerance) << "at " << x << "," << y;
      }
    }
}

// The FileError of `read` names `path` and its problem contains `fragment`.
template <typename Read>
void expect_file_error(const std::filesystem::path& path, Read read, const std::string& fragment) {
  try {
    read(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(error.problem().find(fragment), std::string::npos) << error.what();
  }
}

TEST(DisparityPng, RoundTripIsExactToOneOverScale) {
  TemporaryFolder folder;
  const cv::Mat1f disparity = testing::make_disparity(31, 17);
  for (const double scale : {256.0, 128.0}) {
    write_disparity(folder / "d.png", disparity, {scale});
    const cv::Mat1f read = read_disparity(folder / "d.png", {scale});
    expect_same_disparity(read, disparity, static_cast<float>(0.5 / scale) + 1e-6f);
    // Reading again and writing again is bit-exact: quantisation happens once.
    write_disparity(folder / "e.png", read, {scale});
    EXPECT_EQ(testing::read_bytes(folder / "d.png"), testing::read_bytes(folder / "e.png"));
  }
}

TEST(DisparityPng, ZeroIsInvalidAndValidPixelsNeverBecomeZero) {
  cv::Mat1f disparity(1, 5);
  disparity << 0.0f, 0.001f, std::nanf(""), 300.0f, -2.0f;
  const cv::Mat1w values = encode_disparity_png_values(disparity, 256.0);
  EXPECT_EQ(values(0, 0), 1);  // d = 0 is valid: stored as the smallest non-zero value
  EXPECT_EQ(values(0, 1), 1);
  EXPECT_EQ(values(0, 2), 0);      // NaN -> invalid
  EXPECT_EQ(values(0, 3), 65535);  // clamped
  EXPECT_EQ(values(0, 4), 0);      // negative -> invalid
  const cv::Mat1f decoded = decode_disparity_png_values(values, 256.0);
  EXPECT_FLOAT_EQ(decoded(0, 0), 1.0f / 256.0f);
  EXPECT_TRUE(std::isnan(decoded(0, 2)));
}

TEST(DisparityPng, RejectsEightBitImages) {
  TemporaryFolder folder;
  testing::write_rgb_png(folder / "rgb.png", 4, 4);
  EXPECT_THROW(read_disparity(folder / "rgb.png"), core::FileError);
}

TEST(DisparityPng, ForgedHeaderSizeFailsBeforeDecoding) {
  TemporaryFolder folder;
  write_disparity(folder / "d.png", testing::make_disparity(8, 6), {256.0});
  std::string bytes = testing::read_bytes(folder / "d.png");
  // IHDR width and height (bytes 16..23) set to 60000 x 60000: 7.2 GB of pixels in a tiny file.
  for (int i = 16; i < 24; i += 4) {
    bytes[i] = 0;
    bytes[i + 1] = 0;
    bytes[i + 2] = static_cast<char>(0xEA);
    bytes[i + 3] = 0x60;
  }
  testing::write_bytes(folder / "forged.png", bytes);
  expect_file_error(
      folder / "forged.png",
      [](const std::filesystem::path& path) { return read_disparity_png(path, 256.0); },
      "60000 x 60000");
  // An 8-bit header is refused from the header, naming what it found.
  testing::write_rgb_png(folder / "rgb.png", 4, 4);
  expect_file_error(
      folder / "rgb.png",
      [](const std::filesystem::path& path) { return read_disparity_png(path, 256.0); },
      "3 channels of 8 bits");
}

// Writes a PFM by hand, independent of write_pfm, to pin down the on-disk conventions.
std::string hand_made_pfm(const char* magic, int width, int height, int channels,
                          bool little_endian, const std::vector<float>& top_row_first) {
  std::string bytes = std::string(magic) + "\n" + std::to_string(width) + " " +
                      std::to_string(height) + "\n" + (little_endian ? "-1.000000" : "1.000000") +
                      "\n";
  const int row_values = width * channels;
  for (int row = height - 1; row >= 0; --row) {
    for (int i = 0; i < row_values; ++i) {
      float value = top_row_first[row * row_values + i];
      char raw[4];
      std::memcpy(raw, &value, 4);
      if (!little_endian) std::reverse(raw, raw + 4);
      bytes.append(raw, 4);
    }
  }
  return bytes;
}

TEST(Pfm, ReadsBottomUpRowsInBothByteOrders) {
  TemporaryFolder folder;
  const std::vector<float> values = {1, 2, 3, 4, 5, 6};  // 3 x 2, top row first
  for (const bool little : {true, false}) {
    testing::write_bytes(folder / "a.pfm", hand_made_pfm("Pf", 3, 2, 1, little, values));
    const cv::Mat image = read_pfm(folder / "a.pfm");
    ASSERT_EQ(image.type(), CV_32FC1);
    ASSERT_EQ(image.size(), cv::Size(3, 2));
    EXPECT_EQ(image.at<float>(0, 0), 1.0f);
    EXPECT_EQ(image.at<float>(0, 2), 3.0f);
    EXPECT_EQ(image.at<float>(1, 0), 4.0f);
    EXPECT_EQ(read_pfm_size(folder / "a.pfm"), cv::Size(3, 2));
  }
}

TEST(Pfm, ThreeChannelAndOddSizesRoundTrip) {
  TemporaryFolder folder;
  cv::Mat colour(7, 5, CV_32FC3);
  cv::randu(colour, -100.0, 100.0);
  for (const ByteOrder order : {ByteOrder::kLittleEndian, ByteOrder::kBigEndian}) {
    write_pfm(folder / "c.pfm", colour, order);
    const cv::Mat read = read_pfm(folder / "c.pfm");
    ASSERT_EQ(read.type(), CV_32FC3);
    EXPECT_EQ(cv::norm(read, colour, cv::NORM_INF), 0.0);
  }
  const std::vector<float> values(3 * 1 * 3, 2.5f);
  testing::write_bytes(folder / "h.pfm", hand_made_pfm("PF", 3, 1, 3, false, values));
  EXPECT_EQ(read_pfm(folder / "h.pfm").at<cv::Vec3f>(0, 2), cv::Vec3f(2.5f, 2.5f, 2.5f));
}

TEST(Pfm, InfinityMeansUnknown) {
  TemporaryFolder folder;
  const float inf = std::numeric_limits<float>::infinity();
  testing::write_bytes(folder / "d.pfm", hand_made_pfm("Pf", 2, 1, 1, true, {inf, 7.5f}));
  const cv::Mat1f disparity = read_disparity(folder / "d.pfm");
  EXPECT_TRUE(std::isnan(disparity(0, 0)));
  EXPECT_EQ(disparity(0, 1), 7.5f);
  // Writing turns NaN back into +inf, as Middlebury expects.
  write_disparity(folder / "e.pfm", disparity);
  EXPECT_EQ(read_pfm(folder / "e.pfm").at<float>(0, 0), inf);
}

TEST(Pfm, DisparityRoundTripIsExact) {
  TemporaryFolder folder;
  const cv::Mat1f disparity = testing::make_disparity(33, 9);
  write_disparity(folder / "d.pfm", disparity);
  expect_same_disparity(read_disparity(folder / "d.pfm"), disparity, 0.0f);
}

TEST(Pfm, MalformedFilesAreReported) {
  TemporaryFolder folder;
  testing::write_text(folder / "magic.pfm", "P6\n3 2\n255\n");
  testing::write_text(folder / "header.pfm", "Pf\nthree 2\n-1.0\n");
  testing::write_bytes(folder / "short.pfm", "Pf\n3 2\n-1.0\n" + std::string(8, '\0'));
  for (const char* name : {"magic.pfm", "header.pfm", "short.pfm"}) {
    EXPECT_THROW(read_disparity(folder / name), core::FileError) << name;
  }
  testing::write_bytes(folder / "colour.pfm",
                       hand_made_pfm("PF", 1, 1, 3, true, {1.0f, 2.0f, 3.0f}));
  EXPECT_THROW(read_disparity(folder / "colour.pfm"), core::FileError);
}

TEST(Pfm, HugeDeclaredSizeFailsBeforeAllocating) {
  TemporaryFolder folder;
  const auto read = [](const std::filesystem::path& path) { return read_pfm(path); };
  // 2e9 x 2e9 floats would be 16 EB; the file has 16 bytes of data.
  testing::write_bytes(folder / "huge.pfm",
                       "Pf\n2000000000 2000000000\n-1.0\n" + std::string(16, '\0'));
  expect_file_error(folder / "huge.pfm", read, "truncated PFM data");
  // width * height * 3 * 4 overflows 64 bits.
  testing::write_bytes(folder / "overflow.pfm",
                       "PF\n2147483647 2147483647\n-1.0\n" + std::string(12, '\0'));
  expect_file_error(folder / "overflow.pfm", read, "truncated PFM data");
  // One row too few.
  testing::write_bytes(folder / "row.pfm", "Pf\n2 3\n-1.0\n" + std::string(16, '\0'));
  expect_file_error(folder / "row.pfm", read, "the file has 16 bytes");
}

TEST(Pfm, MalformedHeaderNumbersNameTheFile) {
  TemporaryFolder folder;
  const auto read = [](const std::filesystem::path& path) { return read_pfm(path); };
  const std::string data(8, '\0');
  int index = 0;
  // Out of int range (std::stoi threw out_of_range), signs, suffixes, NaN and infinite scales.
  for (const std::string& header : std::vector<std::string>{
           "Pf\n99999999999 1\n-1.0\n", "Pf\n-2 1\n-1.0\n", "Pf\n2x 1\n-1.0\n", "Pf\n2 1\nnan\n",
           "Pf\n2 1\ninf\n", "Pf\n2 1\n1e999\n", "Pf\n2 1\n0\n", "Pf\n2 1\n-1.0junk\n",
           "Pf\n" + std::string(100000, '7') + " 1\n-1.0\n"}) {
    const auto path = folder / ("bad" + std::to_string(index++) + ".pfm");
    testing::write_bytes(path, header + data);
    expect_file_error(path, read, "malformed PFM header");
  }
}

TEST(Pfm, DecodesBytesInMemory) {
  const std::vector<float> values = {1, 2, 3, 4, 5, 6};
  const cv::Mat image = decode_pfm("memory.pfm", hand_made_pfm("Pf", 3, 2, 1, false, values));
  ASSERT_EQ(image.size(), cv::Size(3, 2));
  EXPECT_EQ(image.at<float>(1, 2), 6.0f);
  EXPECT_THROW(decode_pfm("memory.pfm", "Pf\n3 2\n-1.0\n"), core::FileError);
}

TEST(Npy, DisparityRoundTripIsExact) {
  TemporaryFolder folder;
  const cv::Mat1f disparity = testing::make_disparity(11, 6);
  write_disparity(folder / "d.npy", disparity);
  expect_same_disparity(read_disparity(folder / "d.npy"), disparity, 0.0f);
  EXPECT_EQ(read_disparity_size(folder / "d.npy"), cv::Size(11, 6));
  const NpyHeader header = read_npy_header(folder / "d.npy");
  EXPECT_EQ(header.descr, "<f4");
  EXPECT_EQ(header.data_offset % 64, 0u);
}

TEST(Npy, ReadsFortranOrderAndBigEndian) {
  TemporaryFolder folder;
  // 2 x 3 matrix [[1,2,3],[4,5,6]] stored column-major, big-endian float32.
  std::string dict = "{'descr': '>f4', 'fortran_order': True, 'shape': (2, 3), }";
  dict.append(128 - 10 - dict.size() - 1, ' ');
  dict += '\n';
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(dict.size());
  bytes += '\0';
  bytes += dict;
  for (float value : {1.f, 4.f, 2.f, 5.f, 3.f, 6.f}) {
    char raw[4];
    std::memcpy(raw, &value, 4);
    std::reverse(raw, raw + 4);
    bytes.append(raw, 4);
  }
  testing::write_bytes(folder / "f.npy", bytes);
  const cv::Mat1f matrix = read_npy_matrix(folder / "f.npy");
  ASSERT_EQ(matrix.size(), cv::Size(3, 2));
  EXPECT_EQ(matrix(0, 1), 2.f);
  EXPECT_EQ(matrix(1, 0), 4.f);
  EXPECT_EQ(matrix(1, 2), 6.f);
}

// A version 1 .npy file with the header dictionary `dict` followed by `data`.
std::string hand_made_npy(std::string dict, const std::string& data) {
  dict.append(128 - 10 - dict.size() - 1, ' ');
  dict += '\n';
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(dict.size());
  bytes += '\0';
  return bytes + dict + data;
}

TEST(Npy, UnsupportedDtypesAreNamedNotStoi) {
  TemporaryFolder folder;
  const auto read = [](const std::filesystem::path& path) { return read_npy_matrix(path); };
  int index = 0;
  for (const char* descr : {"<fX", "|b1", "<c8", "<f", "<f16", "", "<U1", "<f2", "<i99999999999"}) {
    const auto path = folder / ("dtype" + std::to_string(index++) + ".npy");
    testing::write_bytes(path, hand_made_npy(std::string("{'descr': '") + descr +
                                                 "', 'fortran_order': False, 'shape': (1, 1), }",
                                             std::string(16, '\0')));
    expect_file_error(path, read, std::string("unsupported dtype '") + descr + "'");
  }
}

TEST(Npy, HugeShapeFailsBeforeAllocating) {
  TemporaryFolder folder;
  const auto read = [](const std::filesystem::path& path) { return read_npy_matrix(path); };
  const std::string data(16, '\0');
  testing::write_bytes(
      folder / "huge.npy",
      hand_made_npy("{'descr': '<f4', 'fortran_order': False, 'shape': (100000, 100000), }", data));
  expect_file_error(folder / "huge.npy", read, "truncated .npy data");
  // Both extents fit an int; (2^31 - 1)^2 elements of 8 bytes overflow 64 bits.
  testing::write_bytes(
      folder / "big.npy",
      hand_made_npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2147483647, 2147483647), }",
                    data));
  expect_file_error(folder / "big.npy", read, "truncated .npy data");
  testing::write_bytes(
      folder / "wide.npy",
      hand_made_npy("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 4294967296), }", data));
  expect_file_error(folder / "wide.npy", read, "too large");
  // The element count overflows 64 bits: caught while parsing the header.
  testing::write_bytes(
      folder / "overflow.npy",
      hand_made_npy(
          "{'descr': '<f4', 'fortran_order': False, 'shape': (4294967296, 4294967296, 2), }",
          data));
  expect_file_error(folder / "overflow.npy", read, "64 bits");
  EXPECT_THROW(read_npy_header(folder / "overflow.npy"), core::FileError);
  // Extents beyond int64 (std::stoll threw out_of_range), negative or not numbers.
  int index = 0;
  for (const char* shape : {"(99999999999999999999999, 2)", "(-1, 2)", "(2, x)", "(2,, 2)"}) {
    const auto path = folder / ("shape" + std::to_string(index++) + ".npy");
    testing::write_bytes(
        path, hand_made_npy(
                  std::string("{'descr': '<f4', 'fortran_order': False, 'shape': ") + shape + ", }",
                  data));
    expect_file_error(path, read, "shape extent");
  }
}

TEST(Npy, MalformedHeadersAndEmptyArrays) {
  TemporaryFolder folder;
  const auto read = [](const std::filesystem::path& path) { return read_npy_matrix(path); };
  testing::write_bytes(
      folder / "fortran.npy",
      hand_made_npy("{'descr': '<f4', 'fortran_order': Maybe, 'shape': (1, 1), }", "abcd"));
  expect_file_error(folder / "fortran.npy", read, "fortran_order");
  testing::write_bytes(folder / "descr.npy",
                       hand_made_npy("{'descr': <f4, 'shape': (1, 1), }", "abcd"));
  expect_file_error(folder / "descr.npy", read, "descr");
  testing::write_bytes(
      folder / "empty.npy",
      hand_made_npy("{'descr': '<f4', 'fortran_order': False, 'shape': (0, 3), }", ""));
  expect_file_error(folder / "empty.npy", read, "empty");
  // A version 2 header length beyond the file.
  testing::write_bytes(folder / "v2.npy", std::string("\x93NUMPY\x02\x00\xff\xff\xff\xff{}", 14));
  expect_file_error(folder / "v2.npy", read, "truncated .npy header");
}

TEST(Npy, IntegerDtypesAreConverted) {
  std::string data;
  for (const std::int64_t value : {-3, 5}) data.append(reinterpret_cast<const char*>(&value), 8);
  const cv::Mat1f i8 = decode_npy_matrix(
      "i8.npy", hand_made_npy("{'descr': '<i8', 'fortran_order': False, 'shape': (1, 2), }", data));
  EXPECT_EQ(i8(0, 0), -3.0f);
  EXPECT_EQ(i8(0, 1), 5.0f);
  const cv::Mat1f i1 = decode_npy_matrix(
      "i1.npy",
      hand_made_npy("{'descr': '|i1', 'fortran_order': False, 'shape': (2,1,1), }", "\xfe\x07"));
  EXPECT_EQ(i1(0, 0), -2.0f);
  EXPECT_EQ(i1(1, 0), 7.0f);
}

TEST(DisparityIo, UnknownExtensionIsAUsageError) {
  EXPECT_THROW(disparity_format_for("d.tiff"), core::UsageError);
}

TEST(DisparityIo, SizesFromHeaders) {
  TemporaryFolder folder;
  const cv::Mat1f disparity = testing::make_disparity(19, 7);
  for (const char* name : {"d.png", "d.pfm", "d.npy"}) {
    write_disparity(folder / name, disparity);
    EXPECT_EQ(read_disparity_size(folder / name), cv::Size(19, 7)) << name;
  }
}

}  // namespace
}  // namespace rose::data
