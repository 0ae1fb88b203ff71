#pragma once

// rig-delay: left and right cameras triggered out of sync. The right view is taken delay_ms
// milliseconds after the left one while the car drives on, so it sees the scene from further down
// the road; the left view and its labels are those of the left instant (rig_corruption.h). The
// later view is rendered, never faked from the clear pair: only a dataset that can render any
// instant has one (StereoScene::right_view_later: the built-in sample), and the pipeline refuses
// any other before a run starts. Inconsistent with the labels by design.

#include "rose/translate/translator.h"

namespace rose::translate {

class DelayTranslator : public Translator {
 public:
  std::string id() const override { return "rig-delay"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  bool needs_later_instant() const override { return true; }
  bool keeps_stereo_geometry() const override { return false; }
  // Throws UsageError when the scene has no later instant to render.
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
