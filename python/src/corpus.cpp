// Corpora: the takes of a corpus folder, their pairs across emotions, and the generator.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/synth/corpus_writer.hpp"
#include "params.hpp"

namespace fetrans::python {

void bind_corpus(py::module_& m) {
  py::class_<Take>(m, "Take", "One take of a corpus (file names relative to the corpus folder).")
      .def_readonly("id", &Take::id, "unique within the corpus")
      .def_readonly("speaker", &Take::speaker, "who speaks")
      .def_readonly("sentence_id", &Take::sentence_id, "which sentence")
      .def_readonly("sentence_text", &Take::sentence_text, "what is said")
      .def_readonly("emotion", &Take::emotion, "neutral, happy, ...")
      .def_readonly("intensity", &Take::intensity, "of the emotion, 0 for neutral")
      .def_readonly("motion_file", &Take::motion_file, ".c3d, .trc or .csv, relative to the corpus root")
      .def_readonly("label_file", &Take::label_file, ".TextGrid or .lab; empty when none")
      .def_readonly("ground_truth_file", &Take::ground_truth_file, "the generator's truth (JSON); empty for real corpora")
      .def("__repr__", [](const Take& t) { return "Take('" + t.id + "', " + t.emotion + ")"; });

  py::class_<Corpus>(m, "Corpus", "A corpus folder: its takes, marker set and metadata (docs/CORPUS.md).")
      .def_static(
          "load",
          [](const py::object& dir) {
            const std::string d = path_string(dir);
            py::gil_scoped_release release;
            return load_corpus(d);
          },
          py::arg("dir"),
          "Reads dir/corpus.json, or discovers takes named speaker_sentence_emotion.{c3d,trc,csv}.")
      .def_readonly("root", &Corpus::root, "the folder file names are relative to")
      .def_readonly("fps", &Corpus::fps, "frames per second of the takes")
      .def_readonly("dims", &Corpus::dims, "2 or 3")
      .def_readonly("units", &Corpus::units, "units of the motion files (mm)")
      .def_readonly("takes", &Corpus::takes, "the takes (a list of Take)")
      .def_property_readonly("marker_names", [](const Corpus& c) { return c.marker_set.names; },
                             "the markers in file order")
      .def_property_readonly("stabilisation_markers", [](const Corpus& c) { return c.marker_set.stabilisation; },
                             "the markers rigid with the skull that stabilisation fits (for Stabiliser)")
      .def_property_readonly("metadata", [](const Corpus& c) { return json_to_data(c.metadata); },
                             "free facts about the corpus, as a dict")
      .def("take", &Corpus::take, py::arg("id"), "the take with this id (ValueError when absent)")
      .def("path_of", &Corpus::path_of, py::arg("file"), "a file name made absolute against root")
      .def(
          "read_motion",
          [](const Corpus& c, const Take& take) {
            const std::string p = c.path_of(take.motion_file);
            py::gil_scoped_release release;
            return read_motion(p);
          },
          py::arg("take"), "the Motion of a take")
      .def(
          "pairs",
          [](const Corpus& c, const std::string& from, const std::string& to) {
            py::list out;
            for (const auto& p : pairs(c, from, to)) out.append(py::make_tuple(p.from, p.to));
            return out;
          },
          py::arg("from_emotion") = "neutral", py::arg("to_emotion") = "happy",
          "(from take, to take) of the same speaker and sentence, in the order of the from takes")
      .def("__len__", [](const Corpus& c) { return c.takes.size(); })
      .def("__repr__", [](const Corpus& c) {
        return "Corpus('" + c.root + "', " + std::to_string(c.takes.size()) + " takes)";
      });

  bind_params<synth::SynthParams>(m, "SynthParams", "What the generator writes (see synth(); presets set the sizes).");

  m.def(
      "synth",
      [](const py::object& out_dir, const std::string& preset, const py::kwargs& kwargs) {
        const std::string dir = path_string(out_dir);
        synth::SynthParams params = synth::synth_preset(preset);
        set_params(params, kwargs);
        py::gil_scoped_release release;
        return synth::write_synth_corpus(dir, params);
      },
      py::arg("out_dir"), py::arg("preset") = "tiny",
      "Generates a synthetic corpus into out_dir (absent, empty, or an earlier corpus) and returns it. "
      "preset: tiny, default or paper; keywords as SynthParams override it.");
}

}  // namespace fetrans::python
