#pragma once

// Light-linear image arithmetic shared by the physics translators: sRGB decoding and encoding,
// per-pixel ray distances, atmospheric light, and Koschmieder's scattering law.

#include <opencv2/core.hpp>

#include "rose/data/calibration.h"
#include "rose/translate/scene_geometry.h"

namespace rose::translate {

// 8-bit sRGB -> CV_32FC3 linear light in [0, 1] (a lookup table) and back (rounded, clamped).
cv::Mat3f srgb_to_linear(const cv::Mat& srgb8);
cv::Mat linear_to_srgb(const cv::Mat3f& linear);

// Distance (m) from the camera centre to the surface seen at each pixel, along the ray:
// l = Z sqrt(fx^2 + (u - cx)^2 + (v - cy)^2) / fx, with Z from the view's own disparity;
// +inf where the disparity is 0 (sky).
cv::Mat1f ray_distance(const cv::Mat1f& disparity, const CameraView& view,
                       const data::Calibration& calibration);

// The atmospheric light by the dark-channel prior: the darkest channel, a 15-px minimum filter,
// the 0.1% brightest pixels of that, and of those the one of median brightness gives the colour
// (returned in linear light). Works on the 8-bit sRGB image: sRGB is monotonic in linear light,
// so the ranking is the same, and 8-bit erosion and a histogram are much faster.
cv::Vec3f estimate_atmospheric_light(const cv::Mat& srgb8);

// He et al.'s guided filter with a single-channel guide (both CV_32FC1): q = mean(a) I + mean(b)
// with a = cov(I, p) / (var(I) + eps), b = mean(p) - a mean(I) over (2r+1)^2 windows, in its
// fast form (coefficients on a subsampled grid, step r/4 up to 8, then upsampled). OpenCV
// ximgproc's guidedFilter gives the exact form but took ~45 ms per 1242x375 map here.
cv::Mat1f guided_filter(const cv::Mat1f& guide, const cv::Mat1f& source, int radius, double eps);

// I = R t + L (1 - t), in place, with t a CV_32FC1 transmission map.
void apply_scattering(cv::Mat3f& linear, const cv::Mat1f& transmission, const cv::Vec3f& light);

// Bloom: light above the sensor's full scale (1) spreads by the lens's own scatter, a Gaussian of
// `sigma_px`: light += strength * GaussianBlur(max(light - 1, 0)). The blur runs only on the part
// of the frame within its kernel's reach of such light, with the values a blur of the whole frame
// gives.
void add_bloom(cv::Mat3f& light, double sigma_px, double strength);

}  // namespace rose::translate
