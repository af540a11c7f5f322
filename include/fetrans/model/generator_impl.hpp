#pragma once
/// @file generator_impl.hpp
/// Bodies of generator.hpp's templates.

#include <algorithm>
#include <numeric>
#include <string>

#include "fetrans/core/errors.hpp"

namespace fetrans {

namespace detail {

inline constexpr std::uint64_t kGeneratorStream = 21;

inline int effective_runs(const GeneratorParams& p) { return p.deterministic ? 1 : p.runs; }

/// One frame for B chains at once (the loop in generator.hpp's file comment).
/// @param X    B × history_dims(): the chains' history rows (o_{t-1} in the first No columns)
/// @param out  resized to B × No: o_t per chain
/// ws.draws holds the B rows' keys and the seed.
template <class Scalar>
void generate_frames(const Iotrbm<Scalar>& model, const GeneratorParams& params,
                     const Matrix<Scalar>& X, Matrix<Scalar>& out, GenerationWorkspace<Scalar>& ws) {
  const Index no = model.output_dims(), nh = model.hidden_units(), rows = X.rows();
  // Both products of a Gibbs step read Wᵀ (column-major): for one stream they are then
  // matrix-vector products Eigen runs the fast way round (one stream: 22k → 32k frames/s).
  if (ws.Wt.rows() != nh) ws.Wt = model.W().transpose();
  ws.hat.resize(rows, no + nh);
  ws.hat.rowwise() = model.biases().transpose();
  ws.hat.noalias() += X * model.directed().transpose();
  const auto chat = ws.hat.leftCols(no);
  const auto dhat = ws.hat.rightCols(nh);
  if (model.output_order() > 0)
    ws.v = X.leftCols(no);
  else
    ws.v = chat;  // no o_{t-1} in a model without output history
  if (!params.deterministic && params.init_noise > 0)
    ws.draws.add_normal(ws.v, no, params.init_noise, 0);
  for (int step = 1; step <= params.gibbs_steps; ++step) {
    ws.p = dhat;
    ws.p.noalias() += ws.v * ws.Wt.transpose();
    sigmoid_in_place(ws.p);
    if (step == params.gibbs_steps) break;
    if (params.deterministic) {
      ws.v = chat;
      ws.v.noalias() += ws.p * ws.Wt;
    } else {
      ws.draws.bernoulli(ws.p, static_cast<std::uint32_t>(step), ws.h);
      ws.v = chat;
      ws.v.noalias() += ws.h * ws.Wt;
    }
  }
  out = chat;
  out.noalias() += ws.p * ws.Wt;
}

}  // namespace detail

template <class Scalar>
Generator<Scalar>::Generator(const Iotrbm<Scalar>& model, const GeneratorParams& params)
    : model_(model), params_(params) {
  validate(params_);
}

template <class Scalar>
std::vector<Matrix<Scalar>> Generator<Scalar>::generate(
    const std::vector<Matrix<Scalar>>& inputs, const std::vector<Matrix<Scalar>>& initial) const {
  const Index no = model_.output_dims(), t0 = seed_frames();
  const int n_in = model_.input_order(), m_out = model_.output_order();
  if (inputs.size() != initial.size())
    throw ShapeError("Generator::generate: " + std::to_string(inputs.size()) + " input sequences but " +
                     std::to_string(initial.size()) + " initial blocks");
  const Index count = static_cast<Index>(inputs.size());
  for (Index n = 0; n < count; ++n) {
    const auto& in = inputs[static_cast<std::size_t>(n)];
    const auto& init = initial[static_cast<std::size_t>(n)];
    const std::string where = "Generator::generate: sequence " + std::to_string(n);
    if (in.cols() != model_.input_dims())
      throw ShapeError(where + ": the input has " + std::to_string(in.cols()) +
                       " columns, the model expects " + std::to_string(model_.input_dims()));
    if (init.cols() != no || init.rows() < std::min(t0, in.rows()))
      throw ShapeError(where + ": the initial block is " + std::to_string(init.rows()) + " × " +
                       std::to_string(init.cols()) + ", expected at least " +
                       std::to_string(std::min(t0, in.rows())) + " × " + std::to_string(no) +
                       " (max(M, N-1) seed frames)");
    if (!in.allFinite() || !init.topRows(std::min(t0, in.rows())).allFinite())
      throw InvalidArgument(where + ": non-finite input or initial frames");
  }
  const int runs = detail::effective_runs(params_);
  // Longest sequences first, so that the chains still running at time t are a prefix.
  std::vector<Index> order(static_cast<std::size_t>(count));
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return inputs[static_cast<std::size_t>(a)].rows() > inputs[static_cast<std::size_t>(b)].rows();
  });
  // chains[k * runs + r]: run r of the k-th longest sequence.
  std::vector<Matrix<Scalar>> chains(static_cast<std::size_t>(count * runs));
  for (Index k = 0; k < count; ++k) {
    const Index n = order[static_cast<std::size_t>(k)];
    const Index frames = inputs[static_cast<std::size_t>(n)].rows();
    for (int r = 0; r < runs; ++r) {
      auto& chain = chains[static_cast<std::size_t>(k * runs + r)];
      chain.resize(frames, no);
      const Index seeded = std::min(t0, frames);
      chain.topRows(seeded) = initial[static_cast<std::size_t>(n)].topRows(seeded);
    }
  }
  const Index longest = count > 0 ? inputs[static_cast<std::size_t>(order[0])].rows() : 0;
  const auto seed = static_cast<std::uint64_t>(params_.seed);
  Matrix<Scalar> X, out;
  detail::GenerationWorkspace<Scalar> ws;
  ws.draws.set_seed(seed);
  auto& keys = ws.draws.keys();
  Index active = count;
  for (Index t = t0; t < longest; ++t) {
    while (active > 0 && inputs[static_cast<std::size_t>(order[static_cast<std::size_t>(active - 1)])].rows() <= t) --active;
    const Index rows = active * runs;
    X.resize(rows, model_.history_dims());
    keys.resize(static_cast<std::size_t>(rows));
    for (Index k = 0; k < active; ++k) {
      const Index n = order[static_cast<std::size_t>(k)];
      for (int r = 0; r < runs; ++r) {
        const Index i = k * runs + r;
        write_history_row(chains[static_cast<std::size_t>(i)], inputs[static_cast<std::size_t>(n)], t,
                          n_in, m_out, X.row(i));
        keys[static_cast<std::size_t>(i)] =
            stream_id({detail::kGeneratorStream, static_cast<std::uint64_t>(n),
                       static_cast<std::uint64_t>(r), static_cast<std::uint64_t>(t)});
      }
    }
    detail::generate_frames(model_, params_, X, out, ws);
    for (Index i = 0; i < rows; ++i) chains[static_cast<std::size_t>(i)].row(t) = out.row(i);
  }
  std::vector<Matrix<Scalar>> result(static_cast<std::size_t>(count));
  for (Index k = 0; k < count; ++k) {
    auto& mean = result[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
    mean = chains[static_cast<std::size_t>(k * runs)];
    // Average the generated frames only: the seed rows stay exactly as given.
    const Index generated = std::max<Index>(0, mean.rows() - t0);
    for (int r = 1; r < runs; ++r)
      mean.bottomRows(generated) += chains[static_cast<std::size_t>(k * runs + r)].bottomRows(generated);
    if (runs > 1) mean.bottomRows(generated) /= static_cast<Scalar>(runs);
  }
  return result;
}

template <class Scalar>
std::vector<Matrix<Scalar>> Generator<Scalar>::generate(const SequenceSet<Scalar>& data) const {
  std::vector<Matrix<Scalar>> inputs, initial;
  inputs.reserve(static_cast<std::size_t>(data.size()));
  initial.reserve(static_cast<std::size_t>(data.size()));
  for (Index n = 0; n < data.size(); ++n) {
    inputs.push_back(data.input(n));
    initial.push_back(data.output(n).topRows(std::min(seed_frames(), data.frames(n))));
  }
  return generate(inputs, initial);
}

template <class Scalar>
GeneratorStream<Scalar>::GeneratorStream(const Iotrbm<Scalar>& model, const GeneratorParams& params,
                                         const Matrix<Scalar>& initial, std::uint64_t sequence_id)
    : model_(model), params_(params), sequence_id_(sequence_id) {
  validate(params_);
  const Index t0 = seed_frames();
  if (initial.cols() != model_.output_dims() || initial.rows() < t0)
    throw ShapeError("GeneratorStream: the initial block is " + std::to_string(initial.rows()) +
                     " × " + std::to_string(initial.cols()) + ", expected at least " +
                     std::to_string(t0) + " × " + std::to_string(model_.output_dims()) +
                     " (max(M, N-1) seed frames)");
  if (!initial.topRows(t0).allFinite())
    throw InvalidArgument("GeneratorStream: non-finite initial frames");
  initial_ = initial.topRows(t0);
  recent_inputs_ = Matrix<Scalar>::Zero(t0 + 1, model_.input_dims());
  recent_outputs_.assign(static_cast<std::size_t>(detail::effective_runs(params_)),
                         Matrix<Scalar>::Zero(t0 + 1, model_.output_dims()));
}

template <class Scalar>
template <class Derived>
RowVector<Scalar> GeneratorStream<Scalar>::step(const Eigen::MatrixBase<Derived>& input_frame) {
  if (input_frame.size() != model_.input_dims())
    throw ShapeError("GeneratorStream::step: the input frame has " +
                     std::to_string(input_frame.size()) + " values, the model expects " +
                     std::to_string(model_.input_dims()));
  if (!input_frame.allFinite())
    throw InvalidArgument("GeneratorStream::step: non-finite input at frame " + std::to_string(t_));
  const Index t0 = seed_frames(), last = t0;
  const int runs = static_cast<int>(recent_outputs_.size());
  // Slide the windows by one frame; row `last` becomes frame t.
  auto slide = [last](Matrix<Scalar>& m) {
    for (Index r = 0; r < last; ++r) m.row(r) = m.row(r + 1);
  };
  slide(recent_inputs_);
  recent_inputs_.row(last) = input_frame.template cast<Scalar>();
  for (auto& m : recent_outputs_) slide(m);
  RowVector<Scalar> result;
  if (t_ < t0) {
    result = initial_.row(t_);
    for (auto& m : recent_outputs_) m.row(last) = result;
  } else {
    X_.resize(runs, model_.history_dims());
    ws_.draws.set_seed(static_cast<std::uint64_t>(params_.seed));
    auto& keys = ws_.draws.keys();
    keys.resize(static_cast<std::size_t>(runs));
    for (int r = 0; r < runs; ++r) {
      write_history_row(recent_outputs_[static_cast<std::size_t>(r)], recent_inputs_, last,
                        model_.input_order(), model_.output_order(), X_.row(r));
      keys[static_cast<std::size_t>(r)] =
          stream_id({detail::kGeneratorStream, sequence_id_, static_cast<std::uint64_t>(r),
                     static_cast<std::uint64_t>(t_)});
    }
    detail::generate_frames(model_, params_, X_, out_, ws_);
    for (int r = 0; r < runs; ++r) recent_outputs_[static_cast<std::size_t>(r)].row(last) = out_.row(r);
    // Sum the runs in the order Generator::generate does.
    result = out_.row(0);
    for (int r = 1; r < runs; ++r) result += out_.row(r);
    if (runs > 1) result /= static_cast<Scalar>(runs);
  }
  ++t_;
  return result;
}

template <class Scalar>
RowVector<Scalar> GeneratorStream<Scalar>::step() {
  return step(RowVector<Scalar>(0));
}

}  // namespace fetrans
