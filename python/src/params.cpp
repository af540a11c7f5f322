#include "params.hpp"

#include "fetrans/core/errors.hpp"

namespace fetrans::python {

nlohmann::json scalar_to_json(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // NumPy scalars and other numbers: accept what converts losslessly to int or float.
  if (py::hasattr(value, "__index__")) return py::int_(py::reinterpret_borrow<py::object>(value)).cast<std::int64_t>();
  if (py::hasattr(value, "__float__")) return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  throw InvalidArgument(name + ": expected a bool, int, float or str, got " +
                        py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>());
}

py::object json_to_python(const nlohmann::json& value) {
  if (value.is_boolean()) return py::bool_(value.get<bool>());
  if (value.is_number_integer()) return py::int_(value.get<std::int64_t>());
  if (value.is_number()) return py::float_(value.get<double>());
  if (value.is_string()) return py::str(value.get<std::string>());
  return py::none();
}

}  // namespace fetrans::python
