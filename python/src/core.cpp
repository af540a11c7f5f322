// Version, build information, and the mapping of the library's errors to Python exceptions:
// InvalidArgument (ShapeError) and ParseError -> ValueError subclasses, IoError -> OSError,
// NumericalError and other fetrans errors -> RuntimeError. The message is the library's.
#include "bindings.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/core/version.hpp"

namespace fetrans::python {

void bind_core(py::module_& m) {
  m.attr("__version__") = version();
  m.def("has_openmp", &has_openmp, "True when the native core was built with OpenMP.");
  m.def("available_threads", &available_threads,
        "Threads a parallel step uses by default (OMP_NUM_THREADS or the number of cores).");

  // Base classes first: pybind11 tries the translators registered last first.
  py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
  py::register_exception<ShapeError>(m, "ShapeError", m.attr("InvalidArgument").ptr());
  py::register_exception<ParseError>(m, "ParseError", PyExc_ValueError);
  py::register_exception<IoError>(m, "IoError", PyExc_OSError);
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  for (const auto& [name, doc] : {
           std::pair{"Error", "A fetrans error (the base of the others that are RuntimeErrors)."},
           {"InvalidArgument", "A bad parameter or argument; the message names it and what was expected."},
           {"ShapeError", "An array or motion of the wrong shape."},
           {"ParseError", "A malformed file; the message names the file and the line or byte offset."},
           {"IoError", "A file that cannot be read or written; the message names it."},
           {"NumericalError", "Training diverged; the message names the epoch and the quantity."}})
    m.attr(name).attr("__doc__") = doc;

  // For the tests of the mapping: throws the named library error with the given message.
  m.def("_raise", [](const std::string& kind, const std::string& message) {
    if (kind == "InvalidArgument") throw InvalidArgument(message);
    if (kind == "ShapeError") throw ShapeError(message);
    if (kind == "ParseError") throw ParseError("take.c3d", ParseError::ByteOffset{512}, message);
    if (kind == "IoError") throw IoError("/no/such/file", message);
    if (kind == "NumericalError") throw NumericalError(3, "W", message);
    throw Error(message);
  });
}

}  // namespace fetrans::python
