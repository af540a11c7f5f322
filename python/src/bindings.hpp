#pragma once
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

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

/// Any JSON value as plain Python data (dict, list, str, int, float, bool, None).
py::object json_to_data(const nlohmann::ordered_json& value);
/// A str or os.PathLike as a path string (os.fspath).
std::string path_string(const py::handle& path);

}  // namespace fetrans::python
