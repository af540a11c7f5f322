#pragma once
/// @file generator.hpp
/// Online generation of an output sequence from an input sequence (the paper's section V-B,
/// MODEL.md section 3): for each frame t ≥ max(M, N − 1), with the dynamic biases fixed by the
/// last M outputs (generated ones once available) and the input window,
///
///     v = o_{t-1} + init_noise · ε
///     repeat G times: p = sigmoid(d̂ + Wᵀv); h ~ Bernoulli(p); v = ĉ + W h
///     o_t = ĉ + W p                       (the last step is mean-field: h is not sampled)
///
/// Deterministic mode uses h = p at every step and no initial noise (runs is then 1); otherwise
/// `runs` independent chains are averaged. Many sequences are generated together: one GEMM per
/// Gibbs step for all of them.
///
/// Seeding. Each sequence starts from its first max(M, N − 1) output frames. The evaluation
/// protocol uses the true ones (generate(const SequenceSet&)). Outside evaluation no true output
/// frames exist: the caller supplies an initial block, e.g. the LR baseline's prediction of the
/// first frames from the input (the transfer pipeline does this).
///
/// Random numbers: frame t of run r of sequence n draws from the stream (seed, {tag, n, r, t})
/// of row_draws.hpp: No normals for the initial noise (draw 0), then Nh uniforms per sampled
/// Gibbs step s (draw s). Results do not
/// depend on how sequences are batched, up to the rounding of differently sized products.

#include <cstdint>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/model/iotrbm.hpp"
#include "fetrans/model/row_draws.hpp"
#include "fetrans/model/sequences.hpp"

namespace fetrans {

struct GeneratorParams {
  int gibbs_steps;
  double init_noise;
  bool deterministic;
  int runs;
  std::int64_t seed;
  FETRANS_PARAMS(GeneratorParams)
  template <class V>
  void visit(V&& v) {
    v(param("gibbs_steps", gibbs_steps, 30).min(1).max(100000)
          .help("Gibbs steps G per generated frame (the last one mean-field)"));
    v(param("init_noise", init_noise, 0.01).min(0.0)
          .help("std of the noise added to o_{t-1} to start each frame's chain (normalised units)"));
    v(param("deterministic", deterministic, false)
          .help("mean-field at every step (h = p), no initial noise, one run"));
    v(param("runs", runs, 1).min(1).max(100000)
          .help("independent stochastic runs averaged into the output"));
    v(param("seed", seed, std::int64_t{1}).help("seed of every random draw"));
  }
};

namespace detail {
/// Scratch of one generation step, kept between frames. draws: row i's stream is
/// (seed, {21, n, r, t}); draw 0 the initial noise, draw s the hidden sample of Gibbs step s.
template <class Scalar>
struct GenerationWorkspace {
  Matrix<Scalar> Wt;  // the model's Wᵀ, Nh × No
  Matrix<Scalar> hat, v, p, h;
  RowDraws draws;
};
}  // namespace detail

/// Generates whole sequences, many at once.
template <class Scalar>
class Generator {
 public:
  /// Keeps a copy of the model. Validates the parameters.
  Generator(const Iotrbm<Scalar>& model, const GeneratorParams& params);

  /// Output frames each sequence starts from: max(M, N − 1).
  Index seed_frames() const { return first_valid_time(model_.input_order(), model_.output_order()); }

  /// @param inputs   per sequence, #frames × Ns (Ns = 0 for a TRBM: only #frames matters)
  /// @param initial  per sequence, ≥ seed_frames() × No: its first seed_frames() rows seed the
  ///                 output history
  /// @return per sequence, #frames × No: the seed rows, then the generated frames
  std::vector<Matrix<Scalar>> generate(const std::vector<Matrix<Scalar>>& inputs,
                                       const std::vector<Matrix<Scalar>>& initial) const;

  /// The evaluation protocol: every sequence of `data` seeded by its first seed_frames() true
  /// output frames.
  std::vector<Matrix<Scalar>> generate(const SequenceSet<Scalar>& data) const;

  const Iotrbm<Scalar>& model() const { return model_; }
  const GeneratorParams& params() const { return params_; }

 private:
  Iotrbm<Scalar> model_;
  GeneratorParams params_;
};

/// Frame-by-frame generation for live use: step(s_t) returns o_t. The first seed_frames() calls
/// return the initial block's rows (and record the inputs); later calls generate. The outputs
/// equal Generator::generate for one sequence with the same sequence id.
template <class Scalar>
class GeneratorStream {
 public:
  /// @param initial      ≥ seed_frames() × No: the first output frames
  /// @param sequence_id  the n of the random streams (Generator uses the sequence's index)
  GeneratorStream(const Iotrbm<Scalar>& model, const GeneratorParams& params,
                  const Matrix<Scalar>& initial, std::uint64_t sequence_id = 0);

  /// @param input_frame  1 × Ns, s_t   @return 1 × No, o_t
  template <class Derived>
  RowVector<Scalar> step(const Eigen::MatrixBase<Derived>& input_frame);
  /// step() for a model without input (TRBM).
  RowVector<Scalar> step();

  /// The index t of the next frame step() returns.
  Index time() const { return t_; }
  Index seed_frames() const { return first_valid_time(model_.input_order(), model_.output_order()); }

 private:
  Iotrbm<Scalar> model_;
  GeneratorParams params_;
  Matrix<Scalar> initial_;
  std::uint64_t sequence_id_;
  Index t_ = 0;
  // The last seed_frames() + 1 frames, oldest first; the last row is frame t.
  Matrix<Scalar> recent_inputs_;
  std::vector<Matrix<Scalar>> recent_outputs_;  // one per run
  Matrix<Scalar> X_, out_;
  detail::GenerationWorkspace<Scalar> ws_;
};

}  // namespace fetrans

#include "fetrans/model/generator_impl.hpp"
