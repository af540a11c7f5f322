// The _core module: one bind_<area> function per area of the library.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "fetrans native core (use the fetrans package, not this module directly)";
  fetrans::python::bind_core(m);
  fetrans::python::bind_eval(m);
  fetrans::python::bind_io(m);
  fetrans::python::bind_corpus(m);
  fetrans::python::bind_preprocess(m);
  fetrans::python::bind_model(m);
  fetrans::python::bind_transfer(m);
  fetrans::python::bind_report(m);
}
