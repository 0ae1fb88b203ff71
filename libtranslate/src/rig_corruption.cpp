#include "rig_corruption.h"

#include "rose/translate/photometry.h"

namespace rose::translate {

TranslatedPair with_changed_right_view(const StereoScene& scene,
                                       const std::function<void(cv::Mat3f& light)>& change,
                                       bool camera_only) {
  cv::Mat3f right = srgb_to_linear(scene.right);
  TranslatedPair pair;
  if (camera_only) {
    pair.scene_left = srgb_to_linear(scene.left);
    pair.scene_right = right.clone();
  }
  change(right);
  pair.left = scene.left.clone();
  pair.right = linear_to_srgb(right);
  return pair;
}

}  // namespace rose::translate
