#pragma once

// The parts of the module rose_stereo._native, one per area of the toolkit; module.cpp adds each
// once, in this order (a part may use the classes of those before it).

#include <pybind11/pybind11.h>

namespace rose::python {

void bind_errors(pybind11::module_& module);      // the toolkit's errors as Python exceptions
void bind_frames(pybind11::module_& module);      // Frame: a pair's pixels as numpy arrays
void bind_catalog(pybind11::module_& module);     // Catalog, Dataset, Sample, Rendition (read-only)
void bind_metrics(pybind11::module_& module);     // score(): EPE, Bad-t, D1 of a prediction
void bind_predictors(pybind11::module_& module);  // Predictor: rose-bench's predictors by spec
// Catalog.benchmarks(), benchmark_items(); run_benchmark() of any predictor, a callable's too.
void bind_benchmarks(pybind11::module_& module);
// Catalog.training_runs(), training_steps(), ...: what rose-train logged.
void bind_training(pybind11::module_& module);

}  // namespace rose::python
