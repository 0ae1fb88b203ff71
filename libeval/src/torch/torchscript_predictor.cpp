#include "torch/torchscript_predictor.h"

#include <array>
#include <cmath>
#include <limits>

#include "parameter_reader.h"
#include "rose/core/error.h"
#include "rose/core/limits.h"
#include "rose/eval/predictor_parameters.h"
#include "rose/torchscript/torchscript_file.h"

namespace rose::eval {

namespace fs = std::filesystem;
using torchscript::TorchScriptFile;

namespace {

struct StereoNetworkInput {
  std::array<double, 2> input_range{0.0, 1.0};
  std::array<double, 3> mean{0.0, 0.0, 0.0};
  std::array<double, 3> std{1.0, 1.0, 1.0};
  int multiple_of = 32;
  int iterations = 0;  // 0: forward takes two arguments
  double disparity_sign = 1.0;
};

template <std::size_t N>
std::array<double, N> read_numbers(const fs::path& file, const nlohmann::json& metadata,
                                   const char* key, std::array<double, N> fallback) {
  if (!metadata.contains(key)) return fallback;
  const nlohmann::json& value = metadata[key];
  if (!value.is_array() || value.size() != N)
    throw core::FileError(file, std::string("rose.json: ") + key + " must be a list of " +
                                    std::to_string(N) + " numbers");
  std::array<double, N> numbers{};
  for (std::size_t i = 0; i < N; ++i) {
    if (!value[i].is_number())
      throw core::FileError(file, std::string("rose.json: ") + key + " must hold numbers");
    numbers[i] = value[i].get<double>();
  }
  return numbers;
}

StereoNetworkInput read_network_input(const fs::path& file, const nlohmann::json& metadata) {
  StereoNetworkInput input;
  input.input_range = read_numbers(file, metadata, "input_range", input.input_range);
  input.mean = read_numbers(file, metadata, "mean", input.mean);
  input.std = read_numbers(file, metadata, "std", input.std);
  input.multiple_of = metadata.value("multiple_of", input.multiple_of);
  input.iterations = metadata.value("iterations", input.iterations);
  input.disparity_sign = metadata.value("disparity_sign", input.disparity_sign);
  if (input.multiple_of < 1) throw core::FileError(file, "rose.json: multiple_of must be >= 1");
  return input;
}

class TorchScriptPredictor final : public Predictor {
 public:
  TorchScriptPredictor(fs::path path, TorchScriptFile file, StereoNetworkInput input)
      : path_(std::move(path)), file_(std::move(file)), input_(input) {}

  std::string id() const override { return "torchscript"; }
  std::string version() const override {
    return file_.metadata.value("name", path_.filename().string()) + " xxh3:" + file_.content_hash;
  }
  bool thread_safe() const override { return false; }
  std::string compute_device() const override { return file_.device.str(); }

  Prediction predict(const PredictionInput& input) override {
    const int height = input.left.rows;
    const int width = input.left.cols;
    torch::NoGradGuard no_grad;
    const torch::Tensor left = to_network(input.left);
    const torch::Tensor right = to_network(input.right);
    std::vector<torch::jit::IValue> arguments{left, right};
    if (input_.iterations > 0) arguments.emplace_back(static_cast<std::int64_t>(input_.iterations));
    const torch::jit::IValue output = torchscript::run_forward(file_, path_, std::move(arguments));
    torch::Tensor disparity = last_tensor(output);
    if (disparity.dim() == 4 && disparity.size(1) == 1) disparity = disparity.squeeze(1);
    if (disparity.dim() != 3 || disparity.size(0) != 1 || disparity.size(1) < height ||
        disparity.size(2) < width)
      throw core::FileError(path_, "forward returned shape " + torchscript::shape_of(disparity) +
                                       ", expected [1,1," + std::to_string(left.size(2)) + "," +
                                       std::to_string(left.size(3)) + "]");
    disparity = disparity[0]
                    .slice(0, 0, height)
                    .slice(1, 0, width)
                    .to(torch::kCPU, torch::kFloat)
                    .mul(input_.disparity_sign)
                    .contiguous();
    // A network predicts every pixel: a value that is not a number is a fault, not a hole.
    const std::int64_t unfinite =
        disparity.numel() - torch::isfinite(disparity).sum().item<std::int64_t>();
    if (unfinite > 0)
      throw core::FileError(path_, "forward gave " + std::to_string(unfinite) + " of " +
                                       std::to_string(disparity.numel()) +
                                       " disparities that are not numbers");
    Prediction prediction;
    prediction.disparity = cv::Mat1f(height, width, disparity.data_ptr<float>()).clone();
    return prediction;
  }

 private:
  // RGB 8-bit HxWx3 -> [1,3,H',W'] on the module's device and dtype, normalised and padded.
  torch::Tensor to_network(const cv::Mat& image) const {
    torch::Tensor tensor = torchscript::images_to_tensor({image});
    const double scale = (input_.input_range[1] - input_.input_range[0]) / 255.0;
    tensor = tensor.mul(scale).add(input_.input_range[0]);
    const torch::Tensor mean =
        torch::tensor({input_.mean[0], input_.mean[1], input_.mean[2]}, torch::kFloat)
            .view({1, 3, 1, 1});
    const torch::Tensor std =
        torch::tensor({input_.std[0], input_.std[1], input_.std[2]}, torch::kFloat)
            .view({1, 3, 1, 1});
    tensor = tensor.sub(mean).div(std);
    return torchscript::pad_to_multiple(tensor, input_.multiple_of).to(file_.device, file_.dtype);
  }

  torch::Tensor last_tensor(const torch::jit::IValue& output) const {
    if (output.isTensor()) return output.toTensor();
    if (output.isTensorList()) {
      const auto list = output.toTensorVector();
      if (!list.empty()) return list.back();
    }
    if (output.isList()) {
      const auto list = output.toListRef();
      if (!list.empty() && list.back().isTensor()) return list.back().toTensor();
    }
    if (output.isTuple()) {
      const auto& elements = output.toTupleRef().elements();
      if (!elements.empty() && elements.back().isTensor()) return elements.back().toTensor();
    }
    throw core::FileError(path_, "forward returned " + output.tagKind() + ", not a tensor");
  }

  fs::path path_;
  TorchScriptFile file_;
  StereoNetworkInput input_;
};

}  // namespace

std::unique_ptr<Predictor> make_torchscript_predictor(const fs::path& path,
                                                      const PredictorOptions& options,
                                                      std::ostream* warnings) {
  ParameterReader read("torchscript", options.parameters);
  const NetworkParameters parameters = read.read(torchscript_parameter_options());
  read.reject_unused();
  torchscript::set_torch_threads(parameters.threads);
  TorchScriptFile file = torchscript::load_torchscript_file(path, options.device);
  file.forward_limit_s = options.forward_limit_s;
  if (!file.has_metadata && warnings)
    *warnings << "warning: " << path.string()
              << " has no rose.json; assuming input_range [0, 1] and multiple_of 32\n";
  StereoNetworkInput input;
  try {
    input = read_network_input(path, file.metadata);
  } catch (const nlohmann::json::exception& error) {
    throw core::FileError(path, std::string("rose.json: ") + error.what());
  }
  return std::make_unique<TorchScriptPredictor>(path, std::move(file), input);
}

}  // namespace rose::eval
