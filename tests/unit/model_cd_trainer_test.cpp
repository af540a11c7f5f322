#include "fetrans/model/cd_trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <cmath>
#include <iostream>
#include <string>

#include "eigen_near.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using fetrans::testing::test_seed;

IotrbmParams small_params(int nh, int n, int m) {
  IotrbmParams p;
  p.hidden_units = nh;
  p.input_order = n;
  p.output_order = m;
  return p;
}

/// Smooth unit-variance inputs: s_t = 0.9 s_{t-1} + sqrt(1 - 0.81) ε_t.
MatrixXd smooth_inputs(Index frames, Index dims, RandomStream& rng) {
  MatrixXd s(frames, dims);
  s.row(0) = testing::normal_matrix<double>(1, dims, rng, 1.0);
  for (Index t = 1; t < frames; ++t)
    s.row(t) = 0.9 * s.row(t - 1) + testing::normal_matrix<double>(1, dims, rng, std::sqrt(0.19));
  return s;
}

/// A teacher with strongly bimodal outputs (large W) whose hidden units follow the history.
Iotrbm<double> make_teacher(std::uint64_t seed) {
  Iotrbm<double> t(small_params(3, 2, 2), 2, 2);
  RandomStream rng(seed, {11});
  t.W() = testing::normal_matrix<double>(2, 3, rng, 3.0);
  t.directed() = testing::normal_matrix<double>(5, t.history_dims(), rng, 0.25);
  t.D() *= 3.0;
  t.Q() *= 3.0;
  t.biases() = testing::normal_matrix<double>(5, 1, rng, 0.5);
  return t;
}

/// Sequences drawn exactly from the teacher's conditional, given smooth inputs.
SequenceSet<double> teacher_sequences(const Iotrbm<double>& teacher, Index count, Index frames,
                                      std::uint64_t stream) {
  SequenceSet<double> set(2, 2);
  RandomStream rng(test_seed(), {12, stream});
  for (Index n = 0; n < count; ++n) {
    const MatrixXd s = smooth_inputs(frames, 2, rng);
    MatrixXd o = testing::normal_matrix<double>(frames, 2, rng, 1.0);
    for (Index t = 2; t < frames; ++t) {
      RowVectorXd x(teacher.history_dims());
      write_history_row(o, s, t, 2, 2, x);
      std::vector<RandomStream> one{RandomStream(test_seed(), {13, stream, static_cast<std::uint64_t>(n),
                                                               static_cast<std::uint64_t>(t)})};
      o.row(t) = teacher.sample_exact(x, one);
    }
    set.add(s, o);
  }
  return set;
}

double mean_log_likelihood(const Iotrbm<double>& model, const SequenceSet<double>& data) {
  const auto frames = valid_frames(data, 2, 2);
  MatrixXd O, X;
  gather_frames(data, frames.data(), static_cast<Index>(frames.size()), 2, 2, O, X);
  return model.log_likelihood(O, X).mean();
}

CdParams quick_params() {
  CdParams p;
  p.epochs = 4;
  p.batch_size = 50;
  p.learning_rate = 1e-2;
  p.learning_rate_autoregressive = 1e-3;
  p.validation_fraction = 0.25;
  p.seed = static_cast<std::int64_t>(test_seed());
  p.threads = 1;
  return p;
}

// The CD statistics of a chunk are ∇F(O⁻) − ∇F(O) with the chunk's own noisy history, i.e. the
// finite-difference-checked free-energy gradient (model_iotrbm_test) at the two phases.
// Tolerance 1e-10: sums of a few dozen products of order one.
TEST(CdTrainer, ChunkStatisticsAreTheFreeEnergyGradientDifference) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 2, 30, 1);
  const auto frames = valid_frames(data, 2, 2);
  for (int k : {1, 3}) {
    CdParams p = quick_params();
    p.cd_steps = k;
    detail::CdChunk<double> ws;
    ws.grad = IotrbmGradient<double>::zeros(2, 3, teacher.history_dims());
    detail::cd_chunk(teacher, p, FrameTable<double>(data), frames.data() + 3, 20, 0, 0, 0, ws);
    const auto pos = teacher.free_energy_gradient(ws.O, ws.X);
    const auto neg = teacher.free_energy_gradient(ws.o_neg, ws.X);
    EXPECT_EIGEN_NEAR(ws.grad.W, MatrixXd(neg.W - pos.W), 1e-10);
    EXPECT_EIGEN_NEAR(ws.grad.A, MatrixXd(neg.A - pos.A), 1e-10);
    EXPECT_EIGEN_NEAR(ws.grad.b, VectorXd(neg.b - pos.b), 1e-10);
    // The history carries the noise; the clean targets do not. (And the FrameTable the chunk
    // gathers from holds the same numbers as the SequenceSet.)
    MatrixXd O, X;
    gather_frames(data, frames.data() + 3, 20, 2, 2, O, X);
    EXPECT_EQ(ws.O, O);
    EXPECT_EQ(ws.X.rightCols(4), X.rightCols(4));  // inputs: no noise
    const double noise_rms = std::sqrt((ws.X.leftCols(4) - X.leftCols(4)).squaredNorm() / 80.0);
    EXPECT_NEAR(noise_rms, 0.1, 0.03);  // σ = 0.1 over 80 draws: ±3 standard errors
  }
}

TEST(CdTrainer, BitForBitRepeatableAndIndependentOfThreadCount) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 6, 80, 2);
  CdParams p = quick_params();
  p.threads = 1;
  const auto a = CdTrainer<double>(small_params(4, 2, 2), p).train(data);
  const auto b = CdTrainer<double>(small_params(4, 2, 2), p).train(data);
  EXPECT_EQ(a.model.to_json().dump(), b.model.to_json().dump());
  p.threads = 2;
  const auto c = CdTrainer<double>(small_params(4, 2, 2), p).train(data);
  // The design makes 1 and 2 threads bit-identical (fixed chunks, fixed-order sums, keyed
  // streams); the bound is 1e-9 relative, tested as equality of the saved weights.
  EXPECT_EQ(a.model.to_json().dump(), c.model.to_json().dump());
  EXPECT_EQ(a.reconstruction_error, c.reconstruction_error);
  // Another seed trains another model.
  p.seed += 1;
  const auto d = CdTrainer<double>(small_params(4, 2, 2), p).train(data);
  EXPECT_NE(a.model.to_json().dump(), d.model.to_json().dump());
}

TEST(CdTrainer, FloatTrainingMatchesDoubleClosely) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 4, 60, 3);
  SequenceSet<float> data_f(2, 2);
  for (Index n = 0; n < data.size(); ++n)
    data_f.add(data.input(n).cast<float>(), data.output(n).cast<float>());
  CdParams p = quick_params();
  const auto d = CdTrainer<double>(small_params(3, 2, 2), p).train(data);
  const auto f = CdTrainer<float>(small_params(3, 2, 2), p).train(data_f);
  // Same random draws; float rounding (~1e-7) may flip a rare Bernoulli draw, so compare loosely.
  EXPECT_EIGEN_NEAR(f.model.W().cast<double>(), d.model.W(), 2e-2);
}

// A student trained by CD on the teacher's sequences approaches the teacher's exact held-out
// conditional log-likelihood. The teacher (fixed weights, seed 7, strongly multimodal: W of
// scale 3) scores about -3.0 nats per frame (2-D outputs), the untrained student (its initial
// AR Gaussian, W = 0) about -4.4; the student (6 hidden units for the teacher's 3, CD-5) reaches
// about -3.2 over test seeds 1-5. Margins: within 0.3 nats of the teacher, and at least 75% of
// the way from the untrained student to the teacher. CD's own bias is about 0.04 nats here (a
// student started at the teacher's weights drifts that far); the rest is the optimisation.
TEST(CdTrainer, StudentApproachesTeacherLikelihood) {
  const auto teacher = make_teacher(7);
  const auto train = teacher_sequences(teacher, 30, 100, 4);
  const auto held_out = teacher_sequences(teacher, 10, 100, 5);
  CdParams p;
  p.epochs = 60;
  p.batch_size = 50;
  p.cd_steps = 5;
  p.learning_rate = 1e-2;
  p.learning_rate_autoregressive = 1e-3;
  p.weight_decay = 1e-4;
  p.validation_fraction = 0;
  p.threads = 1;
  p.seed = static_cast<std::int64_t>(test_seed());
  const auto trained = CdTrainer<double>(small_params(6, 2, 2), p).train(train);
  Iotrbm<double> untrained(small_params(6, 2, 2), 2, 2);
  set_autoregressive(untrained, fit_autoregressive(train, valid_frames(train, 2, 2), 2, 2, 1.0));
  const double ll_teacher = mean_log_likelihood(teacher, held_out);
  const double ll_student = mean_log_likelihood(trained.model, held_out);
  const double ll_untrained = mean_log_likelihood(untrained, held_out);
  std::cout << "held-out log-likelihood per frame: teacher " << ll_teacher << ", student "
            << ll_student << ", untrained " << ll_untrained << "\n";
  EXPECT_GT(ll_student, ll_teacher - 0.3);
  EXPECT_GT(ll_student - ll_untrained, 0.75 * (ll_teacher - ll_untrained));
}

TEST(CdTrainer, ArInitialisationWithZeroWPredictsLikeArRidge) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 5, 60, 6);
  const auto frames = valid_frames(data, 2, 2);
  const RidgeFit fit = fit_autoregressive(data, frames, 2, 2, 0.5);
  Iotrbm<double> model(small_params(3, 2, 2), 2, 2);
  set_autoregressive(model, fit);
  MatrixXd O, X;
  gather_frames(data, frames.data(), static_cast<Index>(frames.size()), 2, 2, O, X);
  // With W = 0 the conditional mean is ĉ, whatever the hidden units do. 1e-12: same sums.
  const MatrixXd chat = model.dynamic_biases(X).leftCols(2);
  EXPECT_EIGEN_NEAR(chat, fit.predict(X), 1e-12);
  const MatrixXd mean = model.output_means(MatrixXd::Constant(X.rows(), 3, 0.5), chat);
  EXPECT_EIGEN_NEAR(mean, fit.predict(X), 1e-12);
}

TEST(CdTrainer, DivergingLearningRateRaisesNumericalErrorWithTheEpoch) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 4, 60, 7);
  CdParams p = quick_params();
  p.epochs = 200;
  p.learning_rate = 50;
  p.learning_rate_autoregressive = 50;
  try {
    CdTrainer<double>(small_params(3, 2, 2), p).train(data);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    ASSERT_TRUE(e.epoch().has_value());
    EXPECT_GE(*e.epoch(), 1);
    EXPECT_NE(std::string(e.what()).find("epoch " + std::to_string(*e.epoch())),
              std::string::npos);
    EXPECT_FALSE(e.quantity().empty());
  }
}

// Weights that overflow within the first epoch are caught by the per-minibatch check (one sum of
// every weight), named, and reported the same way on 1 and 2 threads.
TEST(CdTrainer, WeightsThatOverflowAreNamedWithTheirEpochAndMinibatch) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 4, 60, 7);
  CdParams p = quick_params();
  p.learning_rate = 1e300;
  p.learning_rate_autoregressive = 1e300;
  std::string first_message;
  for (int threads : {1, 2}) {
    p.threads = threads;
    try {
      CdTrainer<double>(small_params(3, 2, 2), p).train(data);
      FAIL() << "no error on " << threads << " threads";
    } catch (const NumericalError& e) {
      ASSERT_TRUE(e.epoch().has_value());
      EXPECT_EQ(*e.epoch(), 1);
      const std::string names[] = {"W", "c", "d", "C", "P", "D", "Q"};
      EXPECT_NE(std::find(std::begin(names), std::end(names), e.quantity()), std::end(names))
          << e.quantity();
      EXPECT_NE(std::string(e.what()).find("became non-finite in minibatch"), std::string::npos)
          << e.what();
      if (first_message.empty()) first_message = e.what();
      EXPECT_EQ(e.what(), first_message);
    }
  }
}

TEST(CdTrainer, ProgressCallbackReportsAndCancels) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 4, 60, 8);
  CdParams p = quick_params();
  p.epochs = 10;
  std::vector<TrainingProgress> seen;
  const auto result = CdTrainer<double>(small_params(3, 2, 2), p)
                          .train(data, [&](const TrainingProgress& progress) {
                            seen.push_back(progress);
                            return progress.epoch < 3;
                          });
  EXPECT_EQ(result.stop, StopReason::Cancelled);
  EXPECT_EQ(result.epochs_run, 3);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[2].epoch, 3);
  EXPECT_EQ(seen[2].epochs, 10);
  EXPECT_TRUE(std::isfinite(seen[2].validation_rms));
  EXPECT_GT(seen[2].reconstruction_error, 0.0);
  EXPECT_GE(seen[2].eta_seconds, 0.0);
  EXPECT_EQ(result.validation_rms.size(), 3u);
  EXPECT_GE(result.best_epoch, 1);
  EXPECT_LE(result.best_epoch, 3);
}

// Early stopping returns the best validation epoch's model: with patience 2 and up to 300
// epochs the validation RMS stops improving long before the end.
TEST(CdTrainer, EarlyStoppingKeepsTheBestValidationEpoch) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 4, 40, 9);
  CdParams p = quick_params();
  p.epochs = 300;
  p.patience = 2;
  const auto result = CdTrainer<double>(small_params(3, 2, 2), p).train(data);
  ASSERT_EQ(result.stop, StopReason::EarlyStopped);
  EXPECT_EQ(result.best_epoch, result.epochs_run - 2);
  ASSERT_EQ(result.validation_rms.size(), static_cast<std::size_t>(result.epochs_run));
  const auto best = std::min_element(result.validation_rms.begin(), result.validation_rms.end());
  EXPECT_EQ(best - result.validation_rms.begin(), result.best_epoch - 1);
}

/// Quick parameters with momentum from the second epoch, so that resuming needs the velocities.
CdParams resumable_params(int threads) {
  CdParams p = quick_params();
  p.epochs = 6;
  p.momentum_warmup_epochs = 1;
  p.threads = threads;
  return p;
}

std::string without_elapsed(nlohmann::ordered_json j) {
  j.erase("elapsed_seconds");
  return j.dump();
}

// Checkpoint after epoch k, JSON text round trip, resume: the same model, histories and final
// checkpoint, bit for bit, as the run that was never interrupted (1 and 2 threads).
TEST(CdTrainer, ResumingFromACheckpointIsBitIdentical) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 6, 80, 10);
  for (int threads : {1, 2}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    const CdTrainer<double> trainer(small_params(4, 2, 2), resumable_params(threads));
    const auto straight = trainer.train(data);
    std::vector<std::string> saved;
    TrainingHooks<double> hooks;
    hooks.checkpoint_every = 2;
    hooks.checkpoint = [&](const TrainingCheckpoint<double>& c) {
      EXPECT_EQ(c.epoch, 2 * static_cast<int>(saved.size() + 1));
      saved.push_back(c.to_json().dump());
    };
    const auto with_checkpoints = trainer.train(data, hooks);
    ASSERT_EQ(saved.size(), 3u);
    EXPECT_EQ(with_checkpoints.model.to_json().dump(), straight.model.to_json().dump());
    for (std::size_t k : {0u, 1u}) {
      const auto resume =
          TrainingCheckpoint<double>::from_json(nlohmann::json::parse(saved[k]));
      EXPECT_EQ(resume.to_json().dump(), saved[k]);  // lossless
      std::vector<std::string> later;
      TrainingHooks<double> resumed_hooks = hooks;
      resumed_hooks.resume_from = &resume;
      resumed_hooks.checkpoint = [&](const TrainingCheckpoint<double>& c) {
        later.push_back(c.to_json().dump());
      };
      const auto resumed = trainer.train(data, resumed_hooks);
      EXPECT_EQ(resumed.model.to_json().dump(), straight.model.to_json().dump());
      EXPECT_EQ(resumed.reconstruction_error, straight.reconstruction_error);
      EXPECT_EQ(resumed.validation_rms, straight.validation_rms);
      EXPECT_EQ(resumed.best_epoch, straight.best_epoch);
      EXPECT_EQ(resumed.epochs_run, 6);
      EXPECT_EQ(resumed.stop, straight.stop);
      ASSERT_FALSE(later.empty());
      EXPECT_EQ(without_elapsed(nlohmann::ordered_json::parse(later.back())),
                without_elapsed(nlohmann::ordered_json::parse(saved.back())));
    }
  }
}

// Resuming from the last checkpoint of a finished run returns its result without training, and
// a longer run (only `epochs` changed) continues it.
TEST(CdTrainer, ResumingAfterTheEndReturnsAtOnceAndMoreEpochsContinue) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 6, 60, 11);
  CdParams p = resumable_params(1);
  std::optional<TrainingCheckpoint<double>> last;
  TrainingHooks<double> hooks;
  hooks.checkpoint_every = 1;
  hooks.checkpoint = [&](const TrainingCheckpoint<double>& c) { last = c; };
  const auto done = CdTrainer<double>(small_params(3, 2, 2), p).train(data, hooks);
  ASSERT_TRUE(last.has_value());
  TrainingHooks<double> again;
  again.resume_from = &*last;
  const auto same = CdTrainer<double>(small_params(3, 2, 2), p).train(data, again);
  EXPECT_EQ(same.model.to_json().dump(), done.model.to_json().dump());
  EXPECT_EQ(same.epochs_run, done.epochs_run);
  p.epochs = 9;
  const auto longer = CdTrainer<double>(small_params(3, 2, 2), p).train(data, again);
  const auto straight = CdTrainer<double>(small_params(3, 2, 2), p).train(data);
  EXPECT_EQ(longer.epochs_run, 9);
  EXPECT_EQ(longer.model.to_json().dump(), straight.model.to_json().dump());
  EXPECT_EQ(longer.validation_rms, straight.validation_rms);
}

TEST(CdTrainer, ResumingRejectsAnotherConfigurationOrData) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 6, 60, 12);
  CdParams p = resumable_params(1);
  p.epochs = 2;
  std::optional<TrainingCheckpoint<double>> last;
  TrainingHooks<double> hooks;
  hooks.checkpoint_every = 2;
  hooks.checkpoint = [&](const TrainingCheckpoint<double>& c) { last = c; };
  CdTrainer<double>(small_params(3, 2, 2), p).train(data, hooks);
  ASSERT_TRUE(last.has_value());
  TrainingHooks<double> resume;
  resume.resume_from = &*last;
  auto message = [&](const IotrbmParams& mp, const CdParams& cp, const SequenceSet<double>& d) {
    try {
      CdTrainer<double>(mp, cp).train(d, resume);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CdParams other = p;
  other.seed += 1;
  EXPECT_NE(message(small_params(3, 2, 2), other, data).find("seed"), std::string::npos);
  EXPECT_NE(message(small_params(5, 2, 2), p, data).find("hidden_units"), std::string::npos);
  const auto fewer = teacher_sequences(teacher, 6, 50, 12);
  EXPECT_NE(message(small_params(3, 2, 2), p, fewer).find("not the same data"), std::string::npos);
  // Malformed checkpoint files name the entry.
  auto j = nlohmann::json::parse(last->to_json().dump());
  j["reconstruction_error"].push_back(1.0);
  EXPECT_THROW(TrainingCheckpoint<double>::from_json(j), InvalidArgument);
  j = nlohmann::json::parse(last->to_json().dump());
  j["velocity"]["W"]["cols"] = 4;
  EXPECT_THROW(TrainingCheckpoint<double>::from_json(j), InvalidArgument);
  EXPECT_THROW(TrainingCheckpoint<float>::from_json(nlohmann::json::parse(last->to_json().dump())),
               InvalidArgument);  // double checkpoint, float trainer
}

// The cancellation flag stops training after the current minibatch and returns the best model
// of the finished epochs: set during epoch 3, the result is the 2-epoch run's.
TEST(CdTrainer, CancellationFlagStopsAfterTheMinibatchWithTheBestModelSoFar) {
  const auto teacher = make_teacher(test_seed());
  const auto data = teacher_sequences(teacher, 6, 80, 13);
  CdParams p = resumable_params(2);
  std::atomic<bool> cancel{false};
  int checkpoints = 0;
  TrainingHooks<double> hooks;
  hooks.cancel = &cancel;
  hooks.checkpoint_every = 1;
  hooks.checkpoint = [&](const TrainingCheckpoint<double>&) { ++checkpoints; };
  hooks.progress = [&](const TrainingProgress& progress) {
    if (progress.epoch == 2) cancel = true;
    return true;
  };
  const auto cancelled = CdTrainer<double>(small_params(3, 2, 2), p).train(data, hooks);
  EXPECT_EQ(cancelled.stop, StopReason::Cancelled);
  EXPECT_EQ(cancelled.epochs_run, 2);
  EXPECT_EQ(checkpoints, 2);
  p.epochs = 2;
  const auto two = CdTrainer<double>(small_params(3, 2, 2), p).train(data);
  EXPECT_EQ(cancelled.model.to_json().dump(), two.model.to_json().dump());
  EXPECT_EQ(cancelled.validation_rms, two.validation_rms);
  // Set before training: no epoch finishes, the initial model comes back.
  const auto at_once = CdTrainer<double>(small_params(3, 2, 2), p).train(data, hooks);
  EXPECT_EQ(at_once.stop, StopReason::Cancelled);
  EXPECT_EQ(at_once.epochs_run, 0);
  EXPECT_EQ(at_once.best_epoch, 0);
  EXPECT_TRUE(at_once.reconstruction_error.empty());
}

TEST(CdTrainer, RejectsDataWithoutTrainingFrames) {
  SequenceSet<double> data(1, 1);
  data.add(MatrixXd::Zero(2, 1), MatrixXd::Zero(2, 1));
  CdParams p = quick_params();
  p.validation_fraction = 0;
  EXPECT_THROW(CdTrainer<double>(small_params(3, 2, 2), p).train(data), InvalidArgument);
  p.validation_fraction = 0.5;
  try {
    CdTrainer<double>(small_params(3, 2, 2), p).train(data);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("validation_fraction"), std::string::npos);
  }
  p.batch_size = 0;
  EXPECT_THROW(CdTrainer<double>(small_params(3, 2, 2), p), InvalidArgument);
}

}  // namespace
}  // namespace fetrans
