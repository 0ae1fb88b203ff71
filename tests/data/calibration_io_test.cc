#include "rose/data/calibration_io.h"

#include <gtest/gtest.h>

#include <cmath>

#include "numpy_pickle_writer.h"
#include "rose/core/error.h"
#include "test_support.h"

namespace rose::data {
namespace {

using testing::TemporaryFolder;

void expect_problem(const std::filesystem::path& path,
                    Calibration (*reader)(const std::filesystem::path&),
                    const std::string& fragment) {
  try {
    reader(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), path);
    EXPECT_NE(error.problem().find(fragment), std::string::npos) << error.what();
  }
}

TEST(CalibrationIo, Kitti2015FromRectifiedProjections) {
  TemporaryFolder folder;
  testing::write_text(folder / "000000.txt", testing::kitti2015_calibration_text());
  const Calibration c = read_kitti2015_calibration(folder / "000000.txt");
  EXPECT_DOUBLE_EQ(c.fx, 721.5377);
  EXPECT_DOUBLE_EQ(c.fy, 721.5377);
  EXPECT_DOUBLE_EQ(c.cx, 609.5593);
  EXPECT_DOUBLE_EQ(c.cy, 172.854);
  EXPECT_NEAR(c.baseline_m, (44.85728 + 339.5242) / 721.5377, 1e-12);  // 0.5327 m
  EXPECT_DOUBLE_EQ(c.doffs, 0.0);
}

TEST(CalibrationIo, Kitti2012UsesTheColourCameras) {
  TemporaryFolder folder;
  testing::write_text(folder / "000000.txt",
                      "P0: 7.070912e+02 0.000000e+00 6.018873e+02 0.000000e+00 0.000000e+00 "
                      "7.070912e+02 1.831104e+02 0.000000e+00 0.000000e+00 0.000000e+00 "
                      "1.000000e+00 0.000000e+00\n"
                      "P1: 7.070912e+02 0.000000e+00 6.018873e+02 -3.798145e+02 0.000000e+00 "
                      "7.070912e+02 1.831104e+02 0.000000e+00 0.000000e+00 0.000000e+00 "
                      "1.000000e+00 0.000000e+00\n"
                      "P2: 7.070912e+02 0.000000e+00 6.018873e+02 4.688783e+01 0.000000e+00 "
                      "7.070912e+02 1.831104e+02 1.178601e-01 0.000000e+00 0.000000e+00 "
                      "1.000000e+00 6.203223e-03\n"
                      "P3: 7.070912e+02 0.000000e+00 6.018873e+02 -3.334597e+02 0.000000e+00 "
                      "7.070912e+02 1.831104e+02 1.930130e+00 0.000000e+00 0.000000e+00 "
                      "1.000000e+00 3.318498e-03\n");
  const Calibration c = read_kitti2012_calibration(folder / "000000.txt");
  EXPECT_DOUBLE_EQ(c.fx, 707.0912);
  EXPECT_NEAR(c.baseline_m, (46.88783 + 333.4597) / 707.0912, 1e-12);
}

TEST(CalibrationIo, DrivingStereoWithAndWithoutProjectionTranslation) {
  TemporaryFolder folder;
  const std::string intrinsics = "1.003556e+03 0.000000e+00 4.382080e+02 ";
  testing::write_text(folder / "with.txt",
                      "calib_time: 2018-07-09\n"
                      "P_rect_101: " +
                          intrinsics +
                          "0 0 1.003556e+03 1.913390e+02 0 0 0 1 0\n"
                          "P_rect_103: " +
                          intrinsics + "-5.470720e+02 0 1.003556e+03 1.913390e+02 0 0 0 1 0\n");
  Calibration c = read_drivingstereo_calibration(folder / "with.txt");
  EXPECT_DOUBLE_EQ(c.fx, 1003.556);
  EXPECT_NEAR(c.baseline_m, 547.072 / 1003.556, 1e-12);
  testing::write_text(folder / "without.txt", "P_rect_101: " + intrinsics +
                                                  "0 0 1.003556e+03 1.913390e+02 0 0 0 1 0\n"
                                                  "P_rect_103: " +
                                                  intrinsics +
                                                  "0 0 1.003556e+03 1.913390e+02 0 0 0 1 0\n"
                                                  "T_103: -5.4513e-01 1.2e-03 -3.0e-03\n");
  c = read_drivingstereo_calibration(folder / "without.txt");
  EXPECT_NEAR(c.baseline_m, std::hypot(0.54513, 0.0012, 0.003), 1e-12);
}

TEST(CalibrationIo, MiddleburyWithDoffsInMillimetres) {
  TemporaryFolder folder;
  testing::write_text(folder / "calib.txt",
                      "cam0=[4161.221 0 1445.577; 0 4161.221 984.686; 0 0 1]\n"
                      "cam1=[4161.221 0 1654.636; 0 4161.221 984.686; 0 0 1]\n"
                      "doffs=209.059\nbaseline=176.252\nwidth=2880\nheight=1988\nndisp=280\n"
                      "isint=0\nvmin=33\nvmax=218\ndyavg=0\ndymax=0\n");
  const Calibration c = read_middlebury_calibration(folder / "calib.txt");
  EXPECT_DOUBLE_EQ(c.fx, 4161.221);
  EXPECT_DOUBLE_EQ(c.cx, 1445.577);
  EXPECT_DOUBLE_EQ(c.cy, 984.686);
  EXPECT_DOUBLE_EQ(c.doffs, 209.059);
  EXPECT_DOUBLE_EQ(c.baseline_m, 0.176252);
  // depth (mm) = baseline * f / (d + doffs): at d = 100 px, 2.3736 m.
  cv::Mat1f d(1, 1, 100.0f);
  EXPECT_NEAR(depth_from_disparity(d, c)(0, 0), 0.176252 * 4161.221 / 309.059, 1e-5);
}

TEST(CalibrationIo, Ms2FromPickledNumpyDict) {
  TemporaryFolder folder;
  const testing::TestArray k{{3, 3}, {764.5, 0, 612.3, 0, 764.5, 194.1, 0, 0, 1}};
  const testing::TestArray t{{3, 1}, {-299.2, 0.4, 1.1}};
  const testing::TestArray r{{3, 3}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  for (const int protocol : {2, 3, 4}) {
    testing::write_bytes(
        folder / "calib.npy",
        testing::numpy_saved_dict({{"K_rgbL", k}, {"K_rgbR", k}, {"R_rgbR", r}, {"T_rgbR", t}},
                                  protocol));
    const Calibration c = read_ms2_calibration(folder / "calib.npy");
    EXPECT_DOUBLE_EQ(c.fx, 764.5) << "protocol " << protocol;
    EXPECT_DOUBLE_EQ(c.cx, 612.3);
    EXPECT_DOUBLE_EQ(c.cy, 194.1);
    EXPECT_DOUBLE_EQ(c.baseline_m, 0.2992);  // millimetres -> metres
  }
}

TEST(CalibrationIo, MalformedFilesNameTheProblem) {
  TemporaryFolder folder;
  testing::write_text(folder / "missing_key.txt", "P_rect_02: 1 0 1 0 0 1 1 0 0 0 1 0\n");
  expect_problem(folder / "missing_key.txt", read_kitti2015_calibration, "P_rect_03");
  testing::write_text(folder / "short.txt",
                      "P_rect_02: 1 0 1 0 0 1 1 0 0 0 1 0\nP_rect_03: 1 0 1\n");
  expect_problem(folder / "short.txt", read_kitti2015_calibration, "expected 12");
  testing::write_text(folder / "no_colon.txt", "this is not a calibration file\n");
  expect_problem(folder / "no_colon.txt", read_kitti2015_calibration, "line 1");
  testing::write_text(folder / "zero_baseline.txt",
                      "P_rect_02: 700 0 600 0 0 700 170 0 0 0 1 0\n"
                      "P_rect_03: 700 0 600 0 0 700 170 0 0 0 1 0\n");
  expect_problem(folder / "zero_baseline.txt", read_kitti2015_calibration, "baseline");
  expect_problem(folder / "absent.txt", read_kitti2015_calibration, "does not exist");
  testing::write_text(folder / "calib.txt", "cam0=[1 2 3]\nbaseline=100\n");
  expect_problem(folder / "calib.txt", read_middlebury_calibration, "3x3");
  testing::write_text(folder / "calib.npy", "not numpy");
  expect_problem(folder / "calib.npy", read_ms2_calibration, "bad magic");
}

TEST(CalibrationIo, NonFiniteAndNonPositiveValuesNameTheKey) {
  TemporaryFolder folder;
  const std::string right = "P_rect_03: 700 0 600 -378 0 700 170 0 0 0 1 0\n";
  const auto kitti = [&](const std::string& name, const std::string& left_line,
                         const std::string& right_line, const std::string& fragment) {
    testing::write_text(folder / name, left_line + right_line);
    expect_problem(folder / name, read_kitti2015_calibration, fragment);
  };
  // NaN, infinities and an overflowing literal all parse as numbers; each is named with its key.
  kitti("nan.txt", "P_rect_02: nan 0 600 0 0 700 170 0 0 0 1 0\n", right,
        "'P_rect_02' has a non-finite");
  kitti("inf.txt", "P_rect_02: 700 0 600 0 0 700 170 0 0 0 1 0\n",
        "P_rect_03: 700 0 600 -inf 0 700 170 0 0 0 1 0\n",
        "'P_rect_03' has a non-finite value (-inf at position 4)");
  kitti("huge.txt", "P_rect_02: 700 0 1e999 0 0 700 170 0 0 0 1 0\n", right,
        "'P_rect_02' has a non-finite");
  kitti("fx.txt", "P_rect_02: -700 0 600 0 0 700 170 0 0 0 1 0\n", right,
        "focal length fx from 'P_rect_02' must be finite and positive");
  kitti("fy.txt", "P_rect_02: 700 0 600 0 0 0 170 0 0 0 1 0\n", right, "focal length fy");
  kitti("baseline.txt", "P_rect_02: 700 0 600 0 0 700 170 0 0 0 1 0\n",
        "P_rect_03: 700 0 600 378 0 700 170 0 0 0 1 0\n",
        "baseline from 'P_rect_02' and 'P_rect_03' must be finite and positive (got -0.54)");
  // Finite inputs whose baseline overflows: (1e308 - -1e308) / 1e-300.
  kitti("overflow.txt", "P_rect_02: 1e-300 0 600 1e308 0 700 170 0 0 0 1 0\n",
        "P_rect_03: 700 0 600 -1e308 0 700 170 0 0 0 1 0\n", "baseline");

  testing::write_text(
      folder / "kitti2012.txt",
      "P2: 700 0 600 0 0 700 170 0 0 0 1 0\nP3: 700 0 600 -378 0 700 nan 0 0 0 1 0\n");
  expect_problem(folder / "kitti2012.txt", read_kitti2012_calibration, "'P3' has a non-finite");
  testing::write_text(folder / "driving.txt",
                      "P_rect_101: 700 0 600 0 0 700 170 0 0 0 1 0\n"
                      "P_rect_103: 700 0 600 0 0 700 170 0 0 0 1 0\nT_103: inf 0 0\n");
  expect_problem(folder / "driving.txt", read_drivingstereo_calibration,
                 "'T_103' has a non-finite");

  const std::string cams =
      "cam0=[4161.2 0 1445.5; 0 4161.2 984.6; 0 0 1]\n"
      "cam1=[4161.2 0 1654.6; 0 4161.2 984.6; 0 0 1]\n";
  testing::write_text(folder / "mb_nan.txt", cams + "doffs=209.059\nbaseline=nan\n");
  expect_problem(folder / "mb_nan.txt", read_middlebury_calibration, "'baseline' has a non-finite");
  testing::write_text(folder / "mb_doffs.txt", cams + "doffs=inf\nbaseline=176.2\n");
  expect_problem(folder / "mb_doffs.txt", read_middlebury_calibration, "'doffs' has a non-finite");
  testing::write_text(folder / "mb_cam.txt",
                      "cam0=[4161.2 0 1445.5; 0 inf 984.6; 0 0 1]\n"
                      "cam1=[4161.2 0 1654.6; 0 4161.2 984.6; 0 0 1]\nbaseline=176.2\n");
  expect_problem(folder / "mb_cam.txt", read_middlebury_calibration, "'cam0' has a non-finite");
  testing::write_text(folder / "mb_zero.txt", cams + "baseline=0\n");
  expect_problem(folder / "mb_zero.txt", read_middlebury_calibration,
                 "baseline from 'baseline' must be finite and positive");

  const double nan = std::nan("");
  const testing::TestArray t{{3, 1}, {-299.2, 0.4, 1.1}};
  testing::write_bytes(
      folder / "k.npy",
      testing::numpy_saved_dict(
          {{"K_rgbL", {{3, 3}, {764.5, 0, 612.3, 0, nan, 194.1, 0, 0, 1}}}, {"T_rgbR", t}}));
  expect_problem(folder / "k.npy", read_ms2_calibration, "'K_rgbL' has a non-finite");
  const testing::TestArray k{{3, 3}, {764.5, 0, 612.3, 0, 764.5, 194.1, 0, 0, 1}};
  testing::write_bytes(folder / "t.npy",
                       testing::numpy_saved_dict({{"K_rgbL", k}, {"T_rgbR", {{3}, {nan, 0, 0}}}}));
  expect_problem(folder / "t.npy", read_ms2_calibration, "'T_rgbR' has a non-finite");
  testing::write_bytes(
      folder / "f.npy",
      testing::numpy_saved_dict(
          {{"K_rgbL", {{3, 3}, {-764.5, 0, 612.3, 0, 764.5, 194.1, 0, 0, 1}}}, {"T_rgbR", t}}));
  expect_problem(folder / "f.npy", read_ms2_calibration, "focal length fx from 'K_rgbL'");
}

TEST(Calibration, DepthAndDisparityAreInverse) {
  Calibration c;
  c.fx = c.fy = 721.5377;
  c.baseline_m = 0.54;
  cv::Mat1f disparity(1, 4);
  disparity << 10.0f, 50.0f, std::nanf(""), 0.0f;
  const cv::Mat1f depth = depth_from_disparity(disparity, c);
  EXPECT_NEAR(depth(0, 0), 721.5377 * 0.54 / 10.0, 1e-4);
  EXPECT_TRUE(std::isnan(depth(0, 2)));
  EXPECT_TRUE(std::isnan(depth(0, 3)));  // zero disparity: infinitely far, unknown depth
  const cv::Mat1f back = disparity_from_depth(depth, c);
  EXPECT_NEAR(back(0, 0), 10.0f, 1e-4);
  EXPECT_NEAR(back(0, 1), 50.0f, 1e-4);
}

}  // namespace
}  // namespace rose::data
