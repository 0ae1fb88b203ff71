#pragma once

// The choices the losses offer (losses.h), without LibTorch: recipes name them.

#include <string>

namespace rose::train {

// How a per-pixel error becomes a loss: the paper's |e|, the released code's sqrt(|e|) (its
// photometric term) or smooth L1 (its consistency and distillation terms).
enum class Penalty { kAbsolute, kSquareRoot, kSmoothL1 };
// SSIM windows: the 3x3 box of self-supervised depth methods (the paper does not say), or the
// 11x11 Gaussian (sigma 1.5) of Wang et al. 2004 that the released code uses.
enum class SsimWindow { kBox3, kGaussian11 };
// Feature consistency: the paper's 1 - cosine, or the released code's smooth L1.
enum class FeatureDistance { kCosine, kSmoothL1 };
// What a masked sequence term (L_dc, L_kd) divides by: the pixels the mask keeps (the released
// code's mean of the masked values), or every pixel (the paper's 1/N over all N pixels, so that
// the term weighs less as the mask keeps less).
enum class MaskedMean { kOverMask, kOverAllPixels };

Penalty penalty_from_name(const std::string& name);                   // "l1", "sqrt", "smooth_l1"
SsimWindow ssim_window_from_name(const std::string& name);            // "box3", "gaussian11"
FeatureDistance feature_distance_from_name(const std::string& name);  // "cosine", "smooth_l1"
MaskedMean masked_mean_from_name(const std::string& name);            // "mask", "all"
std::string penalty_name(Penalty penalty);
std::string ssim_window_name(SsimWindow window);
std::string feature_distance_name(FeatureDistance distance);
std::string masked_mean_name(MaskedMean mean);

struct PhotometricOptions {
  double alpha = 0.85;  // weight of the SSIM term
  SsimWindow window = SsimWindow::kBox3;
  Penalty penalty = Penalty::kAbsolute;
};

}  // namespace rose::train
