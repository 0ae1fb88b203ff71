#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "bindings.h"
#include "json_objects.h"
#include "numpy_arrays.h"
#include "option_keywords.h"
#include "predictors.h"
#include "rose/catalog/benchmark_store.h"
#include "rose/catalog/recorded_run.h"
#include "rose/core/error.h"
#include "rose/core/json_text.h"
#include "rose/eval/benchmark_request.h"
#include "rose/eval/benchmark_run.h"
#include "rose/eval/predictor_registry.h"
#include "rose/eval/report_request.h"
#include "scores.h"

namespace rose::python {

namespace py = pybind11;

namespace {

// Thrown through the benchmark when the user interrupts a callable (Ctrl-C raises KeyboardInterrupt
// in it): not a std::exception, so no pair takes it for its own failure, and the run stops keeping
// what it recorded, as a killed run does; run_benchmark() raises KeyboardInterrupt again.
struct Interrupted {};

// A Python callable as a benchmark's predictor: function(left, right) -> disparity map, called
// with the GIL, one pair at a time, on numpy views of the decoded pair (RGB uint8 H x W x 3).
// Its id names the function; its version is the caller's, what says that the function changed
// (a rerun of the benchmark under another version is refused unless forced).
class CallablePredictor : public eval::Predictor {
 public:
  CallablePredictor(py::object function, std::string id, std::string version)
      : function_(std::move(function)), id_(std::move(id)), version_(std::move(version)) {}

  std::string id() const override { return id_; }
  std::string version() const override { return version_; }
  bool thread_safe() const override { return false; }

  eval::Prediction predict(const eval::PredictionInput& input) override {
    py::gil_scoped_acquire locked;
    // A pair that waited for the callable while another was interrupted is not given to it: the
    // user's Ctrl-C stops the calls at once, not after the pairs in flight.
    if (interrupted_) throw Interrupted{};
    try {
      const py::object result = function_(array_of(input.left), array_of(input.right));
      eval::Prediction prediction;
      prediction.disparity = disparity_view(result, id_ + "'s result").map.clone();
      return prediction;
    } catch (py::error_already_set& error) {
      if (error.matches(PyExc_KeyboardInterrupt)) {
        interrupted_ = true;
        throw Interrupted{};
      }
      // The Python exception becomes the pair's problem: the benchmark records it and goes on.
      throw std::runtime_error(error.what());
    }
  }

 private:
  py::object function_;
  std::string id_, version_;
  bool interrupted_ = false;  // read and written under the GIL
};

// A benchmark's item with the scoring its benchmark used, so that its score reads as score()'s.
struct StoredItem {
  catalog::BenchmarkItem item;
  eval::ScoringOptions scoring;
};

catalog::BenchmarkRecord benchmark_named(catalog::Catalog& catalog, const std::string& name) {
  const catalog::BenchmarkStore store(catalog);
  if (std::optional<catalog::BenchmarkRecord> found = store.find(name)) return *found;
  std::string names;
  for (const catalog::BenchmarkRecord& record : store.all())
    names += (names.empty() ? "" : ", ") + record.name;
  throw core::UsageError("no benchmark '" + name + "' in " + catalog.path().string() + " (" +
                         (names.empty() ? "none yet" : names) + ")");
}

// What the predictor argument is: a spec, a rose_stereo.Predictor or a callable.
struct GivenPredictor {
  std::string spec;                          // as the benchmark records it
  SpecPredictor* made = nullptr;             // a rose_stereo.Predictor
  std::optional<std::string> function_name;  // a callable
};

GivenPredictor predictor_given(const py::object& predictor) {
  GivenPredictor given;
  if (py::isinstance<py::str>(predictor)) {
    given.spec = predictor.cast<std::string>();
  } else if (py::isinstance<SpecPredictor>(predictor)) {
    given.made = predictor.cast<SpecPredictor*>();
    given.spec = given.made->spec;
  } else if (PyCallable_Check(predictor.ptr())) {
    given.function_name = py::str(py::getattr(predictor, "__qualname__",
                                              py::getattr(py::type::of(predictor), "__name__")))
                              .cast<std::string>();
    given.spec = "python:" + *given.function_name;
  } else {
    throw core::UsageError(
        "predictor: a spec (sgbm, rose:FILE, ...), a rose_stereo.Predictor or "
        "a callable (left, right) -> disparity, not " +
        py::repr(predictor).cast<std::string>());
  }
  return given;
}

// The keywords of rose-bench run's flags.
eval::BenchmarkRequest request_of(const std::string& spec, const py::kwargs& options) {
  nlohmann::json settings = json_of(options, "options");
  if (settings.contains("predictor"))
    throw core::UsageError("predictor: give it as the first argument");
  settings["predictor"] = spec;
  return read_keywords(eval::benchmark_request_options(), std::move(settings));
}

py::dict run_benchmark(const py::object& predictor, const std::optional<std::string>& version,
                       const py::kwargs& options) {
  const GivenPredictor given = predictor_given(predictor);
  const eval::BenchmarkRequest request = request_of(given.spec, options);
  if (given.function_name && !version)
    throw core::UsageError(
        "version: a callable predictor needs one (what changes when the "
        "function or its weights change)");
  if (!given.function_name && version)
    throw core::UsageError("version: a spec's predictor has its own");
  if (given.made && !request.params.empty())
    throw core::UsageError("params: a rose_stereo.Predictor was made with its parameters");
  eval::BenchmarkOptions benchmark =
      request.benchmark_options(request.quiet ? nullptr : &std::cerr);

  std::unique_ptr<eval::Predictor> own;
  if (given.function_name)
    own = std::make_unique<CallablePredictor>(predictor, given.spec, *version);
  else if (!given.made)
    own = eval::make_predictor(given.spec, request.predictor_options(benchmark));
  eval::Predictor& used = given.made ? *given.made->predictor : *own;

  catalog::Catalog::require_existing(request.db);
  catalog::Catalog catalog(request.db);
  const nlohmann::json resolved = nlohmann::json::parse(eval::benchmark_options_json(benchmark));
  eval::BenchmarkReport report;
  bool interrupted = false;
  try {
    py::gil_scoped_release unlocked;  // a callable predictor takes it back for each pair
    catalog::run_recorded(
        catalog, "rose_stereo.run_benchmark", "python: " + given.spec, resolved,
        [&](std::int64_t run) {
          benchmark.run_id = run;
          try {
            report = eval::run_benchmark(catalog, used, benchmark);
          } catch (const Interrupted&) {
            interrupted = true;  // the run is recorded as failed with this, and stopped
            throw std::runtime_error("interrupted (KeyboardInterrupt); the pairs scored are kept");
          }
          return catalog::RunOutcome{report.failed > 0, eval::run_summary(request.name, report)};
        });
  } catch (const std::runtime_error&) {
    if (!interrupted) throw;
  }
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  py::dict result = python_of(eval::run_summary(request.name, report));
  py::list failures;
  for (const eval::BenchmarkFailure& failure : report.failures) {
    py::dict entry;
    entry["label"] = failure.label;
    entry["path"] = failure.path;
    entry["problem"] = failure.problem;
    failures.append(entry);
  }
  result["failures"] = failures;
  return result;
}

}  // namespace

void bind_benchmarks(py::module_& module) {
  using catalog::BenchmarkRecord;
  py::class_<BenchmarkRecord>(module, "Benchmark", "A benchmark the catalog records")
      .def_readonly("id", &BenchmarkRecord::id)
      .def_readonly("name", &BenchmarkRecord::name)
      .def_readonly("predictor", &BenchmarkRecord::predictor, "The spec as given")
      .def_readonly("predictor_id", &BenchmarkRecord::predictor_id)
      .def_readonly("predictor_version", &BenchmarkRecord::predictor_version)
      .def_readonly("weights_hash", &BenchmarkRecord::weights_hash)
      .def_readonly("created_at", &BenchmarkRecord::created_at)
      .def_property_readonly(
          "max_disp", [](const BenchmarkRecord& record) { return record.scoring.max_disparity; })
      .def_property_readonly(
          "interpolate", [](const BenchmarkRecord& record) { return record.scoring.interpolate; })
      .def_property_readonly(
          "options",
          [](const BenchmarkRecord& record) {
            return python_of(core::parse_json(record.options_json, record.name, "its options"));
          },
          "What it was run with: selection, suite, ...")
      .def("__repr__", [](const BenchmarkRecord& record) {
        return "<Benchmark " + record.name + " " + record.predictor + ">";
      });

  py::class_<StoredItem>(module, "BenchmarkItem", "One scored (or failed) pair of a benchmark")
      .def_property_readonly("sample_id",
                             [](const StoredItem& stored) { return stored.item.sample_id; })
      .def_property_readonly(
          "rendition_id", [](const StoredItem& stored) { return stored.item.rendition_id; },
          "0: the sample's own images")
      .def_property_readonly("split_label",
                             [](const StoredItem& stored) { return stored.item.split_label; })
      .def_property_readonly(
          "status",
          [](const StoredItem& stored) { return catalog::item_status_name(stored.item.status); })
      .def_property_readonly("latency_ms",
                             [](const StoredItem& stored) { return stored.item.latency_ms; })
      .def_property_readonly("problem",
                             [](const StoredItem& stored) { return stored.item.problem; })
      .def_property_readonly("score",
                             [](const StoredItem& stored) -> std::optional<Score> {
                               if (stored.item.status != catalog::ItemStatus::kDone)
                                 return std::nullopt;
                               return Score{stored.item.score, stored.scoring};
                             })
      .def("__repr__", [](const StoredItem& stored) {
        return "<BenchmarkItem " + stored.item.split_label + " sample " +
               std::to_string(stored.item.sample_id) + " rendition " +
               std::to_string(stored.item.rendition_id) + " " +
               catalog::item_status_name(stored.item.status) + ">";
      });

  py::class_<catalog::Catalog> catalog_class(module.attr("Catalog"));
  catalog_class.def(
      "benchmarks",
      [](catalog::Catalog& catalog) { return catalog::BenchmarkStore(catalog).all(); },
      "The benchmarks recorded, by name");
  catalog_class.def(
      "benchmark_items",
      [](catalog::Catalog& catalog, const std::string& name) {
        const BenchmarkRecord record = benchmark_named(catalog, name);
        std::vector<StoredItem> items;
        for (auto& [key, item] : catalog::BenchmarkStore(catalog).items(record.id, true))
          items.push_back({std::move(item), record.scoring});
        return items;
      },
      py::arg("name"), "Its pairs by (sample, rendition), each with its score as stored");

  module.def(
      "write_report",
      [](const py::kwargs& options) {
        const eval::ReportRequest request =
            read_keywords(eval::report_request_options(), json_of(options, "options"));
        py::gil_scoped_release unlocked;
        return request.write();
      },
      "Writes a report of benchmarks as rose-bench report does; the keywords are its options "
      "(db, runs, out, format, aggregation, region, published, ...). Returns the files written");

  module.def("run_benchmark", &run_benchmark, py::arg("predictor"),
             py::arg("version") = std::nullopt,
             "Scores a predictor per split label into the catalog, as rose-bench run does: a spec, "
             "a rose_stereo.Predictor, or a callable (left, right) -> disparity with its version. "
             "The keywords are rose-bench run's options (db, name, suite, weather, max_disp, "
             "force, allow_seen, ...); rerunning resumes. Returns the run's counts and failures");
}

}  // namespace rose::python
