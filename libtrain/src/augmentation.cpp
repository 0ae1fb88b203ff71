#include "rose/train/augmentation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rose::train {

double Range::draw(std::mt19937_64& generator) const {
  if (high <= low) return low;
  return std::uniform_real_distribution<double>(low, high)(generator);
}

JitterTarget jitter_target_from_name(const std::string& name) {
  if (name == "adverse") return JitterTarget::kAdverse;
  if (name == "clear") return JitterTarget::kClear;
  if (name == "both") return JitterTarget::kBoth;
  throw std::invalid_argument("unknown colour jitter target '" + name + "' (adverse, clear, both)");
}

std::string jitter_target_name(JitterTarget target) {
  switch (target) {
    case JitterTarget::kAdverse:
      return "adverse";
    case JitterTarget::kClear:
      return "clear";
    case JitterTarget::kBoth:
      return "both";
  }
  return "?";
}

namespace {

cv::Mat grey_of(const cv::Mat& rgb) {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

void rotate_hue(cv::Mat& rgb, double turns) {
  if (turns == 0.0) return;
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);  // float: H in degrees [0, 360)
  const float shift = static_cast<float>(turns * 360.0);
  hsv.forEach<cv::Vec3f>([shift](cv::Vec3f& pixel, const int*) {
    pixel[0] = std::fmod(pixel[0] + shift + 360.0f, 360.0f);
  });
  cv::cvtColor(hsv, rgb, cv::COLOR_HSV2RGB);
}

}  // namespace

void jitter_colors(cv::Mat& image, const ColorJitter& jitter, std::mt19937_64& generator) {
  CV_Assert(image.type() == CV_32FC3);
  // Every factor is drawn first, so the draws do not depend on the image.
  const double brightness = jitter.brightness.draw(generator);
  const double contrast = jitter.contrast.draw(generator);
  const double saturation = jitter.saturation.draw(generator);
  const double hue = jitter.hue.draw(generator);
  const double gamma = jitter.gamma.draw(generator);
  // Which operations apply (torchvision's ColorJitter wrapped per operation, as released); with
  // probability 1 nothing is drawn, so such recipes keep their draws.
  bool applies[5] = {true, true, true, true, true};
  if (jitter.operation_probability < 1.0) {
    std::bernoulli_distribution apply(std::clamp(jitter.operation_probability, 0.0, 1.0));
    for (bool& flag : applies) flag = apply(generator);
  }

  if (applies[0]) {
    image *= brightness;
    cv::min(cv::max(image, 0.0), 1.0, image);
  }
  if (applies[1]) {
    const double mean_grey = cv::mean(grey_of(image))[0];
    image = (image - cv::Scalar::all(mean_grey)) * contrast + cv::Scalar::all(mean_grey);
    cv::min(cv::max(image, 0.0), 1.0, image);
  }
  if (applies[2]) {
    cv::Mat grey3;
    cv::cvtColor(grey_of(image), grey3, cv::COLOR_GRAY2RGB);
    image = grey3 + (image - grey3) * saturation;
    cv::min(cv::max(image, 0.0), 1.0, image);
  }
  if (applies[3]) rotate_hue(image, hue);
  if (applies[4]) {
    cv::pow(image, gamma, image);
    cv::min(cv::max(image, 0.0), 1.0, image);
  }
}

void mask_grid_cells(cv::Mat& image, int cell_size, double fraction, std::mt19937_64& generator) {
  std::bernoulli_distribution blank(std::clamp(fraction, 0.0, 1.0));
  for (int y = 0; y < image.rows; y += cell_size)
    for (int x = 0; x < image.cols; x += cell_size)
      if (blank(generator))
        image(cv::Rect(x, y, std::min(cell_size, image.cols - x),
                       std::min(cell_size, image.rows - y)))
            .setTo(cv::Scalar::all(0));
}

void occlude_box(cv::Mat& image, int min_side, int max_side, std::mt19937_64& generator) {
  const cv::Scalar mean = cv::mean(image);
  std::uniform_int_distribution<int> side(min_side, std::max(min_side, max_side - 1));
  const int width = std::min(side(generator), image.cols);
  const int height = std::min(side(generator), image.rows);
  const int x = std::uniform_int_distribution<int>(0, image.cols - width)(generator);
  const int y = std::uniform_int_distribution<int>(0, image.rows - height)(generator);
  image(cv::Rect(x, y, width, height)).setTo(mean);
}

}  // namespace rose::train
