#pragma once

// The toolkit's JSON values as Python objects and back: what crosses to Python as a dict (a
// metric table, a rendition's parameters) and what Python gives as keyword arguments (filters,
// parameters) before an option table reads them.

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

namespace rose::python {

// null -> None, booleans, numbers, texts, arrays -> list, objects -> dict.
pybind11::object python_of(const nlohmann::json& value);

// None, bool, int, float, str, list or tuple of those, dict with text keys. Throws
// core::UsageError naming `what` for anything else.
nlohmann::json json_of(const pybind11::handle& value, const std::string& what);

}  // namespace rose::python
