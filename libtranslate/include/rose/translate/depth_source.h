#pragma once

// Where the physics translators take their depth from. Fog thickness, rain streaks, lamps and
// headlights all need the scene's depth; taken from the ground truth, the adverse images encode
// the labels (a network trained on them without labels can read depth off the fog), and a dataset
// without ground truth gets no physics weather at all. An estimate instead is a disparity map of
// the clear pair by a stereo predictor (any rose-bench spec: sgbm, raft-stereo:FILE, ...),
// computed once per sample and cached beside the renditions (synthesis_pipeline.h).

#include <functional>
#include <opencv2/core.hpp>
#include <string>

#include "rose/data/stereo_sample.h"

namespace rose::translate {

struct DepthSource {
  // "gt", or the predictor spec as given: what each rendition records as its depth source.
  std::string name = "gt";
  // What changes the estimate (the predictor's id and version): part of each rendition's recipe,
  // so that another predictor or another version redoes the renditions.
  std::string version;
  // The left view's disparity of a clear pair (its left image at `left_path`, relative to the
  // dataset root), NaN where unknown; empty for "gt". Called from several threads at once.
  std::function<cv::Mat1f(const data::StereoFrame& clear, const std::string& left_path)> estimate;

  bool ground_truth() const { return !estimate; }
};

}  // namespace rose::translate
