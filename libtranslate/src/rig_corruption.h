#pragma once

// What the stereo-rig corruptions (docs/rig.md) share: only the right camera is wrong. The left
// view stays as it is, and with it the labels (the left view's disparity): the benchmark asks how
// a network copes with a rig that drifted, a mismatched camera or a late trigger, against the
// geometry the rig was calibrated for.

#include <functional>
#include <opencv2/core.hpp>

#include "rose/translate/translator.h"

namespace rose::translate {

// The clear pair with its right view changed by `change`, which works on linear light (the units
// of photometry.h: sRGB decoded) in place; the result is encoded to sRGB 8 bit again, clipping
// at white as a sensor saturates. `camera_only`: the change is the right camera's own (exposure,
// white balance, focus) and leaves the scene where the labels put it, so the scene-attached part
// (TranslatedPair::scene_left / scene_right) is the clear pair's light.
TranslatedPair with_changed_right_view(const StereoScene& scene,
                                       const std::function<void(cv::Mat3f& light)>& change,
                                       bool camera_only);

}  // namespace rose::translate
