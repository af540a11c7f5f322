// Evaluation pieces: random splits by sequence and the RMS marker error.
#include <pybind11/eigen.h>

#include "bindings.hpp"
#include "fetrans/eval/metrics.hpp"
#include "fetrans/eval/splits.hpp"
#include "params.hpp"

namespace fetrans::python {

void bind_eval(py::module_& m) {
  bind_params<SplitParams>(m, "SplitParams", "Random train/test splits by sequence.");

  m.def(
      "random_splits",
      [](Index n_sequences, const py::kwargs& kwargs) {
        SplitParams params;
        set_params(params, kwargs);
        py::list out;
        for (const auto& split : random_splits(n_sequences, params))
          out.append(py::make_tuple(split.train, split.test));
        return out;
      },
      py::arg("n_sequences"),
      "Random (train, test) index lists by sequence; keywords as SplitParams.");

  m.def(
      "rms_marker_error",
      [](const Eigen::Ref<const MatrixXd>& predicted, const Eigen::Ref<const MatrixXd>& truth,
         int dims, Index first_frame) {
        return rms_marker_error(predicted, truth, dims, first_frame);
      },
      py::arg("predicted"), py::arg("truth"), py::arg("dims"), py::arg("first_frame") = 0,
      "Pooled RMS marker error (mm) of frames × (markers·dims) arrays; NaN truth = gap.");
}

}  // namespace fetrans::python
