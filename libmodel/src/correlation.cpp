#include "rose/model/correlation.h"

#include <cmath>

namespace rose::model {

namespace F = torch::nn::functional;

namespace {

torch::Tensor halve_width(const torch::Tensor& x) {
  return F::avg_pool2d(x, F::AvgPool2dFuncOptions({1, 2}).stride({1, 2}));
}

// grid_sample with pixel coordinates (x, y) in the last dimension, corners aligned, zeros outside.
torch::Tensor sample_at_pixels(const torch::Tensor& image, const torch::Tensor& coords) {
  const int64_t height = image.size(2);
  const int64_t width = image.size(3);
  auto parts = coords.split(1, -1);
  torch::Tensor x = 2 * parts[0] / static_cast<double>(width - 1) - 1;
  torch::Tensor y = parts[1];
  if (height > 1) y = 2 * y / static_cast<double>(height - 1) - 1;
  return F::grid_sample(image, torch::cat({x, y}, -1),
                        F::GridSampleFuncOptions().mode(torch::kBilinear).align_corners(true));
}

torch::Tensor offsets(int radius, const torch::Tensor& like) {
  return torch::linspace(-radius, radius, 2 * radius + 1, like.options());
}

}  // namespace

AllPairsCorrelation::AllPairsCorrelation(const torch::Tensor& left, const torch::Tensor& right,
                                         int levels, int radius)
    : levels_(levels), radius_(radius) {
  const int64_t batch = left.size(0), channels = left.size(1), height = left.size(2),
                width1 = left.size(3), width2 = right.size(3);
  torch::Tensor volume =
      torch::einsum("aijk,aijh->ajkh", {left, right}) / std::sqrt(static_cast<double>(channels));
  volume = volume.reshape({batch * height * width1, 1, 1, width2});
  pyramid_.push_back(volume);
  for (int i = 1; i < levels_; ++i) pyramid_.push_back(halve_width(pyramid_.back()));
}

torch::Tensor AllPairsCorrelation::lookup(const torch::Tensor& coords) const {
  const int64_t batch = coords.size(0), height = coords.size(2), width = coords.size(3);
  const torch::Tensor x = coords.slice(1, 0, 1).permute({0, 2, 3, 1}).reshape({-1, 1, 1, 1});
  const torch::Tensor dx = offsets(radius_, coords).view({2 * radius_ + 1, 1});
  std::vector<torch::Tensor> levels;
  for (int i = 0; i < levels_; ++i) {
    const torch::Tensor x0 = dx + x / std::pow(2.0, i);  // [BHW, 1, 2r+1, 1]
    const torch::Tensor at = torch::cat({x0, torch::zeros_like(x0)}, -1);
    levels.push_back(sample_at_pixels(pyramid_[i], at).view({batch, height, width, -1}));
  }
  return torch::cat(levels, -1).permute({0, 3, 1, 2}).contiguous().to(torch::kFloat);
}

OnTheFlyCorrelation::OnTheFlyCorrelation(const torch::Tensor& left, const torch::Tensor& right,
                                         int levels, int radius)
    : levels_(levels), radius_(radius), left_(left) {
  right_pyramid_.push_back(right);
  for (int i = 1; i < levels_; ++i) right_pyramid_.push_back(halve_width(right_pyramid_.back()));
}

torch::Tensor OnTheFlyCorrelation::lookup(const torch::Tensor& coords) const {
  const torch::Tensor at = coords.permute({0, 2, 3, 1});  // [B, H, W, 2]
  const torch::Tensor dx = offsets(radius_, coords);
  const double scale = std::sqrt(static_cast<double>(left_.size(1)));
  std::vector<torch::Tensor> levels;
  for (int i = 0; i < levels_; ++i) {
    const torch::Tensor x = at.select(-1, 0) / std::pow(2.0, i);
    const torch::Tensor y = at.select(-1, 1);
    std::vector<torch::Tensor> taps;
    for (int k = 0; k < 2 * radius_ + 1; ++k) {
      const torch::Tensor grid = torch::stack({x + dx[k], y}, -1);  // [B, H, W, 2]
      const torch::Tensor warped = sample_at_pixels(right_pyramid_[i], grid);
      taps.push_back((warped * left_).sum(1));
    }
    levels.push_back(torch::stack(taps, -1) / scale);  // [B, H, W, 2r+1]
  }
  return torch::cat(levels, -1).permute({0, 3, 1, 2}).contiguous().to(torch::kFloat);
}

std::unique_ptr<Correlation> make_correlation(CorrelationKind kind, const torch::Tensor& left,
                                              const torch::Tensor& right, int levels, int radius) {
  if (kind == CorrelationKind::kOnTheFly)
    return std::make_unique<OnTheFlyCorrelation>(left, right, levels, radius);
  return std::make_unique<AllPairsCorrelation>(left, right, levels, radius);
}

}  // namespace rose::model
