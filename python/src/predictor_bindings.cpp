#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>

#include "bindings.h"
#include "frames.h"
#include "json_objects.h"
#include "numpy_arrays.h"
#include "predictors.h"
#include "rose/catalog/indexed_sample.h"
#include "rose/core/error.h"
#include "rose/data/training_exposure.h"
#include "rose/eval/predictor_registry.h"

namespace rose::python {

namespace py = pybind11;

eval::Prediction SpecPredictor::predict(const eval::PredictionInput& input) {
  py::gil_scoped_release unlocked;
  std::unique_lock<std::mutex> lock(busy, std::defer_lock);
  if (!predictor->thread_safe()) lock.lock();
  return predictor->predict(input);
}

namespace {

// An RGB uint8 H x W x 3 array as a matrix on its pixels; `holder` keeps them.
cv::Mat rgb_view(const py::handle& given, const std::string& what,
                 py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& holder) {
  if (py::isinstance<py::array>(given)) {
    const py::dtype type = py::reinterpret_borrow<py::array>(given).dtype();
    if (!type.equal(py::dtype::of<std::uint8_t>()))
      throw core::UsageError(what + ": an RGB image is uint8, not " +
                             type.attr("name").cast<std::string>() + " (scale it to 0-255 first)");
  }
  holder = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(given);
  if (!holder) throw core::UsageError(what + ": not an array (give a numpy array H x W x 3)");
  const py::buffer_info info = holder.request();
  if (info.ndim != 3 || info.shape[2] != 3)
    throw core::UsageError(what + ": an RGB image is H x W x 3 uint8");
  return cv::Mat(static_cast<int>(info.shape[0]), static_cast<int>(info.shape[1]), CV_8UC3,
                 info.ptr);
}

data::Calibration calibration_of(const py::object& given) {
  data::Calibration calibration;
  if (given.is_none()) return calibration;
  const nlohmann::json values = json_of(given, "calibration");
  if (!values.is_object()) throw core::UsageError("calibration: a dict of fx, fy, cx, cy, ...");
  const std::map<std::string, double*> fields = {{"fx", &calibration.fx},
                                                 {"fy", &calibration.fy},
                                                 {"cx", &calibration.cx},
                                                 {"cy", &calibration.cy},
                                                 {"baseline_m", &calibration.baseline_m},
                                                 {"doffs", &calibration.doffs}};
  for (const auto& [key, value] : values.items()) {
    const auto field = fields.find(key);
    if (field == fields.end() || !value.is_number())
      throw core::UsageError("calibration: " + key +
                             " is not one of fx, fy, cx, cy, baseline_m, "
                             "doffs with a number");
    *field->second = value.get<double>();
  }
  return calibration;
}

}  // namespace

void bind_predictors(py::module_& module) {
  py::class_<SpecPredictor>(module, "Predictor",
                            "A predictor as rose-bench makes it from a spec: sgbm, dir:PATH, "
                            "torchscript:FILE.pt, raft-stereo:FILE or rose:FILE")
      .def(py::init([](const std::string& spec, const std::string& device,
                       std::optional<double> max_disp, double timeout,
                       const py::kwargs& parameters) {
             eval::PredictorOptions options;
             options.device = device;
             options.max_disparity = max_disp;
             options.forward_limit_s = timeout;
             const nlohmann::json given = json_of(parameters, "parameters");
             for (const auto& [key, value] : given.items())
               options.parameters[key] =
                   value.is_string() ? value.get<std::string>() : value.dump();
             auto made = std::make_unique<SpecPredictor>();
             made->spec = spec;
             made->predictor = eval::make_predictor(spec, options);
             return made;
           }),
           py::arg("spec"), py::arg("device") = "auto", py::arg("max_disp") = std::nullopt,
           py::arg("timeout") = 600.0,
           "Keyword arguments beyond these are the predictor's parameters (rose-bench's --param: "
           "iters=12, threads=1, ...; docs/benchmark.md)")
      .def_readonly("spec", &SpecPredictor::spec)
      .def_property_readonly("id", [](const SpecPredictor& made) { return made.predictor->id(); })
      .def_property_readonly("version",
                             [](const SpecPredictor& made) { return made.predictor->version(); })
      .def_property_readonly(
          "weights_hash", [](const SpecPredictor& made) { return made.predictor->weights_hash(); },
          "The hash of the weights it runs, as a benchmark records it ('' without weights)")
      .def_property_readonly(
          "compute_device",
          [](const SpecPredictor& made) { return made.predictor->compute_device(); })
      .def(
          "predict",
          [](SpecPredictor& made, const py::handle& left, const py::handle& right,
             const py::object& calibration) {
            py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast> left_pixels,
                right_pixels;
            eval::PredictionInput input;
            input.left = rgb_view(left, "left", left_pixels);
            input.right = rgb_view(right, "right", right_pixels);
            if (input.left.size() != input.right.size())
              throw core::UsageError("left and right differ in size");
            input.size = input.left.size();
            input.calibration = calibration_of(calibration);
            return array_of(made.predict(input).disparity);
          },
          py::arg("left"), py::arg("right"), py::arg("calibration") = py::none(),
          "The disparity map (float32 H x W, NaN where none) of an RGB uint8 pair")
      .def(
          "predict",
          [](SpecPredictor& made, const Frame& frame) {
            if (made.predictor->needs_images() && frame.pair.prediction_input.left.empty())
              throw core::UsageError("the frame was loaded without images (load(images=True))");
            return array_of(made.predict(frame.pair.prediction_input).disparity);
          },
          py::arg("frame"), "The disparity map of a loaded frame, its calibration and path given")
      .def(
          "saw",
          [](const SpecPredictor& made, const catalog::CatalogSample& row) {
            const data::TrainingExposure& exposure = made.predictor->training_exposure();
            if (exposure.empty()) return false;
            return data::saw_frame(exposure, catalog::frame_identity(row), row.root, row.sample);
          },
          py::arg("sample"),
          "Whether its weights were trained on the sample's frame (as a clear pair or a "
          "rendition): what rose-bench refuses to score unless asked")
      .def_property_readonly(
          "trained_by",
          [](const SpecPredictor& made) { return made.predictor->training_exposure().runs; },
          "The training runs its weights record (\"NAME (STEP, N samples)\")")
      .def("__repr__", [](const SpecPredictor& made) {
        return "<Predictor " + made.predictor->id() + " " + made.predictor->version() + ">";
      });
}

}  // namespace rose::python
