#include <pybind11/stl.h>

#include <optional>

#include "bindings.h"
#include "json_objects.h"
#include "rose/catalog/training_log.h"
#include "rose/data/stereo_sample.h"

namespace rose::python {

namespace py = pybind11;

void bind_training(py::module_& module) {
  using catalog::TrainingRunRecord;
  py::class_<TrainingRunRecord>(module, "TrainingRun", "A rose-train run the catalog logged")
      .def_readonly("id", &TrainingRunRecord::id)
      .def_readonly("name", &TrainingRunRecord::name, "The recipe's name")
      .def_readonly("step_kind", &TrainingRunRecord::step_kind,
                    "pretrain, photometric, self or distill")
      .def_readonly("out_dir", &TrainingRunRecord::out_dir)
      .def_property_readonly(
          "recipe", [](const TrainingRunRecord& run) { return python_of(run.recipe); },
          "The resolved recipe it ran")
      .def("__repr__", [](const TrainingRunRecord& run) {
        return "<TrainingRun " + std::to_string(run.id) + " " + run.name + " (" + run.step_kind +
               ")>";
      });

  py::class_<catalog::Catalog> catalog_class(module.attr("Catalog"));
  catalog_class.def(
      "training_runs",
      [](catalog::Catalog& catalog) { return catalog::TrainingLog(catalog).runs(); },
      "The training runs logged, in id order");
  catalog_class.def(
      "training_steps",
      [](catalog::Catalog& catalog, std::int64_t run) {
        py::list steps;
        for (const catalog::LoggedStep& logged : catalog::TrainingLog(catalog).steps(run)) {
          py::dict step;
          step["step"] = logged.step;
          step["loss"] = logged.loss;
          step["lr"] = logged.lr;
          step["samples_per_s"] = logged.samples_per_s;
          step["skipped"] = logged.skipped;
          step["terms"] = logged.terms;
          steps.append(step);
        }
        return steps;
      },
      py::arg("run"), "Its logged steps: step, loss, lr, samples_per_s, skipped, the loss terms");
  catalog_class.def(
      "training_validations",
      [](catalog::Catalog& catalog, std::int64_t run) {
        py::dict validations;
        for (const auto& [step, scores] : catalog::TrainingLog(catalog).validations(run)) {
          py::dict by_label;
          for (const catalog::ValidationScore& score : scores) {
            py::dict entry;
            entry["pairs"] = score.pairs;
            entry["epe"] = score.epe;
            entry["bad_3"] = score.bad_3;
            by_label[py::str(score.label)] = entry;
          }
          validations[py::int_(step)] = by_label;
        }
        return validations;
      },
      py::arg("run"), "Its validations: step -> split label -> pairs, EPE, Bad 3.0");
  catalog_class.def(
      "training_samples",
      [](catalog::Catalog& catalog, std::int64_t run) {
        std::vector<std::string> identities;
        for (const std::uint64_t identity : catalog::TrainingLog(catalog).samples(run))
          identities.push_back(data::identity_hex(identity));
        return identities;
      },
      py::arg("run"),
      "The frames it drew from, as frame identities (16 hex digits; Sample.frame_identity)");
  catalog_class.def(
      "checkpoint_of",
      [](catalog::Catalog& catalog, const std::string& weights_hash) -> py::object {
        const std::optional<catalog::TrainingCheckpoint> found =
            catalog::TrainingLog(catalog).checkpoint_with(weights_hash);
        if (!found) return py::none();
        return py::make_tuple(found->training_run, found->step);
      },
      py::arg("weights_hash"),
      "(run id, step) of the checkpoint with these weights (Predictor.weights_hash), or None");
}

}  // namespace rose::python
