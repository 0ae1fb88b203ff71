#include "json_objects.h"

#include "rose/core/error.h"

namespace rose::python {

namespace py = pybind11;

py::object python_of(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const nlohmann::json& item : value) list.append(python_of(item));
      return std::move(list);
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = python_of(item);
      return std::move(dict);
    }
    case nlohmann::json::value_t::binary:
      break;
  }
  throw std::logic_error("python_of: binary JSON has no Python form here");
}

nlohmann::json json_of(const py::handle& value, const std::string& what) {
  if (value.is_none()) return nullptr;
  // bool before int: Python's True is an int too.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json array = nlohmann::json::array();
    for (const py::handle item : py::reinterpret_borrow<py::iterable>(value))
      array.push_back(json_of(item, what));
    return array;
  }
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw core::UsageError(what + ": a key that is not a text (" +
                               py::repr(key).cast<std::string>() + ")");
      const std::string name = key.cast<std::string>();
      object[name] = json_of(item, what + "." + name);
    }
    return object;
  }
  throw core::UsageError(what + ": " + py::repr(value).cast<std::string>() +
                         " is not a text, a number, a truth value or a list of them");
}

}  // namespace rose::python
