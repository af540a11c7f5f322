#pragma once
/// @file cd_trainer_impl.hpp
/// Bodies of cd_trainer.hpp's templates.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <utility>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/model/row_draws.hpp"

namespace fetrans {

namespace detail {

/// Stream tags: the first identifier of every RandomStream the trainer opens.
enum CdStreamTag : std::uint64_t { kCdInit = 1, kCdSplit = 2, kCdShuffle = 3, kCdRow = 4 };

/// Calls first(i) for i in [0, count1), then, once every call has returned, second(j) for j in
/// [0, count2): both on `threads` threads (static schedules) inside one parallel region, so that
/// a minibatch costs one fork and one barrier. Once a call throws, the calls not yet started are
/// skipped, and the first exception is rethrown after the region. Even a one-thread run happens inside a parallel region whose
/// nthreads-var is 1: Eigen would otherwise split a chunk's products over all cores when
/// threads == 1 but not inside a team, and its GEMM partition, hence its rounding, would then
/// depend on the thread count.
template <class First, class Second>
void two_phases(int threads, Index count1, First&& first, Index count2, Second&& second) {
#if defined(_OPENMP)
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto guarded = [&](auto& body, Index i) {
    if (failed.load(std::memory_order_relaxed)) return;
    try {
      body(i);
    } catch (...) {
#pragma omp critical(fetrans_two_phases)
      if (!error) error = std::current_exception();
      failed.store(true, std::memory_order_relaxed);
    }
  };
#pragma omp parallel num_threads(threads)
  {
    omp_set_num_threads(1);
#pragma omp for schedule(static)
    for (Index i = 0; i < count1; ++i) guarded(first, i);
    // (the implicit barrier of this loop orders the phases)
#pragma omp for schedule(static)
    for (Index j = 0; j < count2; ++j) guarded(second, j);
  }
  if (error) std::rethrow_exception(error);
#else
  (void)threads;
  for (Index i = 0; i < count1; ++i) first(i);
  for (Index j = 0; j < count2; ++j) second(j);
#endif
}

/// Everything one chunk of a minibatch needs, allocated once per training run.
template <class Scalar>
struct CdChunk {
  RowMajorMatrix<Scalar> O, X;  // gathered frame by frame
  Matrix<Scalar> hat, h_pos, h_sample, o_neg, h_neg, delta;
  RowDraws draws;  // row i: stream (seed, {kCdRow, epoch, batch, row}); draw 0 the history
                   // noise, draw 1 the positive phase's hidden sample, draw s + 1 step s's
  IotrbmGradient<Scalar> grad;
  double squared_error = 0.0;
};

/// One CD-k pass over `count` frames (MODEL.md section 2, steps 1-5), leaving the summed
/// statistics in chunk.grad and Σ‖O − O⁻‖² in chunk.squared_error.
/// @param first_row  the chunk's first row in the minibatch (keys the rows' random streams)
template <class Scalar>
void cd_chunk(const Iotrbm<Scalar>& model, const CdParams& params, const FrameTable<Scalar>& data,
              const FrameIndex* frames, Index count, std::uint64_t epoch, std::uint64_t batch,
              Index first_row, CdChunk<Scalar>& ws) {
  const Index no = model.output_dims(), nh = model.hidden_units();
  const Index noisy_cols = model.output_order() * no;
  gather_frames(data, frames, count, model.input_order(), model.output_order(), ws.O, ws.X);
  ws.draws.set_seed(static_cast<std::uint64_t>(params.seed));
  auto& keys = ws.draws.keys();
  keys.resize(static_cast<std::size_t>(count));
  for (Index i = 0; i < count; ++i)
    keys[static_cast<std::size_t>(i)] =
        stream_id({kCdRow, epoch, batch, static_cast<std::uint64_t>(first_row + i)});
  // 1. Noise on the output history only; the same noisy X serves both phases.
  if (params.history_noise > 0) ws.draws.add_normal(ws.X, noisy_cols, params.history_noise, 0);
  // 2. [Ĉ | D̂] = [c | d] + X Aᵀ.
  ws.hat.resize(count, no + nh);
  ws.hat.rowwise() = model.biases().transpose();
  ws.hat.noalias() += ws.X * model.directed().transpose();
  const auto chat = ws.hat.leftCols(no);
  const auto dhat = ws.hat.rightCols(nh);
  // 3. Positive phase.
  ws.h_pos = dhat;
  ws.h_pos.noalias() += ws.O * model.W();
  sigmoid_in_place(ws.h_pos);
  ws.draws.bernoulli(ws.h_pos, 1, ws.h_sample);
  // 4. k steps with the Gaussian mean as the reconstruction.
  for (int step = 1; step <= params.cd_steps; ++step) {
    ws.o_neg = chat;
    ws.o_neg.noalias() += ws.h_sample * model.W().transpose();
    ws.h_neg = dhat;
    ws.h_neg.noalias() += ws.o_neg * model.W();
    sigmoid_in_place(ws.h_neg);
    if (step < params.cd_steps)
      ws.draws.bernoulli(ws.h_neg, static_cast<std::uint32_t>(step + 1), ws.h_sample);
  }
  // 5. Sums of the statistics (divided by the batch size by the caller).
  ws.delta.resize(count, no + nh);
  ws.delta.leftCols(no) = ws.O - ws.o_neg;
  ws.delta.rightCols(nh) = ws.h_pos - ws.h_neg;
  ws.grad.W.noalias() = ws.O.transpose() * ws.h_pos;
  ws.grad.W.noalias() -= ws.o_neg.transpose() * ws.h_neg;
  ws.grad.A.noalias() = ws.delta.transpose() * ws.X;
  ws.grad.b = ws.delta.colwise().sum().transpose();
  ws.squared_error = static_cast<double>(ws.delta.leftCols(no).squaredNorm());
}

/// RMS over frames and dimensions of the one-step, teacher-forced, mean-field prediction:
/// v = o_{t-1} (ĉ when M = 0), then `steps` times p = sigmoid(d̂ + Wᵀv), v = ĉ + W p.
template <class Scalar>
double validation_rms(const Iotrbm<Scalar>& model, const FrameTable<Scalar>& data,
                      const std::vector<FrameIndex>& frames, int steps) {
  const Index no = model.output_dims(), nh = model.hidden_units();
  constexpr Index kBlock = 4096;
  RowMajorMatrix<Scalar> O, X;
  Matrix<Scalar> v, p;
  double sum = 0.0;
  for (std::size_t begin = 0; begin < frames.size(); begin += kBlock) {
    const Index count = std::min<Index>(kBlock, static_cast<Index>(frames.size() - begin));
    gather_frames(data, frames.data() + begin, count, model.input_order(), model.output_order(),
                  O, X);
    const Matrix<Scalar> hat = model.dynamic_biases(X);
    v = model.output_order() > 0 ? Matrix<Scalar>(X.leftCols(no)) : Matrix<Scalar>(hat.leftCols(no));
    for (int s = 0; s < steps; ++s) {
      p = hat.rightCols(nh);
      p.noalias() += v * model.W();
      sigmoid_in_place(p);
      v = hat.leftCols(no);
      v.noalias() += p * model.W().transpose();
    }
    sum += static_cast<double>((v - O).squaredNorm());
  }
  return std::sqrt(sum / (static_cast<double>(frames.size()) * static_cast<double>(no)));
}

template <class Scalar>
void fill_normal(Matrix<Scalar>& m, double scale, RandomStream& rng) {
  for (Index c = 0; c < m.cols(); ++c)
    for (Index r = 0; r < m.rows(); ++r) m(r, c) = static_cast<Scalar>(scale * rng.normal());
}

/// Squared Frobenius norms of W, C, P, D, Q, in that order (for naming a diverging parameter).
template <class Scalar>
RowVectorXd weight_norms(const Iotrbm<Scalar>& m) {
  RowVectorXd n(5);
  n << static_cast<double>(m.W().squaredNorm()), static_cast<double>(m.C().squaredNorm()),
      static_cast<double>(m.P().squaredNorm()), static_cast<double>(m.D().squaredNorm()),
      static_cast<double>(m.Q().squaredNorm());
  return n;
}

/// Throws InvalidArgument unless `state` continues a run of these parameters on this data.
template <class Scalar>
void check_resume(const TrainingCheckpoint<Scalar>& state, const IotrbmParams& model_params,
                  const CdParams& params, const SequenceSet<Scalar>& data, Index training_frames,
                  Index validation_frames) {
  const std::string where = "CdTrainer::train: cannot resume from the checkpoint of epoch " +
                            std::to_string(state.epoch) + ": ";
  const auto model_now = params_to_json(model_params), model_then = params_to_json(state.model.params());
  for (const auto& item : model_now.items())
    if (model_then.at(item.key()) != item.value())
      throw InvalidArgument(where + "it has " + item.key() + " = " +
                            model_then.at(item.key()).dump() + ", this trainer " +
                            item.value().dump());
  if (state.model.input_dims() != data.input_dims() ||
      state.model.output_dims() != data.output_dims())
    throw InvalidArgument(where + "its model maps " + std::to_string(state.model.input_dims()) +
                          " input to " + std::to_string(state.model.output_dims()) +
                          " output dimensions, the data has " + std::to_string(data.input_dims()) +
                          " and " + std::to_string(data.output_dims()));
  const auto now = params_to_json(params), then = params_to_json(state.params);
  for (const auto& item : now.items())
    if (item.key() != "epochs" && item.key() != "threads" && then.at(item.key()) != item.value())
      throw InvalidArgument(where + "it was trained with " + item.key() + " = " +
                            then.at(item.key()).dump() + ", this trainer has " +
                            item.value().dump() + " (only epochs and threads may change)");
  if (state.training_frames != training_frames || state.validation_frames != validation_frames)
    throw InvalidArgument(where + "it saw " + std::to_string(state.training_frames) +
                          " training and " + std::to_string(state.validation_frames) +
                          " validation frames, this data has " + std::to_string(training_frames) +
                          " and " + std::to_string(validation_frames) + " (not the same data?)");
}

}  // namespace detail

template <class Scalar>
RidgeFit fit_autoregressive(const SequenceSet<Scalar>& data, const std::vector<FrameIndex>& frames,
                            int input_order, int output_order, double lambda) {
  Matrix<Scalar> O, X;
  gather_frames(data, frames.data(), static_cast<Index>(frames.size()), input_order, output_order,
                O, X);
  return fit_ridge(X.template cast<double>(), O.template cast<double>(), lambda);
}

template <class Scalar>
void set_autoregressive(Iotrbm<Scalar>& model, const RidgeFit& fit) {
  if (fit.coefficients.rows() != model.history_dims() ||
      fit.coefficients.cols() != model.output_dims())
    throw ShapeError("set_autoregressive: the fit maps " + std::to_string(fit.coefficients.rows()) +
                     " history columns to " + std::to_string(fit.coefficients.cols()) +
                     " outputs; the model needs " + std::to_string(model.history_dims()) +
                     " → " + std::to_string(model.output_dims()));
  const Index mo = model.C().cols();
  model.C() = fit.coefficients.topRows(mo).transpose().template cast<Scalar>();
  model.P() = fit.coefficients.bottomRows(model.P().cols()).transpose().template cast<Scalar>();
  model.c() = fit.intercept.transpose().template cast<Scalar>();
}

template <class Scalar>
CdTrainer<Scalar>::CdTrainer(const IotrbmParams& model_params, const CdParams& params)
    : model_params_(model_params), params_(params) {
  validate(model_params_);
  validate(params_);
}

template <class Scalar>
TrainingResult<Scalar> CdTrainer<Scalar>::train(const SequenceSet<Scalar>& data,
                                                const ProgressCallback& progress) const {
  TrainingHooks<Scalar> hooks;
  hooks.progress = progress;
  return train(data, hooks);
}

template <class Scalar>
TrainingResult<Scalar> CdTrainer<Scalar>::train(const SequenceSet<Scalar>& data,
                                                const TrainingHooks<Scalar>& hooks) const {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const CdParams& cp = params_;
  const int n_in = model_params_.input_order, m_out = model_params_.output_order;
  const auto seed = static_cast<std::uint64_t>(cp.seed);
  const int threads = resolve_threads(cp.threads);
  if (hooks.checkpoint_every < 0)
    throw InvalidArgument("CdTrainer::train: checkpoint_every (" +
                          std::to_string(hooks.checkpoint_every) + ") must be >= 0");

  // Hold out whole sequences, chosen by a seeded shuffle.
  std::vector<Index> order(static_cast<std::size_t>(data.size()));
  for (Index n = 0; n < data.size(); ++n) order[static_cast<std::size_t>(n)] = n;
  Index n_val = 0;
  if (cp.validation_fraction > 0) {
    if (data.size() < 2)
      throw InvalidArgument("CdTrainer::train: validation_fraction (" +
                            std::to_string(cp.validation_fraction) +
                            ") needs at least 2 sequences, the data has " +
                            std::to_string(data.size()) + "; set it to 0");
    n_val = std::clamp<Index>(
        static_cast<Index>(std::lround(cp.validation_fraction * static_cast<double>(data.size()))),
        1, data.size() - 1);
    RandomStream rng(seed, {detail::kCdSplit});
    for (std::size_t i = order.size() - 1; i > 0; --i)
      std::swap(order[i], order[static_cast<std::size_t>(rng.below(i + 1))]);
  }
  std::vector<Index> val_seqs(order.begin(), order.begin() + n_val);
  std::vector<Index> train_seqs(order.begin() + n_val, order.end());
  std::sort(val_seqs.begin(), val_seqs.end());
  std::sort(train_seqs.begin(), train_seqs.end());
  const std::vector<FrameIndex> train_frames = valid_frames(data, n_in, m_out, train_seqs);
  const std::vector<FrameIndex> val_frames = valid_frames(data, n_in, m_out, val_seqs);
  const Index t0 = first_valid_time(n_in, m_out);
  if (train_frames.empty())
    throw InvalidArgument("CdTrainer::train: no training frames: every training sequence has at "
                          "most max(M, N-1) = " + std::to_string(t0) + " frames");
  const bool validating = !val_frames.empty();

  TrainingCheckpoint<Scalar> state;
  if (hooks.resume_from) {
    state = *hooks.resume_from;
    detail::check_resume(state, model_params_, cp, data, static_cast<Index>(train_frames.size()),
                         static_cast<Index>(val_frames.size()));
    state.params = cp;
  } else {
    // Initialisation: small Gaussian weights, slightly negative hidden biases, optionally the AR
    // ridge solution for C, P and c.
    Iotrbm<Scalar> model(model_params_, data.input_dims(), data.output_dims());
    {
      RandomStream rng(seed, {detail::kCdInit});
      detail::fill_normal(model.W(), cp.init_scale, rng);
      detail::fill_normal(model.directed(), cp.init_scale, rng);
      model.d().setConstant(static_cast<Scalar>(cp.hidden_bias_init));
    }
    if (cp.ar_init)
      set_autoregressive(model, fit_autoregressive(data, train_frames, n_in, m_out, cp.ar_ridge));
    state.velocity = IotrbmGradient<Scalar>::zeros(model.output_dims(), model.hidden_units(),
                                                   model.history_dims());
    state.weight_norms = detail::weight_norms(model);
    state.best_model = model;
    state.model = std::move(model);
    state.params = cp;
    state.training_frames = static_cast<Index>(train_frames.size());
    state.validation_frames = static_cast<Index>(val_frames.size());
  }
  const double elapsed_before = state.elapsed_seconds;
  auto finish = [&state](StopReason stop) {
    TrainingResult<Scalar> result;
    result.model = state.best_model;
    result.epochs_run = state.epoch;
    result.best_epoch = state.best_epoch;
    result.reconstruction_error = state.reconstruction_error;
    result.validation_rms = state.validation_rms;
    result.stop = stop;
    return result;
  };
  auto patience_exhausted = [&] {
    return validating && cp.patience > 0 && state.epochs_since_best() >= cp.patience;
  };
  if (state.epoch > 0 && patience_exhausted()) return finish(StopReason::EarlyStopped);

  const FrameTable<Scalar> table(data);
  Iotrbm<Scalar>& model = state.model;
  auto& velocity = state.velocity;
  const Index no = model.output_dims(), nh = model.hidden_units(), dx = model.history_dims();
  const Index batch_rows = std::min<Index>(cp.batch_size, static_cast<Index>(train_frames.size()));
  // Chunks depend on the batch size only (at most 50 rows each: two for the default batch of
  // 100), never on the thread count.
  const Index n_chunks = (batch_rows + 49) / 50;
  std::vector<detail::CdChunk<Scalar>> chunks(static_cast<std::size_t>(n_chunks));
  for (auto& ws : chunks) ws.grad = IotrbmGradient<Scalar>::zeros(no, nh, dx);
  // The update runs in jobs that never depend on the thread count: a_jobs over A's columns,
  // a_job_columns each, then one over W and b, whose No·Nh values count as No·Nh / (No + Nh)
  // columns of A when the work is cut into about kUpdateJobs equal parts.
  constexpr Index kUpdateJobs = 16;
  const Index a_job_columns =
      std::max<Index>(1, (dx + no * nh / (no + nh) + kUpdateJobs - 1) / kUpdateJobs);
  const Index a_jobs = (dx + a_job_columns - 1) / a_job_columns;
  std::vector<Scalar> update_sums(static_cast<std::size_t>(a_jobs + 1));
  std::vector<Vector<Scalar>> update_scratch(static_cast<std::size_t>(a_jobs), Vector<Scalar>(no + nh));
  // Row-wise step sizes of A = [C P; D Q]: the first No rows are C and P.
  Vector<Scalar> rate_a(no + nh);
  rate_a.head(no).setConstant(static_cast<Scalar>(cp.learning_rate_autoregressive));
  rate_a.tail(nh).setConstant(static_cast<Scalar>(cp.learning_rate));
  const auto eps = static_cast<Scalar>(cp.learning_rate);
  const auto decay = static_cast<Scalar>(cp.weight_decay);

  double best_val = validating && state.best_epoch > 0
                        ? state.validation_rms[static_cast<std::size_t>(state.best_epoch - 1)]
                        : std::numeric_limits<double>::infinity();
  double min_error = std::numeric_limits<double>::infinity();
  for (double r : state.reconstruction_error) min_error = std::min(min_error, r);
  std::vector<FrameIndex> shuffled = train_frames;
  static const char* const kWeightNames[] = {"W", "C", "P", "D", "Q"};

  for (int e = state.epoch; e < cp.epochs; ++e) {
    const int epoch = e + 1;
    const auto epoch_id = static_cast<std::uint64_t>(e);
    shuffled = train_frames;
    {
      RandomStream rng(seed, {detail::kCdShuffle, epoch_id});
      for (std::size_t i = shuffled.size() - 1; i > 0; --i)
        std::swap(shuffled[i], shuffled[static_cast<std::size_t>(rng.below(i + 1))]);
    }
    const Scalar mu = e < cp.momentum_warmup_epochs ? Scalar(0) : static_cast<Scalar>(cp.momentum);
    double squared_error = 0.0;
    Index batch = 0;
    for (std::size_t begin = 0; begin < shuffled.size(); begin += static_cast<std::size_t>(batch_rows), ++batch) {
      const Index rows = std::min<Index>(batch_rows, static_cast<Index>(shuffled.size() - begin));
      const Index per_chunk = (rows + n_chunks - 1) / n_chunks;
      const Index used_chunks = (rows + per_chunk - 1) / per_chunk;
      const Scalar inv_b = Scalar(1) / static_cast<Scalar>(rows);
      auto chunk_step = [&](Index k) {
        const Index first = k * per_chunk;
        detail::cd_chunk(model, cp, table, shuffled.data() + begin + first,
                         std::min(per_chunk, rows - first), epoch_id,
                         static_cast<std::uint64_t>(batch), first, chunks[static_cast<std::size_t>(k)]);
      };
      // 6. Sum the chunks' statistics in chunk order, then v ← μ v + ε (g − λ θ), θ ← θ + v,
      // no decay on the biases. Job j < a_jobs updates columns of A one at a time (each column
      // stays in the L1 cache through the sum and both updates), the last job W and b; all
      // element by element, so every job gives the same numbers on any thread.
      auto update = [&](Index j) {
        Scalar sum = 0;
        if (j < a_jobs) {
          Vector<Scalar>& g = update_scratch[static_cast<std::size_t>(j)];
          for (Index c = j * a_job_columns; c < std::min(dx, (j + 1) * a_job_columns); ++c) {
            g = chunks[0].grad.A.col(c);
            for (Index k = 1; k < used_chunks; ++k) g += chunks[static_cast<std::size_t>(k)].grad.A.col(c);
            auto a = model.directed().col(c);
            auto v = velocity.A.col(c);
            v = mu * v + rate_a.cwiseProduct(inv_b * g - decay * a);
            a += v;
            sum += a.sum();
          }
        } else {
          auto& g0 = chunks[0].grad;
          for (Index k = 1; k < used_chunks; ++k) {
            g0.W += chunks[static_cast<std::size_t>(k)].grad.W;
            g0.b += chunks[static_cast<std::size_t>(k)].grad.b;
          }
          velocity.W = mu * velocity.W + eps * (inv_b * g0.W - decay * model.W());
          velocity.b = mu * velocity.b + eps * inv_b * g0.b;
          model.W() += velocity.W;
          model.biases() += velocity.b;
          sum = model.W().sum() + model.biases().sum();
        }
        update_sums[static_cast<std::size_t>(j)] = sum;
      };
      detail::two_phases(threads, used_chunks, chunk_step, a_jobs + 1, update);
      for (Index k = 0; k < used_chunks; ++k)
        squared_error += chunks[static_cast<std::size_t>(k)].squared_error;
      Scalar sum = 0;
      for (Scalar part : update_sums) sum += part;
      // The sum is finite unless some weight is not (or the sum overflows, which
      // first_non_finite then clears): one vectorised pass instead of seven tests per value.
      if (!std::isfinite(sum))
        if (const char* bad = model.first_non_finite())
          throw NumericalError(epoch, bad,
                               "became non-finite in minibatch " + std::to_string(batch + 1) +
                                   " (learning rates too large?)");
      if (hooks.cancel && hooks.cancel->load(std::memory_order_relaxed))
        return finish(StopReason::Cancelled);
    }
    const double recon = std::sqrt(squared_error / (static_cast<double>(shuffled.size()) *
                                                    static_cast<double>(no)));
    const bool grew = e > 0 && recon > state.reconstruction_error.back();
    state.reconstruction_error.push_back(recon);
    state.growing_epochs = grew ? state.growing_epochs + 1 : 0;
    const int growing = state.growing_epochs;
    min_error = std::min(min_error, recon);
    if (!std::isfinite(recon) || (growing >= cp.divergence_epochs && recon > 2 * min_error)) {
      // Name the weight matrix whose norm grew the most since the error started growing.
      const RowVectorXd then = state.weight_norms.row(growing > 0 ? e - growing + 1 : e);
      const RowVectorXd now = detail::weight_norms(model);
      Index worst = 0;
      double worst_ratio = -1;
      for (Index i = 0; i < now.size(); ++i) {
        const double ratio = now(i) / std::max(then(i), std::numeric_limits<double>::min());
        if (now(i) > 0 && ratio > worst_ratio) worst_ratio = ratio, worst = i;
      }
      const std::string grown = std::string(kWeightNames[worst]) + " grew the most (x" +
                                std::to_string(std::sqrt(worst_ratio)) +
                                "); learning rates too large?";
      if (!std::isfinite(recon))
        throw NumericalError(epoch, kWeightNames[worst],
                             "the reconstruction error is not finite; " + grown);
      throw NumericalError(epoch, kWeightNames[worst],
                           "the reconstruction error grew for " + std::to_string(growing) +
                               " epochs to " + std::to_string(recon) + " (minimum " +
                               std::to_string(min_error) + "); " + grown);
    }
    state.weight_norms.conservativeResize(state.weight_norms.rows() + 1, Eigen::NoChange);
    state.weight_norms.bottomRows(1) = detail::weight_norms(model);

    double val = std::numeric_limits<double>::quiet_NaN();
    if (validating) {
      val = detail::validation_rms(model, table, val_frames, cp.validation_steps);
      state.validation_rms.push_back(val);
      if (!std::isfinite(val)) throw NumericalError(epoch, "validation RMS", "is not finite");
    }
    state.epoch = epoch;
    if (!validating || val < best_val) {
      best_val = validating ? val : best_val;
      state.best_model = model;
      state.best_epoch = epoch;
    }
    state.elapsed_seconds =
        elapsed_before + std::chrono::duration<double>(Clock::now() - started).count();
    if (hooks.checkpoint && hooks.checkpoint_every > 0 && epoch % hooks.checkpoint_every == 0)
      hooks.checkpoint(state);
    if (hooks.progress) {
      TrainingProgress p;
      p.epoch = epoch;
      p.epochs = cp.epochs;
      p.reconstruction_error = recon;
      p.validation_rms = val;
      p.elapsed_seconds = state.elapsed_seconds;
      p.eta_seconds = p.elapsed_seconds / epoch * (cp.epochs - epoch);
      if (!hooks.progress(p)) return finish(StopReason::Cancelled);
    }
    if (patience_exhausted()) return finish(StopReason::EarlyStopped);
  }
  return finish(StopReason::Completed);
}

}  // namespace fetrans
