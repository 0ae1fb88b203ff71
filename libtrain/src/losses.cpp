#include "rose/train/losses.h"

#include <cmath>
#include <stdexcept>

namespace rose::train {

namespace F = torch::nn::functional;

Penalty penalty_from_name(const std::string& name) {
  if (name == "l1") return Penalty::kAbsolute;
  if (name == "sqrt") return Penalty::kSquareRoot;
  if (name == "smooth_l1") return Penalty::kSmoothL1;
  throw std::invalid_argument("unknown penalty '" + name + "' (l1, sqrt, smooth_l1)");
}

std::string penalty_name(Penalty penalty) {
  switch (penalty) {
    case Penalty::kAbsolute:
      return "l1";
    case Penalty::kSquareRoot:
      return "sqrt";
    case Penalty::kSmoothL1:
      return "smooth_l1";
  }
  return "?";
}

std::string ssim_window_name(SsimWindow window) {
  return window == SsimWindow::kBox3 ? "box3" : "gaussian11";
}

std::string feature_distance_name(FeatureDistance distance) {
  return distance == FeatureDistance::kCosine ? "cosine" : "smooth_l1";
}

SsimWindow ssim_window_from_name(const std::string& name) {
  if (name == "box3") return SsimWindow::kBox3;
  if (name == "gaussian11") return SsimWindow::kGaussian11;
  throw std::invalid_argument("unknown SSIM window '" + name + "' (box3, gaussian11)");
}

FeatureDistance feature_distance_from_name(const std::string& name) {
  if (name == "cosine") return FeatureDistance::kCosine;
  if (name == "smooth_l1") return FeatureDistance::kSmoothL1;
  throw std::invalid_argument("unknown feature distance '" + name + "' (cosine, smooth_l1)");
}

MaskedMean masked_mean_from_name(const std::string& name) {
  if (name == "mask") return MaskedMean::kOverMask;
  if (name == "all") return MaskedMean::kOverAllPixels;
  throw std::invalid_argument("unknown mean '" + name + "' (mask, all)");
}

std::string masked_mean_name(MaskedMean mean) {
  return mean == MaskedMean::kOverMask ? "mask" : "all";
}

torch::Tensor masked_mean(const torch::Tensor& values, const torch::Tensor& mask, MaskedMean mean) {
  if (!mask.defined()) return values.mean();
  const torch::Tensor weights = mask.expand_as(values).flatten(1);
  // Per example, then over the batch: the loss of a batch split across processes is then the
  // mean of theirs. The clamp keeps an empty mask at 0 instead of 0/0.
  const torch::Tensor divisor =
      mean == MaskedMean::kOverMask
          ? weights.sum(1).clamp_min(1.0)
          : torch::full({weights.size(0)}, double(weights.size(1)), weights.options());
  const torch::Tensor per_example = (values.flatten(1) * weights).sum(1) / divisor;
  return per_example.mean();
}

namespace {

torch::Tensor apply_penalty(const torch::Tensor& error, Penalty penalty) {
  const torch::Tensor magnitude = error.abs();
  switch (penalty) {
    case Penalty::kAbsolute:
      return magnitude;
    // The square root's gradient is infinite at 0; the offset keeps it finite.
    case Penalty::kSquareRoot:
      return (magnitude + 1e-6).sqrt();
    case Penalty::kSmoothL1:  // beta 1, as torch's smooth_l1_loss
      return torch::where(magnitude < 1.0, 0.5 * magnitude * magnitude, magnitude - 0.5);
  }
  return magnitude;
}

// Sampling grid of x - D (x in pixels) for grid_sample with align_corners = true.
torch::Tensor shifted_grid(const torch::Tensor& disparity) {
  const int64_t height = disparity.size(2), width = disparity.size(3);
  const auto options = disparity.options();
  const torch::Tensor xs = torch::arange(width, options).view({1, 1, 1, width});
  const torch::Tensor ys = torch::arange(height, options).view({1, 1, height, 1});
  const torch::Tensor x = (xs - disparity).squeeze(1);
  const torch::Tensor y = ys.expand_as(disparity).squeeze(1);
  return torch::stack({2.0 * x / std::max<int64_t>(width - 1, 1) - 1.0,
                       2.0 * y / std::max<int64_t>(height - 1, 1) - 1.0},
                      -1);
}

torch::Tensor sample_at(const torch::Tensor& source, const torch::Tensor& grid) {
  return F::grid_sample(source, grid,
                        F::GridSampleFuncOptions()
                            .mode(torch::kBilinear)
                            .padding_mode(torch::kZeros)
                            .align_corners(true));
}

torch::Tensor in_view_of(const torch::Tensor& disparity) {
  const int64_t width = disparity.size(3);
  const torch::Tensor xs = torch::arange(width, disparity.options()).view({1, 1, 1, width});
  const torch::Tensor x = xs - disparity;
  return ((x >= 0) & (x <= static_cast<double>(width - 1))).to(disparity.scalar_type());
}

// Local means of a [B, C, H, W] tensor under the SSIM window, borders reflected.
torch::Tensor local_mean(const torch::Tensor& x, SsimWindow window) {
  if (window == SsimWindow::kBox3)
    return F::avg_pool2d(F::pad(x, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReflect)),
                         F::AvgPool2dFuncOptions(3).stride(1));
  constexpr int kSize = 11;
  constexpr double kSigma = 1.5;
  torch::Tensor g = torch::arange(kSize, x.options()) - (kSize - 1) / 2.0;
  g = torch::exp(-g * g / (2 * kSigma * kSigma));
  g = g / g.sum();
  const int64_t channels = x.size(1);
  const torch::Tensor kernel = torch::outer(g, g).expand({channels, 1, kSize, kSize}).contiguous();
  const torch::Tensor padded = F::pad(x, F::PadFuncOptions({5, 5, 5, 5}).mode(torch::kReflect));
  return F::conv2d(padded, kernel, F::Conv2dFuncOptions().groups(channels));
}

}  // namespace

Reconstruction reconstruct_left(const torch::Tensor& right, const torch::Tensor& left_disparity) {
  return {sample_at(right, shifted_grid(left_disparity)), in_view_of(left_disparity)};
}

torch::Tensor ssim(const torch::Tensor& a, const torch::Tensor& b, SsimWindow window) {
  constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;
  const torch::Tensor mu_a = local_mean(a, window), mu_b = local_mean(b, window);
  const torch::Tensor var_a = local_mean(a * a, window) - mu_a * mu_a;
  const torch::Tensor var_b = local_mean(b * b, window) - mu_b * mu_b;
  const torch::Tensor covariance = local_mean(a * b, window) - mu_a * mu_b;
  const torch::Tensor value = ((2 * mu_a * mu_b + kC1) * (2 * covariance + kC2)) /
                              ((mu_a * mu_a + mu_b * mu_b + kC1) * (var_a + var_b + kC2));
  return value.mean(1, /*keepdim=*/true);
}

torch::Tensor photometric_loss(const torch::Tensor& left, const torch::Tensor& right,
                               const torch::Tensor& left_disparity,
                               const PhotometricOptions& options, const torch::Tensor& mask) {
  const Reconstruction rebuilt = reconstruct_left(right, left_disparity);
  const torch::Tensor structure = ((1 - ssim(left, rebuilt.image, options.window)) / 2).clamp(0, 1);
  const torch::Tensor intensity =
      apply_penalty(left - rebuilt.image, options.penalty).mean(1, true);
  const torch::Tensor per_pixel = options.alpha * structure + (1 - options.alpha) * intensity;
  const torch::Tensor keep = mask.defined() ? rebuilt.in_view * mask : rebuilt.in_view;
  return masked_mean(per_pixel, keep);
}

torch::Tensor smoothness_loss(const torch::Tensor& disparity, const torch::Tensor& image,
                              double disparity_scale, bool by_weight_sum) {
  using torch::indexing::Slice;
  const torch::Tensor d = disparity * disparity_scale;
  const auto dx = [](const torch::Tensor& t) {
    return t.index({Slice(), Slice(), Slice(), Slice(1, torch::indexing::None)}) -
           t.index({Slice(), Slice(), Slice(), Slice(torch::indexing::None, -1)});
  };
  const auto dy = [](const torch::Tensor& t) {
    return t.index({Slice(), Slice(), Slice(1, torch::indexing::None), Slice()}) -
           t.index({Slice(), Slice(), Slice(torch::indexing::None, -1), Slice()});
  };
  const torch::Tensor weight_x = torch::exp(-dx(image).abs().mean(1, true));
  const torch::Tensor weight_y = torch::exp(-dy(image).abs().mean(1, true));
  if (by_weight_sum)
    return ((dx(d).abs() * weight_x).sum() + (dy(d).abs() * weight_y).sum()) /
           (weight_x.sum() + weight_y.sum() + 1e-3);
  return (dx(d).abs() * weight_x).mean() + (dy(d).abs() * weight_y).mean();
}

torch::Tensor feature_consistency_loss(const torch::Tensor& adverse, const torch::Tensor& clear,
                                       FeatureDistance distance) {
  if (distance == FeatureDistance::kSmoothL1) return F::smooth_l1_loss(adverse, clear);
  return (1 - F::cosine_similarity(adverse, clear, F::CosineSimilarityFuncOptions().dim(1))).mean();
}

torch::Tensor sequence_loss(const std::vector<torch::Tensor>& predictions,
                            const torch::Tensor& target, const torch::Tensor& mask, double gamma,
                            Penalty penalty, MaskedMean mean) {
  TORCH_CHECK(!predictions.empty(), "a sequence loss needs at least one prediction");
  const std::size_t count = predictions.size();
  torch::Tensor total = torch::zeros({}, target.options());
  for (std::size_t i = 0; i < count; ++i) {
    const double weight = std::pow(gamma, static_cast<double>(count - 1 - i));
    total =
        total + weight * masked_mean(apply_penalty(predictions[i] - target, penalty), mask, mean);
  }
  return total;
}

torch::Tensor left_right_consistency(const torch::Tensor& left_disparity,
                                     const torch::Tensor& right_disparity, double tau) {
  const torch::Tensor grid = shifted_grid(left_disparity);
  const torch::Tensor right_at_match = sample_at(right_disparity, grid);
  const torch::Tensor agrees = ((left_disparity - right_at_match).abs() <= tau);
  return agrees.to(left_disparity.scalar_type()) * in_view_of(left_disparity);
}

torch::Tensor flip_horizontally(const torch::Tensor& tensor) { return tensor.flip({3}); }

}  // namespace rose::train
