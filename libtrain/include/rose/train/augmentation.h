#pragma once

// The augmentations of RoSe's training steps (paper §IV-C, after HSMNet's asymmetric
// augmentation and RAFT-Stereo's augmentor). Images are cv::Mat CV_32FC3, RGB in [0, 1]; every
// draw comes from the generator passed in, which the data set seeds per sample, so what a sample
// looks like does not depend on threads, ranks or batch layout.

#include <opencv2/core.hpp>
#include <random>
#include <string>

namespace rose::train {

struct Range {
  double low = 1.0, high = 1.0;
  double draw(std::mt19937_64& generator) const;
};

// Photometric jitter, drawn independently for each view ("asymmetric").
struct ColorJitter {
  bool enabled = true;
  Range brightness{0.5, 2.0};  // factor
  Range contrast{0.8, 1.2};    // factor about the mean grey
  Range saturation{0.8, 1.2};  // factor about each pixel's grey
  Range hue{-0.1, 0.1};        // fraction of a full turn
  Range gamma{0.7, 1.5};       // exponent
  double operation_probability =
      1.0;  // each operation applies with this probability (released 0.5)
};

// Which copy of a training example the colour jitter changes.
enum class JitterTarget { kAdverse, kClear, kBoth };
JitterTarget jitter_target_from_name(const std::string& name);  // "adverse", "clear", "both"
std::string jitter_target_name(JitterTarget target);

struct AugmentationOptions {
  ColorJitter color;
  JitterTarget color_target = JitterTarget::kAdverse;
  double vertical_flip_probability = 0.0;  // the same flip for every image of the example
  // Grid masking of the left image: a cell_size grid, each cell blanked with this probability.
  double grid_mask_probability = 0.0;  // per example
  int grid_cell_size = 16;
  double grid_cell_fraction = 0.1;
  // One box of the right image filled with its mean colour (side 50..99 px).
  double occlusion_probability = 0.0;
  int occlusion_min_side = 50;
  int occlusion_max_side = 100;  // exclusive
};

// Applies the colour jitter of one draw to `image` in place (brightness, contrast, saturation,
// hue, gamma, then clamped to [0, 1]).
void jitter_colors(cv::Mat& image, const ColorJitter& jitter, std::mt19937_64& generator);
// Sets a random `fraction` of the cells of a `cell_size` grid to zero.
void mask_grid_cells(cv::Mat& image, int cell_size, double fraction, std::mt19937_64& generator);
// Fills one box of random size and position with the image's mean colour.
void occlude_box(cv::Mat& image, int min_side, int max_side, std::mt19937_64& generator);

}  // namespace rose::train
