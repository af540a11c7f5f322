// The IOTRBM for people building their own pipeline (double precision): Iotrbm with its weights
// as writable NumPy views, CdTrainer (CD-k with a progress callback that may cancel), Generator
// and the frame-by-frame GeneratorStream, and history_rows() to build the model's input rows.
// One row per frame everywhere, as in C++ (sequences.hpp gives the history layout).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <atomic>
#include <exception>
#include <vector>

#include "bindings.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/model/generator.hpp"
#include "fetrans/model/iotrbm_model.hpp"
#include "params.hpp"
#include "progress.hpp"

namespace fetrans::python {

ProgressCallback python_progress(const py::object& progress, std::exception_ptr& error) {
  if (progress.is_none()) return {};
  const py::handle callback = progress;
  return [callback, &error](const TrainingProgress& p) {
    py::gil_scoped_acquire acquire;
    try {
      py::dict d;
      d["epoch"] = p.epoch, d["epochs"] = p.epochs, d["reconstruction_error"] = p.reconstruction_error;
      d["validation_rms"] = p.validation_rms, d["elapsed_seconds"] = p.elapsed_seconds;
      d["eta_seconds"] = p.eta_seconds;
      const py::object r = callback(d);
      return r.is_none() || r.cast<bool>();
    } catch (...) {  // cancels training; the caller re-raises it
      error = std::current_exception();
      return false;
    }
  };
}

namespace {

using Model = Iotrbm<double>;

/// A float64 2-D array as a matrix; ShapeError naming `where` otherwise.
MatrixXd matrix_of(const py::handle& value, const std::string& where) {
  const auto a = py::array_t<double, py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2)
    throw ShapeError(where + ": expected a 2-D array (#frames × #dims, one row per frame)");
  return a.cast<MatrixXd>();
}

/// One array (one sequence) or a sequence of arrays, as matrices.
std::vector<MatrixXd> matrices_of(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::array>(value)) return {matrix_of(value, where)};
  std::vector<MatrixXd> out;
  for (const auto& item : value) out.push_back(matrix_of(item, where + " [" + std::to_string(out.size()) + "]"));
  return out;
}

/// Aligned sequences: inputs None means no input (the TRBM case, Ns = 0).
SequenceSet<double> sequence_set(const py::object& inputs, const py::object& outputs) {
  auto out = matrices_of(outputs, "outputs");
  if (out.empty()) throw InvalidArgument("outputs: no sequences");
  std::vector<MatrixXd> in;
  if (inputs.is_none()) {
    for (const auto& o : out) in.emplace_back(o.rows(), 0);
  } else {
    in = matrices_of(inputs, "inputs");
    if (in.size() != out.size())
      throw ShapeError(std::to_string(in.size()) + " input sequences but " + std::to_string(out.size()) +
                       " output sequences");
  }
  SequenceSet<double> set(in.front().cols(), out.front().cols());
  for (std::size_t n = 0; n < out.size(); ++n) set.add(std::move(in[n]), std::move(out[n]));
  return set;
}

/// A writable NumPy view of a block of the model's storage; `owner` (the Python Iotrbm) stays
/// alive as long as the view. The storage never moves: setters copy into it.
template <class Block>
py::array matrix_view(Block&& block, const py::handle& owner) {
  constexpr auto s = static_cast<py::ssize_t>(sizeof(double));
  return py::array_t<double>({block.rows(), block.cols()}, {s * block.innerStride(), s * block.outerStride()},
                             block.data(), owner);
}

template <class Segment>
py::array vector_view(Segment&& segment, const py::handle& owner) {
  constexpr auto s = static_cast<py::ssize_t>(sizeof(double));
  return py::array_t<double>({segment.size()}, {s * segment.innerStride()}, segment.data(), owner);
}

template <class Block>
void assign(const char* name, Block&& block, const Eigen::Ref<const MatrixXd>& value) {
  if (value.rows() != block.rows() || value.cols() != block.cols())
    throw ShapeError(std::string("Iotrbm.") + name + ": expected a " + std::to_string(block.rows()) + " × " +
                     std::to_string(block.cols()) + " array, got " + std::to_string(value.rows()) + " × " +
                     std::to_string(value.cols()));
  block = value;
}

template <class Segment>
void assign_vector(const char* name, Segment&& segment, const Eigen::Ref<const VectorXd>& value) {
  if (value.size() != segment.size())
    throw ShapeError(std::string("Iotrbm.") + name + ": expected " + std::to_string(segment.size()) +
                     " values, got " + std::to_string(value.size()));
  segment = value;
}

/// Sets the keywords on whichever of the two parameter sets declares them.
template <class A, class B>
void set_either(A& a, B& b, const py::kwargs& kwargs, const std::string& where) {
  std::vector<ParamEntry> entries = param_entries(a);
  for (auto& e : param_entries(b)) entries.push_back(std::move(e));
  for (const auto& [key, value] : kwargs) {
    const auto name = py::cast<std::string>(key);
    auto e = std::find_if(entries.begin(), entries.end(), [&](const ParamEntry& x) { return x.name == name; });
    if (e == entries.end()) throw InvalidArgument(where + ": unknown parameter '" + name + "'");
    e->set_json(scalar_to_json(value, name));
  }
  validate(a);
  validate(b);
}

py::list matrix_list(const std::vector<MatrixXd>& ms) {
  py::list out;
  for (const auto& m : ms) out.append(py::cast(m));
  return out;
}

void bind_iotrbm(py::module_& m) {
  bind_params<IotrbmParams>(m, "IotrbmParams", "The IOTRBM's own hyperparameters (the trainer's are CdParams).");
  bind_params<CdParams>(m, "CdParams", "Contrastive-divergence training (see CdTrainer).");
  bind_params<GeneratorParams>(m, "GeneratorParams", "Online generation (see Generator).");

  py::class_<Model> cls(m, "Iotrbm",
                        "The Input-Output Temporal RBM (unit-variance Gaussian outputs, binary hidden "
                        "units); input_dims = 0 is the input-free TRBM. Weights are writable NumPy views. "
                        "max_exact_hidden: the largest Nh whose 2^Nh states log_likelihood() and "
                        "sample_exact() enumerate.");
  cls.def(py::init([](Index input_dims, Index output_dims, const py::object& params, const py::kwargs& kwargs) {
            return Model(params_from<IotrbmParams>(params, kwargs), input_dims, output_dims);
          }),
          py::arg("input_dims"), py::arg("output_dims"), py::arg("params") = py::none(),
          "A model with every weight and bias zero. input_dims: Ns (0: TRBM); output_dims: No; "
          "params: an IotrbmParams, keywords (hidden_units, input_order, output_order) override it.")
      .def_property_readonly("params", [](const Model& s) { return s.params(); }, "the IotrbmParams (a copy)")
      .def_property_readonly("input_dims", &Model::input_dims, "Ns")
      .def_property_readonly("output_dims", &Model::output_dims, "No")
      .def_property_readonly("hidden_units", &Model::hidden_units, "Nh")
      .def_property_readonly("input_order", &Model::input_order, "N: the input window s_t … s_{t-N+1}")
      .def_property_readonly("output_order", &Model::output_order, "M: the output history o_{t-1} … o_{t-M}")
      .def_property_readonly("history_dims", &Model::history_dims, "columns of a history row: M·No + N·Ns");
  // A plain class attribute (a static property would have no docstring to show).
  cls.attr("max_exact_hidden") = py::int_(Model::kMaxExactHidden);

  // The weights: views into the model (writing to them changes it), assignment copies in.
#define FETRANS_WEIGHT(name, doc)                                                                 \
  cls.def_property(                                                                               \
      #name, [](const py::object& self) { return matrix_view(self.cast<Model&>().name(), self); }, \
      [](Model& self, const Eigen::Ref<const MatrixXd>& v) { assign(#name, self.name(), v); }, doc)
#define FETRANS_BIAS(name, doc)                                                                   \
  cls.def_property(                                                                               \
      #name, [](const py::object& self) { return vector_view(self.cast<Model&>().name(), self); }, \
      [](Model& self, const Eigen::Ref<const VectorXd>& v) { assign_vector(#name, self.name(), v); }, doc)
  FETRANS_WEIGHT(W, "No × Nh: the undirected output-hidden weights");
  FETRANS_WEIGHT(C, "No × M·No: output history → outputs (newest lag first)");
  FETRANS_WEIGHT(P, "No × N·Ns: input window → outputs (s_t first)");
  FETRANS_WEIGHT(D, "Nh × M·No: output history → hidden");
  FETRANS_WEIGHT(Q, "Nh × N·Ns: input window → hidden");
  FETRANS_BIAS(c, "No: the static output biases");
  FETRANS_BIAS(d, "Nh: the static hidden biases");
#undef FETRANS_WEIGHT
#undef FETRANS_BIAS

  using RefM = const Eigen::Ref<const MatrixXd>&;
  cls.def(
         "dynamic_biases",
         [](const Model& self, RefM X) {
           py::gil_scoped_release release;
           return self.dynamic_biases(X);
         },
         py::arg("X"),
         "[ĉ | d̂] = [c + C x_o + P x_s | d + D x_o + Q x_s] (eqs. 8, 9): X #frames × history_dims → "
         "#frames × (No + Nh).")
      .def(
          "hidden_probabilities",
          [](const Model& self, RefM O, RefM dhat) {
            py::gil_scoped_release release;
            return self.hidden_probabilities(O, dhat);
          },
          py::arg("O"), py::arg("dhat"),
          "p(h_j = 1 | o) = sigmoid(d̂_j + Σ_i W_ij o_i) (eq. 12): O #frames × No, dhat #frames × Nh → #frames × Nh.")
      .def(
          "output_means",
          [](const Model& self, RefM H, RefM chat) {
            py::gil_scoped_release release;
            return self.output_means(H, chat);
          },
          py::arg("H"), py::arg("chat"),
          "The mean ĉ + W h of p(o | h) (eq. 13): H #frames × Nh, chat #frames × No → #frames × No.")
      .def(
          "free_energy",
          [](const Model& self, RefM O, RefM X) {
            py::gil_scoped_release release;
            return self.free_energy(O, X);
          },
          py::arg("O"), py::arg("X"),
          "F(o) = ½‖o − ĉ‖² − Σ_j softplus(d̂_j + (Wᵀo)_j) per frame: O #frames × No, X #frames × history_dims.")
      .def(
          "log_likelihood",
          [](const Model& self, RefM O, RefM X) {
            py::gil_scoped_release release;
            return self.log_likelihood(O, X);
          },
          py::arg("O"), py::arg("X"),
          "The exact log p(o_t | history) (eq. 10) per frame, summed over the 2^Nh hidden states "
          "(Nh ≤ max_exact_hidden).")
      .def(
          "sample_exact",
          [](const Model& self, RefM X, std::uint64_t seed) {
            py::gil_scoped_release release;
            std::vector<RandomStream> streams;
            streams.reserve(static_cast<std::size_t>(X.rows()));
            for (Index i = 0; i < X.rows(); ++i) streams.emplace_back(seed, std::initializer_list<std::uint64_t>{std::uint64_t(i)});
            return self.sample_exact(X, streams);
          },
          py::arg("X"), py::arg("seed") = 1,
          "Exact draws o_t ~ p(o_t | history) (Nh ≤ max_exact_hidden): X #frames × history_dims → "
          "#frames × No; row i draws from the stream (seed, i).")
      .def("first_non_finite",
           [](const Model& self) -> py::object {
             const char* name = self.first_non_finite();
             return name ? py::object(py::str(name)) : py::object(py::none());
           },
           "The name of the first parameter holding a non-finite value, or None.")
      .def("to_json", [](const Model& self) { return self.to_json().dump(); },
           "The parameters and weights as JSON text (doubles that read back exactly).")
      .def_static("from_json", [](const std::string& text) { return Model::from_json(nlohmann::json::parse(text)); },
                  py::arg("text"), "Reads what to_json() wrote.")
      .def("copy", [](const Model& self) { return Model(self); }, "An independent copy.")
      .def("__repr__", [](const Model& self) {
        return "Iotrbm(input_dims=" + std::to_string(self.input_dims()) + ", output_dims=" +
               std::to_string(self.output_dims()) + ", " + params_repr(self.params()) + ")";
      })
      .def(py::pickle([](const Model& self) { return self.to_json().dump(); },
                      [](const std::string& text) { return Model::from_json(nlohmann::json::parse(text)); }));

  m.def(
      "history_rows",
      [](const py::object& inputs, const py::object& outputs, int input_order, int output_order) {
        const SequenceSet<double> data = sequence_set(inputs, outputs);
        const auto frames = valid_frames(data, input_order, output_order);
        MatrixXd O, X;
        gather_frames(data, frames.data(), static_cast<Index>(frames.size()), input_order, output_order, O, X);
        return py::make_tuple(O, X);
      },
      py::arg("inputs"), py::arg("outputs"), py::arg("input_order"), py::arg("output_order"),
      "The valid target frames (t ≥ max(M, N − 1)) of aligned sequences: (O, X) with O "
      "#frames × No the outputs o_t and X #frames × (M·No + N·Ns) the history rows "
      "[o_{t-1} … o_{t-M} | s_t … s_{t-N+1}]. inputs/outputs: one #frames × Ns / #frames × No "
      "array each, or lists of them; inputs None for a TRBM.");
}

void bind_trainer(py::module_& m) {
  using Result = TrainingResult<double>;
  using Checkpoint = TrainingCheckpoint<double>;

  py::class_<CancelFlag>(m, "CancelFlag",
                         "Set it (from any thread) to stop a CdTrainer.train after its current "
                         "minibatch, as threading.Event's set() / is_set() / clear().")
      .def(py::init<>())
      .def("set", [](CancelFlag& f) { f.flag = true; }, "asks the training to stop")
      .def("is_set", [](const CancelFlag& f) { return f.flag.load(); }, "True once set()")
      .def("clear", [](CancelFlag& f) { f.flag = false; }, "for another training");

  py::class_<Checkpoint>(m, "TrainingCheckpoint",
                         "Everything needed to continue a training run exactly where it stopped, "
                         "taken after an epoch.")
      .def_readonly("epoch", &Checkpoint::epoch, "1-based, the epoch just finished")
      .def_readonly("model", &Checkpoint::model, "the Iotrbm after epoch")
      .def_readonly("best_model", &Checkpoint::best_model, "the best validation epoch's Iotrbm (the last without validation)")
      .def_readonly("best_epoch", &Checkpoint::best_epoch, "1-based epoch of best_model")
      .def_readonly("reconstruction_error", &Checkpoint::reconstruction_error, "per epoch")
      .def_readonly("validation_rms", &Checkpoint::validation_rms, "per epoch (empty without validation)")
      .def_readonly("elapsed_seconds", &Checkpoint::elapsed_seconds, "training time so far")
      .def_property_readonly("params", [](const Checkpoint& c) { return c.params; }, "the trainer's CdParams (a copy)")
      .def("to_json", [](const Checkpoint& c) { return c.to_json().dump(); },
           "as JSON text (format fetrans-training-checkpoint; every number reads back exactly)")
      .def_static("from_json", [](const std::string& text) { return Checkpoint::from_json(nlohmann::json::parse(text)); },
                  py::arg("text"), "reads what to_json() wrote")
      .def("__repr__", [](const Checkpoint& c) { return "TrainingCheckpoint(epoch " + std::to_string(c.epoch) + ")"; })
      .def(py::pickle([](const Checkpoint& c) { return c.to_json().dump(); },
                      [](const std::string& text) { return Checkpoint::from_json(nlohmann::json::parse(text)); }));
  py::class_<Result>(m, "TrainingResult", "What CdTrainer.train returns.")
      .def_readonly("model", &Result::model, "the best validation epoch's Iotrbm, or the last one without validation")
      .def_readonly("epochs_run", &Result::epochs_run, "epochs trained")
      .def_readonly("best_epoch", &Result::best_epoch, "1-based epoch of model")
      .def_readonly("reconstruction_error", &Result::reconstruction_error, "per epoch: RMS of O − O⁻")
      .def_readonly("validation_rms", &Result::validation_rms, "per epoch (empty without validation)")
      .def_property_readonly("stop", [](const Result& r) { return stop_reason_name(r.stop); },
                             "completed, early_stopped or cancelled")
      .def("__repr__", [](const Result& r) {
        return "TrainingResult(" + std::to_string(r.epochs_run) + " epochs, best " + std::to_string(r.best_epoch) +
               ", " + stop_reason_name(r.stop) + ")";
      });

  py::class_<CdTrainer<double>>(m, "CdTrainer",
                                "Trains an Iotrbm by contrastive divergence (CD-k), parallel over the "
                                "minibatch; for a seed the result does not depend on the thread count.")
      .def(py::init([](const py::object& model_params, const py::object& params, const py::kwargs& kwargs) {
             IotrbmParams mp = model_params.is_none() ? IotrbmParams() : model_params.cast<IotrbmParams>();
             CdParams cp = params.is_none() ? CdParams() : params.cast<CdParams>();
             set_either(mp, cp, kwargs, "CdTrainer");
             return CdTrainer<double>(mp, cp);
           }),
           py::arg("model_params") = py::none(), py::arg("params") = py::none(),
           "model_params: an IotrbmParams; params: a CdParams; keywords of either override them.")
      .def_property_readonly("model_params", [](const CdTrainer<double>& s) { return s.model_params(); },
                             "the IotrbmParams (a copy)")
      .def_property_readonly("params", [](const CdTrainer<double>& s) { return s.params(); }, "the CdParams (a copy)")
      .def(
          "train",
          [](const CdTrainer<double>& self, const py::object& inputs, const py::object& outputs,
             const py::object& progress, int checkpoint_every, const py::object& checkpoint,
             const Checkpoint* resume_from, const CancelFlag* cancel) {
            const SequenceSet<double> data = sequence_set(inputs, outputs);
            std::exception_ptr callback_error, train_error;
            TrainingHooks<double> hooks;
            hooks.progress = python_progress(progress, callback_error);
            hooks.checkpoint_every = checkpoint_every;
            if (!checkpoint.is_none()) {
              const py::handle sink = checkpoint;  // alive for the call, like progress
              hooks.checkpoint = [sink, &callback_error](const Checkpoint& c) {
                py::gil_scoped_acquire acquire;
                try {
                  sink(c);
                } catch (...) {
                  callback_error = std::current_exception();
                  throw Error("CdTrainer.train: the checkpoint callback raised");  // stops training
                }
              };
            }
            hooks.resume_from = resume_from;
            hooks.cancel = cancel ? &cancel->flag : nullptr;
            std::optional<Result> result;
            {
              py::gil_scoped_release release;
              try {
                result = self.train(data, hooks);
              } catch (...) {
                train_error = std::current_exception();
              }
            }
            if (callback_error) std::rethrow_exception(callback_error);
            if (train_error) std::rethrow_exception(train_error);
            return std::move(*result);
          },
          py::arg("inputs"), py::arg("outputs"), py::arg("progress") = py::none(), py::kw_only(),
          py::arg("checkpoint_every") = 0, py::arg("checkpoint") = py::none(), py::arg("resume_from") = py::none(),
          py::arg("cancel") = py::none(),
          "Trains on aligned sequences: inputs (#frames × Ns each; None for a TRBM) and outputs "
          "(#frames × No each), one array or a list of them. progress(dict) is called after each "
          "epoch (epoch, epochs, reconstruction_error, validation_rms, elapsed_seconds, "
          "eta_seconds); returning False stops training (stop == 'cancelled'); an exception stops "
          "it and is re-raised. checkpoint(TrainingCheckpoint) is called after every "
          "checkpoint_every epochs; resume_from continues a checkpoint's run (the same model, bit "
          "for bit, as the run never interrupted); a CancelFlag set from another thread stops "
          "training after the current minibatch. NumericalError (RuntimeError) when training "
          "diverges.");
}

void bind_generator(py::module_& m) {
  using Gen = Generator<double>;
  using Stream = GeneratorStream<double>;

  py::class_<Stream>(m, "GeneratorStream",
                     "Frame-by-frame generation for live use: step(s_t) returns o_t; equal to "
                     "Generator.generate for one sequence with the same sequence_id.")
      .def(py::init([](const Model& model, const Eigen::Ref<const MatrixXd>& initial, std::uint64_t sequence_id,
                       const py::object& params, const py::kwargs& kwargs) {
             return Stream(model, params_from<GeneratorParams>(params, kwargs), initial, sequence_id);
           }),
           py::arg("model"), py::arg("initial"), py::arg("sequence_id") = 0, py::arg("params") = py::none(),
           "initial: ≥ seed_frames × No, the first output frames; sequence_id: the n of the random "
           "streams; params: a GeneratorParams, keywords override it.")
      .def(
          "step",
          [](Stream& self, const std::optional<RowVectorXd>& input_frame) {
            py::gil_scoped_release release;
            return input_frame ? self.step(*input_frame) : self.step();
          },
          py::arg("input_frame") = py::none(),
          "s_t (Ns values; None for a TRBM) → o_t (No values). The first seed_frames calls return "
          "the initial rows.")
      .def_property_readonly("time", &Stream::time, "the index t of the frame the next step() returns")
      .def_property_readonly("seed_frames", &Stream::seed_frames, "max(M, N − 1)");

  py::class_<Gen>(m, "Generator",
                  "Online generation of output sequences from input sequences (MODEL.md section 3), "
                  "many sequences at once.")
      .def(py::init([](const Model& model, const py::object& params, const py::kwargs& kwargs) {
             return Gen(model, params_from<GeneratorParams>(params, kwargs));
           }),
           py::arg("model"), py::arg("params") = py::none(),
           "Keeps a copy of the model; params: a GeneratorParams (gibbs_steps, init_noise, "
           "deterministic, runs, seed), keywords override it.")
      .def_property_readonly("seed_frames", &Gen::seed_frames, "output frames each sequence starts from: max(M, N − 1)")
      .def_property_readonly("model", [](const Gen& s) { return s.model(); }, "the Iotrbm (a copy)")
      .def_property_readonly("params", [](const Gen& s) { return s.params(); }, "the GeneratorParams (a copy)")
      .def(
          "generate",
          [](const Gen& self, const py::object& inputs, const py::object& initial) -> py::object {
            const bool one = py::isinstance<py::array>(inputs);
            const auto in = matrices_of(inputs, "inputs");
            const auto init = matrices_of(initial, "initial");
            std::vector<MatrixXd> out;
            {
              py::gil_scoped_release release;
              out = self.generate(in, init);
            }
            if (one && out.size() == 1) return py::cast(std::move(out.front()));
            return matrix_list(out);
          },
          py::arg("inputs"), py::arg("initial"),
          "inputs: #frames × Ns per sequence (for a TRBM, #frames × 0); initial: ≥ seed_frames × No "
          "per sequence, whose first seed_frames rows seed the output history. One array each, or "
          "lists. Returns #frames × No per sequence (the seed rows, then the generated frames): an "
          "array for an array, a list for a list.")
      .def(
          "stream",
          [](const Gen& self, const Eigen::Ref<const MatrixXd>& initial, std::uint64_t sequence_id) {
            return Stream(self.model(), self.params(), initial, sequence_id);
          },
          py::arg("initial"), py::arg("sequence_id") = 0,
          "A GeneratorStream of this model and parameters (sequence_id n gives the outputs of "
          "sequence n of generate()).");
}

}  // namespace

void bind_model(py::module_& m) {
  bind_iotrbm(m);
  bind_trainer(m);
  bind_generator(m);
}

}  // namespace fetrans::python
