#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "commands.h"
#include "option_flags.h"
#include "rose/core/error.h"
#include "rose/data/disparity_io.h"
#include "rose/data/earlier_outputs.h"
#include "rose/data/image_io.h"
#include "rose/eval/disparity_colors.h"
#include "rose/eval/predict_request.h"
#include "rose/eval/predictor_registry.h"

namespace rose::tools::bench {

namespace {

// The largest finite value, the colour scale's top when --max-disp is not given.
float largest_disparity(const cv::Mat1f& disparity) {
  float largest = 0.0f;
  for (const float value : disparity)
    if (std::isfinite(value)) largest = std::max(largest, value);
  return largest > 0.0f ? largest : 1.0f;
}

}  // namespace

void add_predict_command(CLI::App& app, ToolContext&) {
  auto options = std::make_shared<eval::PredictRequest>();
  CLI::App* command = app.add_subcommand(
      "predict",
      "Run a predictor on one stereo pair and write its disparity map (.pfm, .npy, or a 16-bit "
      ".png at 256 per pixel, chosen by the extension of --out), optionally as a coloured "
      "picture too. Prints the time and peak memory of the prediction.");
  add_option_flags(*command, eval::predict_request_options(), options);
  command->callback([options] {
    // Before the (possibly long) prediction: never write over the pair itself (the same file
    // under another name included), nor over what is not an earlier output; then the formats.
    for (const std::string* output : {&options->out, &options->color})
      for (const std::string* input : {&options->left, &options->right})
        if (!output->empty() &&
            std::filesystem::weakly_canonical(*output) == std::filesystem::weakly_canonical(*input))
          throw core::UsageError("'" + *output + "' is the input image " + *input +
                                 "; choose another output");
    core::require_writable_output(options->out, "--out", options->force,
                                  data::earlier_disparity_map());
    if (!options->color.empty())
      core::require_writable_output(options->color, "--color", options->force,
                                    data::earlier_picture());
    data::disparity_format_for(options->out);
    if (!options->color.empty() && std::filesystem::path(options->color).extension() != ".png")
      throw core::UsageError("--color " + options->color +
                             ": the coloured map is written as a "
                             "PNG; give a .png name");
    const auto predictor = eval::make_predictor(options->predictor, options->predictor_options());

    eval::PredictionInput input;
    input.left = data::as_rgb8(data::read_image(options->left));
    input.right = data::as_rgb8(data::read_image(options->right));
    if (input.left.size() != input.right.size())
      throw core::FileError(options->right, "is " + std::to_string(input.right.cols) + "x" +
                                                std::to_string(input.right.rows) +
                                                ", the left image " +
                                                std::to_string(input.left.cols) + "x" +
                                                std::to_string(input.left.rows));
    input.size = input.left.size();
    input.image_path = std::filesystem::path(options->left).filename().string();
    const eval::MeasuredPrediction measured = eval::predict_measured(*predictor, input);
    const cv::Mat1f& disparity = measured.prediction.disparity;
    if (disparity.size() != input.size)
      throw std::runtime_error(options->predictor + " gave a " + std::to_string(disparity.cols) +
                               "x" + std::to_string(disparity.rows) + " map for a " +
                               std::to_string(input.size.width) + "x" +
                               std::to_string(input.size.height) + " pair");
    data::write_disparity(options->out, disparity);
    const float top =
        options->max_disp ? static_cast<float>(*options->max_disp) : largest_disparity(disparity);
    if (!options->color.empty())
      data::write_image(options->color, eval::colorize_disparity(disparity, top));

    std::int64_t predicted = 0;
    for (const float value : disparity) predicted += std::isfinite(value);
    nlohmann::json json{
        {"predictor", predictor->id()},
        {"version", predictor->version()},
        {"out", options->out},
        {"width", input.size.width},
        {"height", input.size.height},
        {"density", static_cast<double>(predicted) / static_cast<double>(input.size.area())},
        {"seconds", measured.seconds},
        {"peak_memory_bytes", measured.peak_memory_bytes}};
    if (options->json) {
      std::cout << json.dump() << '\n';
      return;
    }
    std::printf("%s: %dx%d disparity from %s in %.3f s, peak memory %.1f MiB, density %.3f\n",
                options->out.c_str(), input.size.width, input.size.height, predictor->id().c_str(),
                measured.seconds,
                static_cast<double>(measured.peak_memory_bytes) / (1024.0 * 1024.0),
                json["density"].get<double>());
  });
}

}  // namespace rose::tools::bench
