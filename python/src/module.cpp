// rose_stereo._native: the toolkit's C++ libraries for Python. The package rose_stereo
// (python/rose_stereo/__init__.py) re-exports it; docs/python.md shows it in use.

#include <pybind11/pybind11.h>

#include "bindings.h"
#include "rose/catalog/catalog_error.h"
#include "rose/core/error.h"
#include "rose/data/version.h"

namespace rose::python {

namespace py = pybind11;

void bind_errors(py::module_& module) {
  // The toolkit's errors keep their meaning: a file's problem names the file; a call's problem
  // (a bad argument) is also a ValueError. Bases before what derives from them: pybind11 tries
  // the last registered first.
  const py::object file_error =
      py::register_exception<core::FileError>(module, "FileError", PyExc_RuntimeError);
  py::register_exception<core::MismatchError>(module, "MismatchError", file_error);
  const py::object catalog_error =
      py::register_exception<catalog::CatalogError>(module, "CatalogError", file_error);
  py::register_exception<catalog::CatalogBusyError>(module, "CatalogBusyError", catalog_error);
  py::register_exception<catalog::CatalogCorruptError>(module, "CatalogCorruptError",
                                                       catalog_error);
  py::register_exception<core::UsageError>(module, "UsageError", PyExc_ValueError);
}

}  // namespace rose::python

PYBIND11_MODULE(_native, module) {
  module.doc() = "The RoSe toolkit's C++ libraries: catalogs, frames, metrics, predictors";
  module.attr("__version__") = rose::version();
  rose::python::bind_errors(module);
  rose::python::bind_frames(module);
  rose::python::bind_catalog(module);
  rose::python::bind_metrics(module);
  rose::python::bind_predictors(module);
  rose::python::bind_benchmarks(module);
  rose::python::bind_training(module);
}
