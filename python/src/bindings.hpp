#pragma once
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <memory>
#include <string>

namespace fetrans {
class TransferModel;
}

namespace fetrans::python {

namespace py = pybind11;

/// Version, build information and the exception classes.
void bind_core(py::module_& m);
/// Splits and error measures of the evaluation protocol.
void bind_eval(py::module_& m);
/// Motion and label files: Motion, read_motion, write_motion, read_labels.
void bind_io(py::module_& m);
/// Corpora: Take, Corpus, synth.
void bind_corpus(py::module_& m);
/// Pca, Stabiliser, HeadPose, fit_pose, apply_head_motion.
void bind_preprocess(py::module_& m);
/// Iotrbm, CdTrainer, Generator, GeneratorStream, history_rows.
void bind_model(py::module_& m);
/// TransferModel, load, evaluate.
void bind_transfer(py::module_& m);
/// TransferReport, report.
void bind_report(py::module_& m);

/// A fitted model picked from what a Python caller passed.
struct SelectedModel {
  std::shared_ptr<const TransferModel> model;
  std::string file;  ///< the model file as given, when one was
};
/// `model`: a fitted TransferModel or a model file (str or os.PathLike). `emotion`, when not
/// empty, must be the model's target emotion. Error when unfitted or unreadable.
SelectedModel select_model(const py::object& model, const std::string& emotion);

/// Any JSON value as plain Python data (dict, list, str, int, float, bool, None).
py::object json_to_data(const nlohmann::ordered_json& value);
/// A str or os.PathLike as a path string (os.fspath).
std::string path_string(const py::handle& path);

}  // namespace fetrans::python
