#pragma once

#include "rose/translate/translator.h"

namespace rose::translate {

// The clear pair, unchanged: the codec floor of the pipeline in benchmarks, and a test aid.
class IdentityTranslator : public Translator {
 public:
  std::string id() const override { return "identity"; }
  std::string version() const override { return "1"; }
  bool needs_depth() const override { return false; }
  TranslatedPair translate(const StereoScene& scene, const WeatherSpec&,
                           std::uint64_t) const override {
    TranslatedPair pair;
    pair.left = scene.left;
    pair.right = scene.right;
    return pair;
  }
};

}  // namespace rose::translate
