#pragma once
#include <pybind11/pybind11.h>

namespace fetrans::python {

namespace py = pybind11;

/// Version, build information and the exception classes.
void bind_core(py::module_& m);
/// Splits and error measures of the evaluation protocol.
void bind_eval(py::module_& m);

}  // namespace fetrans::python
