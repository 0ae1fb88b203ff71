#include <pybind11/stl.h>

#include "bindings.h"
#include "frames.h"
#include "numpy_arrays.h"
#include "rose/core/error.h"
#include "rose/data/dataset_registry.h"

namespace rose::python {

namespace py = pybind11;

namespace {

catalog::TruthMaps truth_maps_named(const std::string& maps) {
  if (maps == "all") return catalog::TruthMaps::kAll;
  if (maps == "disparity") return catalog::TruthMaps::kDisparity;
  if (maps == "none") return catalog::TruthMaps::kNone;
  throw core::UsageError("maps=\"" + maps +
                         "\": the maps a load reads are \"all\", \"disparity\" or "
                         "\"none\"");
}

}  // namespace

const char* const kMapsHelp =
    "maps: which ground-truth maps to read: \"all\" the sample has (default), \"disparity\" (each "
    "view's that it has; no noc map, noc mask or object map: one decode instead of three for "
    "KITTI 2015) or \"none\"";

py::arg_v images_argument() { return py::arg("images") = true; }
py::arg_v maps_argument() { return py::arg("maps") = "all"; }

Frame load_frame(const catalog::CatalogSample& row,
                 const std::optional<catalog::RenditionRecord>& rendition, bool images,
                 const std::string& maps) {
  const catalog::TruthMaps truth_maps = truth_maps_named(maps);
  if (rendition && rendition->status != catalog::RenditionStatus::kDone)
    throw core::UsageError("rendition " + std::to_string(rendition->id) + " (" + rendition->folder +
                           ") is " + catalog::rendition_status_name(rendition->status) +
                           ": it has no images");
  Frame frame;
  frame.sample_id = row.sample.id;
  frame.rendition_id = rendition ? rendition->id : 0;
  frame.label = rendition ? rendition->split_label : row.sample.weather;
  eval::BenchmarkInput input;
  input.sample = &row;
  input.rendition = rendition;
  input.label = frame.label;
  py::gil_scoped_release unlocked;
  const auto adapter = data::make_dataset_adapter(row.sample.dataset);
  frame.pair = eval::load_benchmark_pair(input, *adapter, images, truth_maps);
  return frame;
}

py::dict calibration_dict(const data::Calibration& calibration) {
  py::dict dict;
  dict["fx"] = calibration.fx;
  dict["fy"] = calibration.fy;
  dict["cx"] = calibration.cx;
  dict["cy"] = calibration.cy;
  dict["baseline_m"] = calibration.baseline_m;
  dict["doffs"] = calibration.doffs;
  return dict;
}

void bind_frames(py::module_& module) {
  py::class_<Frame>(module, "Frame",
                    "A stereo pair's pixels: left and right RGB uint8 H x W x 3 (None when loaded "
                    "without images), disparity float32 H x W with NaN where unknown (None "
                    "without ground truth), and what the dataset has besides")
      .def_property_readonly(
          "left", [](const Frame& frame) { return array_of(frame.pair.prediction_input.left); })
      .def_property_readonly(
          "right", [](const Frame& frame) { return array_of(frame.pair.prediction_input.right); })
      .def_property_readonly(
          "disparity", [](const Frame& frame) { return array_of(frame.pair.truth.disparity); },
          "Every pixel with ground truth (KITTI's occ), NaN elsewhere")
      .def_property_readonly(
          "disparity_noc",
          [](const Frame& frame) { return array_of(frame.pair.truth.disparity_noc); },
          "Non-occluded ground truth, where the dataset has a map of it (KITTI's noc)")
      .def_property_readonly(
          "noc_mask", [](const Frame& frame) { return array_of(frame.pair.truth.noc_mask); },
          "255 where not occluded, where the dataset has such a mask (Middlebury)")
      .def_property_readonly(
          "object_map", [](const Frame& frame) { return array_of(frame.pair.truth.object_map); },
          "> 0 on foreground objects (KITTI 2015)")
      .def_property_readonly("calibration",
                             [](const Frame& frame) {
                               return calibration_dict(frame.pair.prediction_input.calibration);
                             })
      .def_property_readonly(
          "width", [](const Frame& frame) { return frame.pair.prediction_input.size.width; })
      .def_property_readonly(
          "height", [](const Frame& frame) { return frame.pair.prediction_input.size.height; })
      .def_property_readonly(
          "image_path", [](const Frame& frame) { return frame.pair.prediction_input.image_path; },
          "The left image, relative to its root")
      .def_readonly("label", &Frame::label, "The split label it is scored under")
      .def_readonly("sample_id", &Frame::sample_id)
      .def_readonly("rendition_id", &Frame::rendition_id, "0: the sample's own images")
      .def("__repr__", [](const Frame& frame) {
        return "<Frame " + frame.label + " " + frame.pair.prediction_input.image_path + " " +
               std::to_string(frame.pair.prediction_input.size.width) + "x" +
               std::to_string(frame.pair.prediction_input.size.height) + ">";
      });
}

}  // namespace rose::python
