#include <pybind11/stl.h>

#include "bindings.h"
#include "frames.h"
#include "json_objects.h"
#include "numpy_arrays.h"
#include "rose/core/error.h"
#include "rose/eval/disparity_scoring.h"
#include "rose/eval/pair_metrics.h"
#include "scores.h"

namespace rose::python {

namespace py = pybind11;

namespace {

eval::Scope scope_named(const std::string& name) {
  for (const eval::Scope scope : {eval::Scope::kFilled, eval::Scope::kEst})
    if (name == catalog::scope_name(scope)) return scope;
  throw core::UsageError("scope '" + name + "': filled or est");
}

eval::Region region_named(const std::string& name) {
  if (const std::optional<eval::Region> region = catalog::region_from_name(name)) return *region;
  throw core::UsageError("region '" + name + "': all, noc, occ, fg, bg, noc-fg or noc-bg");
}

Score score_against(const eval::GroundTruth& truth, const py::handle& prediction,
                    std::optional<double> max_disparity, bool interpolate) {
  if (truth.disparity.empty())
    throw core::UsageError("the pair has no ground truth to score against");
  if (max_disparity && !(*max_disparity > 0)) throw core::UsageError("max_disp: must be positive");
  const DisparityView view = disparity_view(prediction, "prediction");
  Score result;
  result.scoring.max_disparity = max_disparity;
  result.scoring.interpolate = interpolate;
  try {
    py::gil_scoped_release unlocked;
    result.score = eval::score_disparity(truth, view.map, result.scoring);
  } catch (const std::invalid_argument& error) {
    throw core::UsageError(std::string("prediction: ") + error.what());
  }
  return result;
}

}  // namespace

void bind_metrics(py::module_& module) {
  py::class_<Score>(module, "Score",
                    "A prediction's error counts per scope and region, as the catalog stores "
                    "them, and the metrics made from them")
      .def(
          "metrics",
          [](const Score& score, const std::string& scope, const std::string& region) {
            return python_of(
                eval::region_metrics_json(score.score, scope_named(scope), region_named(region)));
          },
          py::arg("scope") = "filled", py::arg("region") = "all",
          "EPE, Bad 0.5-5 (%), D1 (%), valid pixels and density of one scope (filled: holes "
          "filled by the devkit's interpolation; est: predicted pixels only) and region; None "
          "where the ground truth cannot define the region")
      .def(
          "counts",
          [](const Score& score, const std::string& scope,
             const std::string& region) -> py::object {
            const std::optional<eval::ErrorCounts>& counts =
                score.score.at(scope_named(scope), region_named(region));
            if (!counts) return py::none();
            py::dict over;
            for (std::size_t i = 0; i < catalog::kErrorThresholds.size(); ++i)
              over[py::float_(catalog::kErrorThresholds[i])] = counts->over[i];
            py::dict dict;
            dict["valid"] = counts->valid;
            dict["abs_error_sum"] = counts->abs_error_sum;
            dict["over"] = over;
            dict["d1"] = counts->d1;
            return std::move(dict);
          },
          py::arg("scope") = "filled", py::arg("region") = "all",
          "The raw counts: valid pixels, the sum of absolute errors, pixels over each threshold, "
          "D1 outliers")
      .def(
          "as_dict",
          [](const Score& score) {
            return python_of(eval::pair_metrics_json(score.score, score.scoring));
          },
          "As rose-bench metrics --json prints it")
      .def_property_readonly("ground_truth_pixels",
                             [](const Score& score) { return score.score.ground_truth_pixels; })
      .def_property_readonly("predicted_pixels",
                             [](const Score& score) { return score.score.predicted_pixels; });

  module.def(
      "score",
      [](const py::handle& prediction, const Frame& frame, std::optional<double> max_disp,
         bool interpolate) {
        return score_against(frame.pair.truth, prediction, max_disp, interpolate);
      },
      py::arg("prediction"), py::arg("frame"), py::arg("max_disp") = std::nullopt,
      py::arg("interpolate") = true,
      "Scores a predicted disparity map (H x W, NaN where there is no prediction) "
      "against a frame's ground truth, as rose-bench does: the KITTI devkit's metrics over every "
      "region the frame's maps define");
  module.def(
      "score",
      [](const py::handle& prediction, const py::handle& ground_truth,
         std::optional<double> max_disp, bool interpolate) {
        eval::GroundTruth truth;
        truth.disparity = disparity_view(ground_truth, "ground_truth").map.clone();
        return score_against(truth, prediction, max_disp, interpolate);
      },
      py::arg("prediction"), py::arg("ground_truth"), py::arg("max_disp") = std::nullopt,
      py::arg("interpolate") = true,
      "Scores a predicted disparity map against a ground-truth map (NaN where unknown)");
}

}  // namespace rose::python
