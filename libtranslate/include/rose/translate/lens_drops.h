#pragma once

// Rain drops on the lens or the windscreen in front of one camera: each drop is a small lens that
// shows a flipped, magnified image of the scene around it, out of focus (the camera focuses far
// beyond the glass), darker at its rim where light is refracted away. Drops are independent per
// view: two cameras never carry the same drops, which is what makes them break stereo matching.
// Counts are per view at KITTI's size (1242x375) and scale with the image's area; radii are
// log-normal around radius_fraction of the image height.

#include <cstdint>
#include <opencv2/core.hpp>

namespace rose::translate {

struct LensDrops {
  double count = 0.0;
  double radius_fraction = 0.03;
  double radius_spread = 0.5;  // sigma of ln(radius)
  double magnification = 3.0;  // a drop shows the scene within this many radii of it
  double blur_px = 3.0;        // the drops are out of focus by this much (Gaussian sigma)
};

// Adds the drops to one view's light (linear RGB), in place.
void add_lens_drops(cv::Mat3f& light, const LensDrops& drops, std::uint64_t seed);

}  // namespace rose::translate
