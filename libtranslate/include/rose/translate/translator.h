#pragma once

// A Translator turns a clear stereo pair into an adverse-weather pair of the same scene. Physics
// translators are stereo-consistent by construction: global parameters are shared by the pair,
// geometry (fog density, rain drops, lamps, the wet road's reflections) is placed in 3-D and
// projected into both cameras, and only what one camera does on its own (drops on its lens, its
// exposure and noise: camera_model.h) is drawn independently per camera.

#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "rose/data/calibration.h"
#include "rose/translate/weather_spec.h"

namespace rose::translate {

// The clear pair with the dense geometry of both views.
struct StereoScene {
  cv::Mat left;                 // CV_8UC3, RGB
  cv::Mat right;                // CV_8UC3, RGB
  cv::Mat1f left_disparity;     // dense: finite everywhere, 0 = infinitely far (sky); empty if the
  cv::Mat1f right_disparity;    // sample has no ground truth
  cv::Mat1f left_ground_truth;  // the sample's own left GT before densifying (NaN = unknown)
  data::Calibration calibration;
  // The right view `seconds` after the pair's instant, for a dataset that can render any instant
  // (the built-in sample: data::render_street_scene_right_view); empty for every other one.
  std::function<cv::Mat(double seconds)> right_view_later;

  bool has_depth() const { return !left_disparity.empty(); }
};

// Of each pixel of a view, the off-surface content that makes up most of it: a drop or flake, the
// mirrored point a wet road reflects, a lamp's halo. A translator that draws its content once in
// 3-D for both views gives the same content the same amount at its match in the other view.
struct OffSurfaceContent {
  // The content's disparity: its match is at x - d in the right view (seen from the left) or at
  // x + d in the left one (seen from the right). NaN where the pixel shows none.
  cv::Mat1f disparity;
  // How much of the pixel it makes up, in a measure that does not depend on what lies behind it
  // (a drop's or flake's own coverage, a reflection's blend weight, a halo's light); 0: none.
  cv::Mat1f amount;

  bool empty() const { return disparity.empty(); }
};

struct TranslatedPair {
  cv::Mat left;  // CV_8UC3, RGB, the size of the input
  cv::Mat right;
  // The scene-attached part, before the effects each camera has on its own (drops on the lens,
  // glare, sensor noise, exposure): what stereo consistency is judged on, as CV_32FC3 linear light
  // (camera_model.h's units) so that dim light keeps its structure. Empty when the translator
  // does not separate the two (then the whole pair is judged).
  cv::Mat scene_left;
  cv::Mat scene_right;
  // Pixels (255) of each view whose scene-attached content is not at the surface's depth: a wet
  // road's reflections (they have the mirrored point's disparity), a lamp's halo (the lamp's),
  // the streaks of falling drops and flakes (their own): the consistency score,
  // judged under the surface's GT, leaves them out (their own tests check their disparity).
  // Empty: none.
  cv::Mat1b left_off_surface, right_off_surface;
  // What each off-surface pixel shows instead of the surface (OffSurfaceContent), for the view
  // score (stereo_consistency.h), which looks for it in the other view. Empty: not known.
  OffSurfaceContent left_content, right_content;
};

class Translator {
 public:
  virtual ~Translator() = default;

  // Stable identifier and version, recorded with every output ("fog", "1").
  virtual std::string id() const = 0;
  virtual std::string version() const = 0;
  // Whether translate() needs scene.left_disparity / right_disparity.
  virtual bool needs_depth() const = 0;
  // Whether translate() needs scene.right_view_later (a right camera triggered late).
  virtual bool needs_later_instant() const { return false; }
  // False for a rig corruption that moves the right view off the labels on purpose (a drifted
  // rectification, a late trigger): its pair is inconsistent by design, so it gets no consistency
  // score, which would measure the corruption itself rather than the synthesis.
  virtual bool keeps_stereo_geometry() const { return true; }

  // Deterministic for (scene, weather, seed). Throws on failure; the pipeline records the item as
  // failed and goes on.
  virtual TranslatedPair translate(const StereoScene& scene, const WeatherSpec& weather,
                                   std::uint64_t seed) const = 0;

  // Several pairs at once (rose-synth run --batch), for translators that gain from batching (a
  // network's forward); the default translates them one by one. seeds[i] goes with scenes[i].
  virtual std::vector<TranslatedPair> translate_batch(
      const std::vector<const StereoScene*>& scenes, const WeatherSpec& weather,
      const std::vector<std::uint64_t>& seeds) const;
};

// The physics translator for a weather: "fog", "rain", "night", "snow", "identity", or a
// stereo-rig corruption (docs/rig.md): "rig-vshift", "rig-rotation", "rig-exposure",
// "rig-white-balance", "rig-defocus", "rig-delay". Throws rose::core::UsageError for an unknown
// weather.
std::unique_ptr<Translator> make_physics_translator(const std::string& weather);
std::vector<std::string> physics_weathers();

}  // namespace rose::translate
