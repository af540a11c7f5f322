// Preprocessing pieces for people building their own pipeline: Pca, Stabiliser (with the head
// pose it keeps and apply_head_motion), fit_pose. Arrays are one row per frame, as in C++.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/preprocess/pca.hpp"
#include "fetrans/preprocess/stabilise.hpp"
#include "params.hpp"

namespace fetrans::python {

namespace {

/// The method's name as the parameter descriptor spells it ("rigid", "similarity", "affine").
std::string method_name(StabiliseMethod method) {
  StabiliseParams p;
  p.method = method;
  return params_to_json(p)["stabilise_method"].get<std::string>();
}

StabiliseMethod method_of(const std::string& name) {
  StabiliseParams p;
  params_from_json(p, nlohmann::json{{"stabilise_method", name}});
  return p.method;
}

/// #frames × dims² (row-major A_t) as a #frames × dims × dims array.
py::array_t<double> per_frame_matrices(const MatrixXd& rows, int dims) {
  py::array_t<double> out({rows.rows(), Index{dims}, Index{dims}});
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor>(out.mutable_data(), rows.rows(), rows.cols()) = rows;
  return out;
}

Index frame_index(const HeadPose& pose, Index t) {
  if (t < 0 || t >= pose.frames())
    throw InvalidArgument("HeadPose: frame " + std::to_string(t) + " is outside 0.." +
                          std::to_string(pose.frames() - 1));
  return t;
}

void bind_pca(py::module_& m) {
  bind_params<PcaParams>(m, "PcaParams", "Principal component analysis (see Pca).");

  py::class_<Pca>(m, "Pca",
                  "PCA by the eigendecomposition of the sample covariance; components sorted by "
                  "decreasing variance, each signed so that its largest-magnitude loading is positive.")
      .def(py::init([](const py::object& params, const py::kwargs& kwargs) {
             return Pca(params_from<PcaParams>(params, kwargs));
           }),
           py::arg("params") = py::none(),
           "params: a PcaParams (default: the defaults); keywords (n_components, "
           "variance_fraction) override it.")
      .def(
          "fit",
          [](Pca& self, const Eigen::Ref<const MatrixXd>& X) {
            {
              py::gil_scoped_release release;
              self.fit(X);
            }
            return &self;
          },
          py::arg("X"), py::return_value_policy::reference,
          "Fits on X (#frames × #dims, at least 2 frames, finite); returns self.")
      .def(
          "transform",
          [](const Pca& self, const Eigen::Ref<const MatrixXd>& X) {
            py::gil_scoped_release release;
            return self.transform(X);
          },
          py::arg("X"), "Coefficients (X − mean) · components: #frames × #dims → #frames × #components.")
      .def(
          "inverse_transform",
          [](const Pca& self, const Eigen::Ref<const MatrixXd>& Z) {
            py::gil_scoped_release release;
            return self.inverse_transform(Z);
          },
          py::arg("Z"), "Back to data space Z · componentsᵀ + mean: #frames × #components → #frames × #dims.")
      .def_property_readonly("fitted", &Pca::fitted, "True after fit()")
      .def_property_readonly("params", [](const Pca& s) { return s.params(); }, "the PcaParams (a copy)")
      .def_property_readonly("dims", &Pca::dims, "#dims of the data")
      .def_property_readonly("n_components", &Pca::n_components, "#components kept")
      .def_property_readonly("mean", [](const Pca& s) { return RowVectorXd(s.mean()); }, "#dims: the data's mean frame")
      .def_property_readonly("components", [](const Pca& s) { return MatrixXd(s.components()); }, "#dims × #components, orthonormal columns")
      .def_property_readonly("explained_variance", [](const Pca& s) { return VectorXd(s.explained_variance()); },
                             "#components: the variance along each component")
      .def_property_readonly("total_variance", &Pca::total_variance, "the trace of the data's covariance")
      .def_property_readonly("retained_variance_fraction", &Pca::retained_variance_fraction,
                             "the fraction of the variance the kept components retain")
      .def("to_json", [](const Pca& self) { return self.to_json().dump(); },
           "the fitted state as JSON text (the model file's form)")
      .def_static("from_json", [](const std::string& text) { return Pca::from_json(nlohmann::json::parse(text)); },
                  py::arg("text"), "reads what to_json() wrote")
      .def("__repr__", [](const Pca& self) {
        return self.fitted() ? "Pca(" + std::to_string(self.dims()) + " dims -> " +
                                   std::to_string(self.n_components()) + " components)"
                             : "Pca(" + params_repr(self.params()) + ", not fitted)";
      })
      .def(py::pickle(
          [](const Pca& self) {
            return py::make_tuple(params_dict(self.params()), self.fitted() ? self.to_json().dump() : "");
          },
          [](const py::tuple& t) {
            const auto text = t[1].cast<std::string>();
            if (!text.empty()) return Pca::from_json(nlohmann::json::parse(text));
            PcaParams params;
            set_params(params, t[0].cast<py::dict>());
            return Pca(params);
          }));
}

void bind_stabiliser(py::module_& m) {
  bind_params<StabiliseParams>(m, "StabiliseParams", "Head-motion removal (see Stabiliser).");

  py::class_<PoseFit>(m, "PoseFit", "A transform target ≈ linear · source + translation.")
      .def_readonly("linear", &PoseFit::linear, "dims × dims; scale · R for the rigid and similarity fits")
      .def_readonly("translation", &PoseFit::translation, "dims")
      .def_readonly("scale", &PoseFit::scale, "s of linear = s·R; |det linear|^(1/dims) for an affine fit")
      .def("__repr__", [](const PoseFit& f) { return "PoseFit(scale=" + py::repr(py::float_(f.scale)).cast<std::string>() + ")"; });

  m.def(
      "fit_pose",
      [](const Eigen::Ref<const MatrixXd>& source, const Eigen::Ref<const MatrixXd>& target,
         const std::string& method) { return fit_pose(source, target, method_of(method)); },
      py::arg("source"), py::arg("target"), py::arg("method") = "rigid",
      "Least-squares fit of target (#points × dims) to source (#points × dims): rigid, similarity "
      "(Umeyama, det R = +1) or affine (ordinary least squares).");

  py::class_<HeadPose>(m, "HeadPose",
                       "The head pose per frame: a marker at head coordinates y was captured at "
                       "x = A_t · y + b_t.")
      .def_readonly("dims", &HeadPose::dims, "2 or 3")
      .def_property_readonly("method", [](const HeadPose& p) { return method_name(p.method); },
                             "rigid, similarity or affine")
      .def_property_readonly("frames", &HeadPose::frames, "#frames")
      .def_property_readonly("linear", [](const HeadPose& p) { return per_frame_matrices(p.linear, p.dims); },
                             "#frames × dims × dims: A_t")
      .def_property_readonly(
          "rotation",
          [](const HeadPose& p) {
            MatrixXd r = p.linear;
            r.array().colwise() /= p.scale.array();
            return per_frame_matrices(r, p.dims);
          },
          "#frames × dims × dims: A_t / scale_t, a proper rotation for the rigid and similarity fits")
      .def_readonly("translation", &HeadPose::translation, "#frames × dims: b_t")
      .def_readonly("scale", &HeadPose::scale, "#frames: 1 for rigid, s for similarity, |det A_t|^(1/dims) for affine")
      .def("linear_at", [](const HeadPose& p, Index t) { return p.linear_at(frame_index(p, t)); }, py::arg("t"),
           "A_t (dims × dims)")
      .def("rotation_at", [](const HeadPose& p, Index t) { return p.rotation_at(frame_index(p, t)); }, py::arg("t"),
           "A_t / scale_t (dims × dims)")
      .def("__repr__", [](const HeadPose& p) {
        return "HeadPose(" + std::to_string(p.frames()) + " frames, " + method_name(p.method) + ")";
      });

  py::class_<StabiliseResult>(m, "StabiliseResult", "A stabilised take and what was learnt on the way.")
      .def_readonly("clip", &StabiliseResult::clip, "the take's Motion with every marker in head coordinates")
      .def_readonly("pose", &StabiliseResult::pose, "the HeadPose per frame")
      .def_property_readonly(
          "interpolated",
          [](const StabiliseResult& r) {
            py::list out;
            for (const auto& range : r.interpolated) out.append(py::make_tuple(range.first, range.last));
            return out;
          },
          "(first, last) inclusive frame ranges whose pose was interpolated")
      .def_readonly("residual", &StabiliseResult::residual,
                    "#frames: RMS distance (mm) of the stable markers to the reference after the fit; "
                    "NaN where the pose was interpolated");

  py::class_<Stabiliser>(m, "Stabiliser",
                         "Head-motion removal: per frame, the stable markers are fitted to their "
                         "positions in a reference frame of a neutral take.")
      .def(py::init([](std::vector<std::string> stable, std::vector<std::string> upper_lip,
                       std::vector<std::string> lower_lip, const py::object& params, const py::kwargs& kwargs) {
             MarkerRoles roles{std::move(stable), std::move(upper_lip), std::move(lower_lip)};
             return Stabiliser(std::move(roles), params_from<StabiliseParams>(params, kwargs));
           }),
           py::arg("stable"), py::arg("upper_lip") = std::vector<std::string>(),
           py::arg("lower_lip") = std::vector<std::string>(), py::arg("params") = py::none(),
           "stable: the markers rigid with the skull (Corpus.stabilisation_markers); upper_lip and "
           "lower_lip: facing lip markers, paired in order, that choose the most closed mouth as "
           "reference; params: a StabiliseParams, keywords (stabilise_method, reference_frame, "
           "missing_pose) override it.")
      .def(
          "fit",
          [](Stabiliser& self, const MotionClip& neutral) {
            const MotionClip take = neutral;  // another thread may change the Motion meanwhile
            {
              py::gil_scoped_release release;
              self.fit(take);
            }
            return &self;
          },
          py::arg("neutral"), py::return_value_policy::reference,
          "Chooses the reference frame of a neutral Motion and stores the stable markers in it; returns self.")
      .def(
          "apply",
          [](const Stabiliser& self, const MotionClip& motion) {
            const MotionClip take = motion;
            py::gil_scoped_release release;
            return self.apply(take);
          },
          py::arg("take"), "The take with the head motion removed: a StabiliseResult (clip, pose, ...).")
      .def_property_readonly("fitted", &Stabiliser::fitted, "True after fit()")
      .def_property_readonly("params", [](const Stabiliser& s) { return s.params(); }, "the StabiliseParams (a copy)")
      .def_property_readonly("stable", [](const Stabiliser& s) { return s.roles().stable; }, "the stable markers")
      .def_property_readonly("upper_lip", [](const Stabiliser& s) { return s.roles().upper_lip; }, "upper lip markers")
      .def_property_readonly("lower_lip", [](const Stabiliser& s) { return s.roles().lower_lip; }, "lower lip markers")
      .def_property_readonly("reference_frame", &Stabiliser::reference_frame,
                             "the frame of the neutral take chosen as reference (-1 before fit())")
      .def_property_readonly("reference", [](const Stabiliser& s) { return MatrixXd(s.reference()); }, "#stable × dims: the stable markers in the reference frame")
      .def("to_json", [](const Stabiliser& self) { return self.to_json().dump(); }, "the state as JSON text")
      .def_static("from_json", [](const std::string& text) { return Stabiliser::from_json(nlohmann::json::parse(text)); },
                  py::arg("text"), "reads what to_json() wrote")
      .def("__repr__", [](const Stabiliser& s) {
        return "Stabiliser(" + std::to_string(s.roles().stable.size()) + " stable markers, " +
               method_name(s.params().method) +
               (s.fitted() ? ", reference frame " + std::to_string(s.reference_frame()) : std::string(", not fitted")) + ")";
      })
      .def(py::pickle([](const Stabiliser& s) { return s.to_json().dump(); },
                      [](const std::string& text) { return Stabiliser::from_json(nlohmann::json::parse(text)); }));

  m.def(
      "apply_head_motion",
      [](const MotionClip& stabilised, const HeadPose& pose) {
        const MotionClip take = stabilised;
        py::gil_scoped_release release;
        return apply_head_motion(take, pose);
      },
      py::arg("stabilised"), py::arg("pose"),
      "Puts the head motion back: x = A_t · y + b_t for every marker of every frame of a Motion in "
      "head coordinates (#frames equal to pose.frames).");
}

}  // namespace

void bind_preprocess(py::module_& m) {
  bind_pca(m);
  bind_stabiliser(m);
}

}  // namespace fetrans::python
