// Evaluation pieces: random splits by sequence and the RMS marker error; DTW.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "fetrans/eval/metrics.hpp"
#include "fetrans/eval/splits.hpp"
#include "fetrans/preprocess/dtw.hpp"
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

  bind_params<DtwParams>(m, "DtwParams", "Dynamic time warping (see dtw()).");

  m.def(
      "dtw",
      [](const Eigen::Ref<const MatrixXd>& x, const Eigen::Ref<const MatrixXd>& y, const py::object& params_object,
         const py::kwargs& kwargs) {
        const DtwParams params = params_from<DtwParams>(params_object, kwargs);
        DtwResult result;
        VectorXd time_map;
        {
          py::gil_scoped_release release;
          result = dtw(x, y, params);
          time_map = dtw_time_map(result, x.rows());
        }
        py::array_t<Index> path({static_cast<Index>(result.path.size()), Index{2}});
        auto cells = path.mutable_unchecked<2>();
        for (std::size_t k = 0; k < result.path.size(); ++k)
          cells(k, 0) = result.path[k][0], cells(k, 1) = result.path[k][1];
        py::dict out;
        out["cost"] = result.cost;
        out["normalised_cost"] = result.normalised_cost;
        out["path"] = path;
        out["time_map"] = time_map;
        return out;
      },
      py::arg("x"), py::arg("y"), py::arg("params") = py::none(),
      "DTW of x (n × #dims, one row per frame) against y (m × #dims); params: a DtwParams, "
      "keywords (band, open_end, derivative) override it. "
      "Returns {cost, normalised_cost, path: #steps × 2 (i, j) from (0, 0), time_map: n "
      "(the mean y frame matched to each x frame)}.");
}

}  // namespace fetrans::python
