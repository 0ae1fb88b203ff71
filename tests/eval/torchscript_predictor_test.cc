// The TorchScript predictor on modules the test defines, scripts and saves itself: normalisation,
// padding to a multiple and cropping back, the iterations argument, and broken modules.

#include <gtest/gtest.h>
#include <torch/script.h>

#include "rose/core/error.h"
#include "rose/eval/predictor_registry.h"
#include "scripted_module.h"
#include "test_support.h"

namespace rose::eval {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

using testing::save_scripted_module;

PredictionInput pair(int width, int height, std::uint8_t left_red) {
  PredictionInput input;
  input.left = cv::Mat(height, width, CV_8UC3, cv::Scalar(left_red, 0, 0));
  input.right = cv::Mat(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  input.size = input.left.size();
  return input;
}

TEST(TorchScriptPredictor, NormalisesPadsAndCropsBack) {
  TemporaryFolder folder;
  // Output: the left red channel (after normalisation) plus 10 * (padded height % 8 == 0) so the
  // test sees both the normalised value and that the network got a padded input.
  const fs::path file = save_scripted_module(
      folder / "net.pt", R"(
def forward(self, left, right):
    ok = 1.0 if left.size(2) % 8 == 0 and left.size(3) % 8 == 0 else 0.0
    return left[:, 0:1] + 10.0 * ok
)",
      R"({"name": "stub", "input_range": [0, 2], "mean": [1, 0, 0], "std": [0.5, 1, 1],
       "multiple_of": 8})");
  auto predictor = make_predictor("torchscript:" + file.string());
  EXPECT_FALSE(predictor->thread_safe());
  EXPECT_NE(predictor->version().find("stub xxh3:"), std::string::npos);
  // Red 255 -> 2.0 in [0, 2] -> (2 - 1) / 0.5 = 2; plus 10 for the padded size.
  const Prediction prediction = predictor->predict(pair(13, 7, 255));
  ASSERT_EQ(prediction.disparity.size(), cv::Size(13, 7));
  EXPECT_FLOAT_EQ(prediction.disparity(6, 12), 12.0f);
  EXPECT_FLOAT_EQ(prediction.disparity(0, 0), 12.0f);
}

TEST(TorchScriptPredictor, PassesIterationsAndFlipsTheSign) {
  TemporaryFolder folder;
  const fs::path file =
      save_scripted_module(folder / "iterative.pt", R"(
def forward(self, left, right, iterations: int):
    out = left[:, 0:1] * 0.0 + float(iterations)
    return [out * 0.5, out]
)",
                           R"({"multiple_of": 4, "iterations": 12, "disparity_sign": -1})");
  const Prediction prediction =
      make_predictor("torchscript:" + file.string())->predict(pair(6, 5, 0));
  EXPECT_FLOAT_EQ(prediction.disparity(4, 5), -12.0f);
}

TEST(TorchScriptPredictor, AFileWithoutMetadataGetsDefaults) {
  TemporaryFolder folder;
  const fs::path file = save_scripted_module(folder / "bare.pt", R"(
def forward(self, left, right):
    return left[:, 0:1]
)",
                                             "");
  // Default input range [0, 1]: red 255 -> 1.
  EXPECT_FLOAT_EQ(
      make_predictor("torchscript:" + file.string())->predict(pair(5, 3, 255)).disparity(1, 1),
      1.0f);
}

// The FileError that predicting through `file` raises (the test fails when there is none).
core::FileError forward_error(const fs::path& file) {
  try {
    make_predictor("torchscript:" + file.string())->predict(pair(8, 8, 0));
  } catch (const core::FileError& error) {
    return error;
  }
  ADD_FAILURE() << file << ": predicted without an error";
  return core::FileError(file, "no error");
}

TEST(TorchScriptPredictor, BrokenModulesGiveErrorsNamingTheFile) {
  TemporaryFolder folder;
  const fs::path wrong_shape = save_scripted_module(folder / "shape.pt", R"(
def forward(self, left, right):
    return left[:, :, 0:2, 0:2]
)",
                                                    "{}");
  const core::FileError shape_error = forward_error(wrong_shape);
  EXPECT_EQ(shape_error.path(), wrong_shape);
  EXPECT_NE(std::string(shape_error.what()).find("shape"), std::string::npos) << shape_error.what();

  const fs::path throws = save_scripted_module(folder / "throws.pt", R"(
def forward(self, left, right):
    return torch.matmul(left, right[:, :, 0:1, 0:1])
)",
                                               "{}");
  // The toolkit's sentence and the interpreter's last line, not its traceback.
  const std::string message = forward_error(throws).what();
  EXPECT_EQ(message.rfind(throws.string() + ": forward failed: ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.find("Traceback"), std::string::npos) << message;

  // Disparities that are not numbers: a failure, not a map of holes.
  const fs::path not_numbers = save_scripted_module(folder / "nan.pt", R"(
def forward(self, left, right):
    return left[:, 0:1] * float('nan')
)",
                                                    "{}");
  const std::string nan_message = forward_error(not_numbers).what();
  EXPECT_NE(nan_message.find("64 of 64 disparities that are not numbers"), std::string::npos)
      << nan_message;
  testing::write_text(folder / "junk.pt", "not a zip");
  EXPECT_THROW(make_predictor("torchscript:" + (folder / "junk.pt").string()), core::FileError);
  EXPECT_THROW(make_predictor("torchscript:" + (folder / "none.pt").string()), core::FileError);
}

TEST(TorchScriptPredictor, AProgramsOwnErrorIsItsMessage) {
  if (!testing::python_torch_available()) GTEST_SKIP() << "python3-torch is not installed";
  TemporaryFolder folder;
  const fs::path raises = folder / "raises.pt";
  ASSERT_TRUE(testing::script_with_python(
      raises, R"(def forward(self, left: torch.Tensor, right: torch.Tensor) -> torch.Tensor:
    if left.shape[3] < 64:
        raise ValueError("this network needs images at least 64 pixels wide")
    return left[:, 0:1])"));
  try {
    make_predictor("torchscript:" + raises.string())->predict(pair(8, 8, 0));
    FAIL() << "expected an error";
  } catch (const core::FileError& error) {
    EXPECT_EQ(error.path(), raises);
    EXPECT_EQ(std::string(error.what()),
              raises.string() +
                  ": forward failed: builtins.ValueError: this network needs images "
                  "at least 64 pixels wide");
  }
}

}  // namespace
}  // namespace rose::eval
