// TransferModel (prepare the corpus's pairs, fit, transfer, save, load, pickle) and evaluate().
// Keywords are the parameters of every model kind, the pipeline and the alignment, by the names
// of their visit() declarations (the CLI's flags with underscores); a name several structs share
// sets all of them, as the CLI's flag does.
#include <pybind11/stl.h>

#include <exception>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/eval/tables.hpp"
#include "fetrans/report/evaluation_report.hpp"
#include "fetrans/transfer/model_bank.hpp"
#include "fetrans/transfer/transfer_model.hpp"
#include "params.hpp"
#include "progress.hpp"

namespace fetrans::python {

namespace {

/// The parameters a model, its pipeline and its alignment take.
struct ModelParams {
  ModelChoice models;
  PipelineParams pipeline;
  AlignParams align;

  void add_entries(std::vector<ParamEntry>& out) {
    auto add = [&out](auto& params) {
      for (auto& e : param_entries(params)) out.push_back(std::move(e));
    };
    add(models.iotrbm), add(models.training), add(models.generation), add(models.lr), add(models.ar);
    add(models.mlp), add(pipeline.gaps), add(pipeline.stabilise), add(pipeline.pca);
    add(pipeline.normalise), add(align);
  }
};

/// Sets every entry named by a keyword; InvalidArgument naming `where` for an unknown name.
void apply_keywords(std::vector<ParamEntry>& entries, const nlohmann::json& keywords, const std::string& where) {
  for (const auto& [name, value] : keywords.items()) {
    bool found = false;
    for (auto& e : entries)
      if (e.name == name) e.set_json(value), found = true;
    if (!found)
      throw InvalidArgument(where + ": unknown parameter '" + name + "' (see " + where + ".describe())");
  }
}

nlohmann::json keywords_json(const py::kwargs& kwargs) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [key, value] : kwargs) {
    const auto name = py::cast<std::string>(key);
    j[name] = scalar_to_json(value, name);
  }
  return j;
}

/// Every parameter's value, the first of each name, in declaration order (as the CLI reports).
nlohmann::ordered_json effective(const std::vector<ParamEntry>& entries) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& e : entries)
    if (!j.contains(e.name)) j[e.name] = e.get_json();
  return j;
}

py::list describe(std::vector<ParamEntry> entries) {
  py::list out;
  std::vector<std::string> seen;
  for (const auto& e : entries) {
    if (std::find(seen.begin(), seen.end(), e.name) != seen.end()) continue;
    seen.push_back(e.name);
    py::dict d;
    d["name"] = e.name;
    d["default"] = json_to_python(e.get_json());
    d["range"] = e.range_text;
    d["description"] = e.description;
    out.append(d);
  }
  return out;
}

Corpus corpus_of(const py::object& data) {
  if (py::isinstance<Corpus>(data)) return data.cast<Corpus>();
  const std::string dir = path_string(data);
  py::gil_scoped_release release;
  return load_corpus(dir);
}

std::pair<std::string, std::string> pair_of(const py::object& pair) {
  const auto p = pair.cast<std::vector<std::string>>();
  if (p.size() != 2) throw InvalidArgument("pair: expected two emotions such as ('neutral', 'happy')");
  return {p[0], p[1]};
}

std::size_t labelled(const PreparedPairs& prepared) {
  std::size_t n = 0;
  for (const auto& line : prepared.alignment) n += line.find(": labels") != std::string::npos;
  return n;
}

class PyTransferModel {
 public:
  PyTransferModel(std::string kind, nlohmann::json keywords) : kind_(std::move(kind)), keywords_(std::move(keywords)) {
    const auto& kinds = model_kinds();
    if (std::find(kinds.begin(), kinds.end(), kind_) == kinds.end()) {
      std::string known;
      for (const auto& k : kinds) known += (known.empty() ? "" : ", ") + k;
      throw InvalidArgument("TransferModel: unknown model '" + kind_ + "' (known: " + known + ")");
    }
    auto entries = this->entries();
    apply_keywords(entries, keywords_, "TransferModel");
    params_.models.set_shared();
  }

  std::vector<ParamEntry> entries() {
    std::vector<ParamEntry> out;
    params_.add_entries(out);
    return out;
  }

  /// checkpoint: a file to write a TransferCheckpoint to every checkpoint_every epochs;
  /// resume_from: such a file to continue from.
  void fit(const py::object& data, const py::object& pair, const py::object& progress, const CancelFlag* cancel,
           int checkpoint_every, const py::object& checkpoint, const py::object& resume_from) {
    const Corpus corpus = corpus_of(data);
    const auto [from, to] = pair_of(pair);
    std::exception_ptr callback_error;
    TransferTrainingHooks hooks;
    hooks.progress = python_progress(progress, callback_error);
    hooks.cancel = cancel ? &cancel->flag : nullptr;
    hooks.checkpoint_every = checkpoint_every;
    const nlohmann::json parameters = nlohmann::json::parse(effective(entries()).dump());
    if (!checkpoint.is_none()) {
      const std::string path = path_string(checkpoint);
      const nlohmann::json configuration{{"corpus", corpus.root}, {"pair", {from, to}}, {"parameters", parameters}};
      hooks.checkpoint = [path, configuration](const TransferCheckpoint& c) {  // no Python: no GIL
        TransferCheckpoint copy = c;
        copy.configuration = configuration;
        copy.save(path);
      };
    }
    const std::string resume_path = resume_from.is_none() ? std::string() : path_string(resume_from);
    std::shared_ptr<TransferModel> model;
    {
      py::gil_scoped_release release;
      std::optional<TransferCheckpoint> resumed;
      if (!resume_path.empty()) hooks.resume_from = &resumed.emplace(TransferCheckpoint::load(resume_path));
      const PreparedPairs prepared = prepare_pairs(corpus, from, to, params_.pipeline, params_.align);
      model = std::make_shared<TransferModel>(TransferModel::train(prepared, kind_, params_.models, from, to, hooks));
      model->metadata()["corpus"] = corpus.root;
      model->metadata()["parameters"] = parameters;
    }
    if (callback_error) std::rethrow_exception(callback_error);
    fitted_ = std::move(model);
  }

  /// The fitted model, shared so that it outlives a concurrent fit() in another thread.
  std::shared_ptr<const TransferModel> fitted(const char* what) const {
    if (!fitted_) throw Error(std::string("TransferModel.") + what + ": the model is not fitted (call fit() or fetrans.load())");
    return fitted_;
  }

  static PyTransferModel from_model(TransferModel model) {
    PyTransferModel m(model.model().kind(), nlohmann::json::object());
    m.fitted_ = std::make_shared<TransferModel>(std::move(model));
    return m;
  }

  std::string kind_;
  nlohmann::json keywords_;  // as given, for pickling
  ModelParams params_;
  std::shared_ptr<const TransferModel> fitted_;  // shared by copies: it is never changed
};

MotionClip transfer_with(const TransferModel& model, const MotionClip& motion, bool keep_head_motion,
                         std::int64_t seed, double intensity) {
  TransferOptions options;
  options.keep_head_motion = keep_head_motion;
  options.seed = seed;
  options.intensity = intensity;
  validate(options);
  const MotionClip take = motion;  // another thread may change the Motion meanwhile
  py::gil_scoped_release release;
  return model.transfer(take, options);
}

/// A bank file as a bank, a plain model file as a TransferModel.
py::object load_any(const std::string& path) {
  ModelBank bank;
  {
    py::gil_scoped_release release;
    bank = ModelBank::load(path);
  }
  if (bank.read_from_model_file()) return py::cast(PyTransferModel::from_model(bank.models().front()));
  return py::cast(std::move(bank));
}

}  // namespace

SelectedModel select_model(const py::object& model, const std::string& emotion) {
  SelectedModel out;
  if (py::isinstance<PyTransferModel>(model)) {
    out.model = model.cast<const PyTransferModel&>().fitted("report");
    if (!emotion.empty() && emotion != out.model->to())
      throw InvalidArgument("emotion: the model maps " + out.model->from() + " -> " + out.model->to() +
                            ", not to " + emotion);
    return out;
  }
  if (py::isinstance<ModelBank>(model)) {
    out.model = std::make_shared<TransferModel>(model.cast<const ModelBank&>().select(emotion));
    return out;
  }
  out.file = path_string(model);
  py::gil_scoped_release release;
  out.model = std::make_shared<TransferModel>(ModelBank::load(out.file).select(emotion));
  return out;
}

void bind_transfer(py::module_& m) {
  py::class_<PyTransferModel>(m, "TransferModel",
                              "A neutral → emotional transfer: both sides' pipelines and a sequence model "
                              "(iotrbm, lr, ar, mlp, copy_input, zero_velocity).")
      .def(py::init([](const std::string& model, const py::kwargs& kwargs) {
             return PyTransferModel(model, keywords_json(kwargs));
           }),
           py::arg("model") = "iotrbm",
           "model: the kind; keywords: any parameter of describe() (the CLI's flags with underscores).")
      .def_static("describe", [] { return describe(PyTransferModel("iotrbm", nlohmann::json::object()).entries()); },
                  "One dict per parameter: name, default, range, description.")
      .def_property_readonly("kind", [](const PyTransferModel& s) { return s.kind_; }, "the model kind")
      .def_property_readonly("params", [](PyTransferModel& s) { return json_to_data(effective(s.entries())); },
                             "every parameter's value, as a dict")
      .def_property_readonly("fitted", [](const PyTransferModel& s) { return bool(s.fitted_); },
                             "True after fit() or fetrans.load()")
      .def_property_readonly("pair", [](const PyTransferModel& s) {
        const auto f = s.fitted("pair");
        return py::make_tuple(f->from(), f->to());
      }, "(from, to) emotions of the fitted model")
      .def_property_readonly("metadata", [](const PyTransferModel& s) {
        return json_to_data(nlohmann::ordered_json(s.fitted("metadata")->metadata()));
      }, "training facts (pairs, frames, alignment, seconds, corpus, parameters) as a dict")
      .def(
          "fit",
          [](PyTransferModel& s, const py::object& data, const py::object& pair, const py::object& progress,
             const CancelFlag* cancel, int checkpoint_every, const py::object& checkpoint,
             const py::object& resume_from) {
            s.fit(data, pair, progress, cancel, checkpoint_every, checkpoint, resume_from);
            return &s;
          },
          py::arg("corpus"), py::arg("pair") = py::make_tuple("neutral", "happy"), py::arg("progress") = py::none(),
          py::kw_only(), py::arg("cancel") = py::none(), py::arg("checkpoint_every") = 0,
          py::arg("checkpoint") = py::none(), py::arg("resume_from") = py::none(), py::return_value_policy::reference,
          "Prepares the corpus's (from, to) pairs (a Corpus or a folder) and fits; returns self. "
          "progress(dict) sees every IOTRBM epoch; returning False or raising stops training "
          "(an exception is re-raised). IOTRBM only: a CancelFlag set from another thread stops "
          "training after the current minibatch (metadata training_stop: cancelled); checkpoint: "
          "a file written (atomically) every checkpoint_every epochs, from which resume_from "
          "continues to the same model as an uninterrupted fit (same corpus and parameters).")
      .def(
          "transfer",
          [](const PyTransferModel& s, const MotionClip& motion, bool keep_head_motion, std::int64_t seed,
             double intensity) {
            return transfer_with(*s.fitted("transfer"), motion, keep_head_motion, seed, intensity);
          },
          py::arg("motion"), py::kw_only(), py::arg("keep_head_motion") = false, py::arg("seed") = 1,
          py::arg("intensity") = 1.0,
          "The emotional version of a neutral Motion (#frames × #markers × dims, same markers as the "
          "training takes): a Motion of the model's markers, in mm, at the take's fps. intensity "
          "scales the emotional change (0: the stabilised input, 1: the model's output, up to 2).")
      .def(
          "save",
          [](const PyTransferModel& s, const py::object& path) {
            const std::string p = path_string(path);
            const auto model = s.fitted("save");
            py::gil_scoped_release release;
            model->save(p);
          },
          py::arg("path"), "Writes the model file (JSON) atomically; the CLI reads it.")
      .def("to_json", [](const PyTransferModel& s) { return s.fitted("to_json")->to_json().dump(); },
           "the model file's text")
      .def("__repr__", [](const PyTransferModel& s) {
        return "TransferModel('" + s.kind_ + "'" +
               (s.fitted_ ? ", " + s.fitted_->from() + " -> " + s.fitted_->to() : std::string(", not fitted")) + ")";
      })
      .def(py::pickle(
          [](const PyTransferModel& s) {
            return py::make_tuple(s.kind_, s.keywords_.dump(), s.fitted_ ? s.fitted_->to_json().dump() : "");
          },
          [](const py::tuple& t) {
            PyTransferModel s(t[0].cast<std::string>(), nlohmann::json::parse(t[1].cast<std::string>()));
            const auto text = t[2].cast<std::string>();
            if (!text.empty())
              s.fitted_ = std::make_shared<TransferModel>(TransferModel::from_json(nlohmann::json::parse(text), "pickle"));
            return s;
          }));

  py::class_<ModelBank>(m, "ModelBank",
                        "Transfer models from one emotion to several others, one per target emotion, kept "
                        "as one file (fetrans train --pair neutral,all writes one).")
      .def(py::init([](const std::vector<PyTransferModel>& models) {
             ModelBank bank;
             for (const auto& model : models) bank.add(*model.fitted("ModelBank"));
             return bank;
           }),
           py::arg("models") = std::vector<PyTransferModel>(),
           "A bank of fitted TransferModels, all from the same emotion, each to another.")
      .def_static(
          "load",
          [](const py::object& path) {
            const std::string p = path_string(path);
            py::gil_scoped_release release;
            return ModelBank::load(p);
          },
          py::arg("path"), "Reads a bank file, or a plain model file as a bank of one.")
      .def(
          "add", [](ModelBank& bank, const PyTransferModel& model) { bank.add(*model.fitted("ModelBank.add")); },
          py::arg("model"), "Adds a fitted TransferModel (ValueError for another source emotion or a repeated target).")
      .def_property_readonly("from_emotion", [](const ModelBank& b) { return b.from(); },
                             "the emotion every model maps from (empty for an empty bank)")
      .def_property_readonly("emotions", &ModelBank::emotions, "the target emotions, in the order the models were added")
      .def_property_readonly("models", [](const ModelBank& b) {
        py::list out;
        for (const auto& model : b.models()) out.append(PyTransferModel::from_model(model));
        return out;
      }, "the TransferModels (copies)")
      .def_property_readonly("metadata", [](const ModelBank& b) { return json_to_data(nlohmann::ordered_json(b.metadata())); },
                             "facts about the bank as a whole (e.g. not_trained: the emotions left out and why)")
      .def_property_readonly("read_from_model_file", &ModelBank::read_from_model_file,
                             "True when loaded from a plain model file")
      .def(
          "select", [](const ModelBank& b, const std::string& emotion) { return PyTransferModel::from_model(b.select(emotion)); },
          py::arg("emotion") = "",
          "The model to `emotion` (empty: the only model of a bank of one); ValueError naming the bank's "
          "emotions otherwise.")
      .def("__getitem__", [](const ModelBank& b, const std::string& emotion) {
        if (!b.contains(emotion)) throw py::key_error(emotion);
        return PyTransferModel::from_model(b.select(emotion));
      })
      .def("__contains__", &ModelBank::contains)
      .def("__len__", &ModelBank::size)
      .def(
          "transfer",
          [](const ModelBank& b, const MotionClip& motion, const std::string& emotion, bool keep_head_motion,
             std::int64_t seed, double intensity) {
            return transfer_with(b.select(emotion), motion, keep_head_motion, seed, intensity);
          },
          py::arg("motion"), py::arg("emotion") = "", py::kw_only(), py::arg("keep_head_motion") = false,
          py::arg("seed") = 1, py::arg("intensity") = 1.0,
          "TransferModel.transfer with the model to `emotion` (may be left out for a bank of one).")
      .def(
          "save",
          [](const ModelBank& b, const py::object& path) {
            const std::string p = path_string(path);
            py::gil_scoped_release release;
            b.save(p);
          },
          py::arg("path"), "Writes the bank file (JSON, with its checksum) atomically; the CLI reads it.")
      .def("to_json", [](const ModelBank& b) { return b.to_json().dump(); }, "the bank document's text (no checksum)")
      .def("__repr__", [](const ModelBank& b) {
        std::string emotions;
        for (const auto& e : b.emotions()) emotions += (emotions.empty() ? "" : ", ") + e;
        return "ModelBank(" + (b.empty() ? std::string("empty") : b.from() + " -> " + emotions) + ")";
      })
      .def(py::pickle([](const ModelBank& b) { return b.empty() ? std::string() : b.to_json().dump(); },
                      [](const std::string& text) {
                        return text.empty() ? ModelBank() : ModelBank::from_json(nlohmann::json::parse(text), "pickle");
                      }));

  m.def(
      "load", [](const py::object& path) { return load_any(path_string(path)); }, py::arg("path"),
      "Reads a model file (a TransferModel) or a model bank file (a ModelBank), as written by "
      "TransferModel.save, ModelBank.save or `fetrans train`.");

  m.def(
      "evaluate",
      [](const py::object& data, const std::string& models, const py::object& pair, const py::object& report,
         const py::kwargs& kwargs) {
        ModelParams params;
        SplitParams splits;
        EvalParams eval;
        // In the CLI's order (splits, protocol, then the models'), so that "parameters" reads the same.
        std::vector<ParamEntry> entries = param_entries(splits);
        for (auto& e : param_entries(eval)) entries.push_back(std::move(e));
        params.add_entries(entries);
        apply_keywords(entries, keywords_json(kwargs), "evaluate");
        params.models.set_shared();
        const auto [from, to] = pair_of(pair);
        const auto model_list = model_entries(models, params.models);
        const Corpus corpus = corpus_of(data);
        const std::optional<std::string> report_path =
            report.is_none() ? std::nullopt : std::optional(path_string(report));
        nlohmann::ordered_json j;
        {
          py::gil_scoped_release release;
          const PreparedPairs prepared = prepare_pairs(corpus, from, to, params.pipeline, params.align);
          const EvalResult result =
              evaluate(prepared.pairs, prepared.input_side, prepared.output_side, model_list, splits, eval);
          j = results_to_json(result);
          j["corpus"] = corpus.root;
          j["pair"] = {from, to};
          j["pairs"] = prepared.pairs.size();
          j["parameters"] = effective(entries);
          j["aligned_by_labels"] = labelled(prepared);
          j["skipped"] = prepared.skipped;
          if (report_path)
            write_evaluation_report(*report_path, result,
                                    {{"corpus", corpus.root}, {"pair", {from, to}}, {"pairs", prepared.pairs.size()},
                                     {"models", models}, {"parameters", j["parameters"]}},
                                    "fetrans evaluate: " + from + " -> " + to);
        }
        return json_to_data(j);
      },
      py::arg("corpus"), py::arg("models") = "lr,ar,copy_input,zero_velocity",
      py::arg("pair") = py::make_tuple("neutral", "happy"), py::arg("report") = py::none(),
      "The paper's protocol (RMS marker error over random splits, Table I, and under test-time "
      "noise, Table II) on a Corpus or folder, as the dict `fetrans evaluate --json` prints; "
      "report: an HTML file to write, the page of `fetrans evaluate --report`. "
      "Keywords: TransferModel.describe(), SplitParams and the protocol's (given_frames, runs, "
      "noise_levels, noise_targets).");
}

}  // namespace fetrans::python
