#pragma once
// Python classes for the library's *Params structs, generated from their visit() declarations:
// keyword arguments with the C++ names, attributes, repr, to_dict() and describe(); a wrong
// name, type or value raises ValueError with the library's message.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>
#include <string>

#include "fetrans/core/params.hpp"

namespace fetrans::python {

namespace py = pybind11;

/// A Python scalar as JSON (bool before int: Python's bool is an int).
nlohmann::json scalar_to_json(const py::handle& value, const std::string& name);
/// A JSON scalar as a Python object.
py::object json_to_python(const nlohmann::json& value);

/// Sets the parameters named in `kwargs` (others keep their value).
template <class Params>
void set_params(Params& params, const py::dict& kwargs) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : kwargs) {
    const auto name = py::cast<std::string>(key);
    j[name] = scalar_to_json(value, name);
  }
  params_from_json(params, j);
}

/// The parameters of a low-level class: a copy of `params` (a bound Params object, or None for
/// the defaults) with the keywords set on top.
template <class Params>
Params params_from(const py::object& params, const py::kwargs& kwargs) {
  Params out = params.is_none() ? Params() : params.cast<Params>();
  set_params(out, kwargs);
  validate(out);
  return out;
}

template <class Params>
py::dict params_dict(const Params& params) {
  py::dict d;
  const auto values = params_to_json(params);  // must outlive the loop over its items
  for (const auto& [name, value] : values.items()) d[py::str(name)] = json_to_python(value);
  return d;
}

/// Binds `Params` as a Python class called `name`.
template <class Params>
py::class_<Params> bind_params(py::module_& m, const char* name, const char* doc) {
  py::class_<Params> cls(m, name, doc);
  cls.def(py::init([](const py::kwargs& kwargs) {
            Params params;
            set_params(params, kwargs);
            return params;
          }),
          "Parameters by keyword; see describe() for names, defaults and ranges.");
  Params defaults;
  for (const auto& entry : param_entries(defaults)) {
    const std::string field = entry.name;
    cls.def_property(
        field.c_str(),
        [field](Params& self) {
          for (auto& e : param_entries(self))
            if (e.name == field) return json_to_python(e.get_json());
          return py::object(py::none());
        },
        [field](Params& self, const py::object& value) {
          for (auto& e : param_entries(self))
            if (e.name == field) e.set_json(scalar_to_json(value, field));
        },
        (entry.description + " [default: " + entry.default_text +
         (entry.range_text.empty() ? "" : "; " + entry.range_text) + "]")
            .c_str());
  }
  cls.def("__repr__", [](const Params& self) { return params_repr(self); });
  cls.def("to_dict", [](const Params& self) { return params_dict(self); },
          "All parameters as a dict, in declaration order.");
  cls.def("__eq__", [](const Params& a, const Params& b) {
    return params_to_json(a) == params_to_json(b);
  });
  cls.def(py::pickle([](const Params& self) { return params_dict(self); },
                     [](const py::dict& state) {
                       Params params;
                       set_params(params, state);
                       return params;
                     }));
  cls.def_static("describe", [] {
    Params params;
    py::list out;
    for (const auto& entry : param_entries(params)) {
      py::dict d;
      d["name"] = entry.name;
      d["default"] = json_to_python(entry.get_json());
      d["range"] = entry.range_text;
      d["description"] = entry.description;
      out.append(d);
    }
    return out;
  }, "One dict per parameter: name, default, range, description.");
  return cls;
}

}  // namespace fetrans::python
