#pragma once

#include "rose/translate/translator.h"

namespace rose::translate {

// Koschmieder's law, I = R t + L (1 - t) with t = exp(-beta l): l is the distance along each
// view's own rays, beta = 2.996 / visibility, L the atmospheric light of the left clear image
// (shared by the pair). Optional heterogeneity modulates beta with smooth noise defined in 3-D
// (evaluated at the surface point, so both views see the same fog). The transmission is refined
// with a guided filter on the clear image, so it follows image edges rather than the GT's
// (guided_radius 0: not refined). Then the camera model (camera_model.h).
//
// Parameters: visibility_m, heterogeneity (0 = uniform), heterogeneity_scale_m, guided_radius,
// guided_eps, and the camera's camera_*.
class FogTranslator : public Translator {
 public:
  std::string id() const override { return "fog"; }
  std::string version() const override { return "2"; }
  bool needs_depth() const override { return true; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                           std::uint64_t seed) const override;
};

}  // namespace rose::translate
