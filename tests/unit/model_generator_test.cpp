#include "fetrans/model/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/model/cd_trainer.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using fetrans::testing::test_seed;

Iotrbm<double> random_model(Index ns, Index no, int nh, int n, int m, std::uint64_t seed) {
  IotrbmParams p;
  p.hidden_units = nh;
  p.input_order = n;
  p.output_order = m;
  Iotrbm<double> model(p, ns, no);
  RandomStream rng(seed, {31});
  model.W() = testing::normal_matrix(no, nh, rng, 1.0);
  model.directed() = testing::normal_matrix(no + nh, model.history_dims(), rng, 0.2);
  model.biases() = testing::normal_matrix(no + nh, 1, rng, 0.3);
  return model;
}

SequenceSet<double> random_sequences(Index ns, Index no, std::vector<Index> lengths,
                                     std::uint64_t stream) {
  SequenceSet<double> set(ns, no);
  RandomStream rng(test_seed(), {32, stream});
  for (Index frames : lengths)
    set.add(testing::normal_matrix(frames, ns, rng), testing::normal_matrix(frames, no, rng));
  return set;
}

GeneratorParams stochastic(int runs) {
  GeneratorParams p;
  p.gibbs_steps = 7;
  p.runs = runs;
  p.seed = static_cast<std::int64_t>(test_seed());
  return p;
}

TEST(Generator, SeedsFromTheTrueFramesAndIsRepeatable) {
  const auto model = random_model(2, 3, 4, 4, 6, test_seed());
  const auto data = random_sequences(2, 3, {30, 25}, 1);
  const Generator<double> gen(model, stochastic(3));  // 3 runs: averaging must not touch the seeds
  ASSERT_EQ(gen.seed_frames(), 6);
  const auto a = gen.generate(data);
  const auto b = gen.generate(data);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].rows(), 25);
  EXPECT_EQ(a[0].topRows(6), data.output(0).topRows(6));
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], b[1]);
  EXPECT_TRUE(a[0].allFinite());
  auto other = stochastic(3);
  other.seed += 1;
  EXPECT_NE(Generator<double>(model, other).generate(data)[0], a[0]);
}

// Deterministic mode is the mean-field recurrence, written here with scalar loops.
// Tolerance 1e-12: a few hundred roundings of order-one values.
TEST(Generator, DeterministicModeIsTheMeanFieldRecurrence) {
  const auto model = random_model(1, 2, 2, 2, 2, test_seed());
  const auto data = random_sequences(1, 2, {12}, 2);
  GeneratorParams p;
  p.deterministic = true;
  p.gibbs_steps = 4;
  const MatrixXd generated = Generator<double>(model, p).generate(data)[0];
  const MatrixXd& s = data.input(0);
  MatrixXd o = data.output(0);
  const auto& W = model.W();
  for (Index t = 2; t < 12; ++t) {
    double chat[2], dhat[2], v[2], pr[2];
    // x = [o_{t-1}, o_{t-2} | s_t, s_{t-1}]: C is 2 × 4, P is 2 × 2, D is 2 × 4, Q is 2 × 2.
    const double x[6] = {o(t - 1, 0), o(t - 1, 1), o(t - 2, 0), o(t - 2, 1), s(t, 0), s(t - 1, 0)};
    for (int i = 0; i < 2; ++i) {
      chat[i] = model.c()(i);
      dhat[i] = model.d()(i);
      for (int k = 0; k < 4; ++k) chat[i] += model.C()(i, k) * x[k], dhat[i] += model.D()(i, k) * x[k];
      for (int k = 0; k < 2; ++k) chat[i] += model.P()(i, k) * x[4 + k], dhat[i] += model.Q()(i, k) * x[4 + k];
      v[i] = o(t - 1, i);
    }
    for (int step = 0; step < 4; ++step) {
      for (int j = 0; j < 2; ++j) pr[j] = 1.0 / (1.0 + std::exp(-(dhat[j] + W(0, j) * v[0] + W(1, j) * v[1])));
      for (int i = 0; i < 2; ++i) v[i] = chat[i] + W(i, 0) * pr[0] + W(i, 1) * pr[1];
    }
    o(t, 0) = v[0];
    o(t, 1) = v[1];
  }
  EXPECT_EIGEN_NEAR(generated, o, 1e-12);
}

TEST(Generator, StreamingEqualsBatch) {
  for (Index ns : {Index{2}, Index{0}}) {
    const auto model = random_model(ns, 3, 4, 3, 2, test_seed());
    const auto data = random_sequences(ns, 3, {20}, 3);
    for (const GeneratorParams& p : {stochastic(1), stochastic(3)}) {
      const MatrixXd batch = Generator<double>(model, p).generate(data)[0];
      GeneratorStream<double> stream(model, p, data.output(0).topRows(2));
      MatrixXd streamed(20, 3);
      for (Index t = 0; t < 20; ++t)
        streamed.row(t) = ns > 0 ? stream.step(data.input(0).row(t)) : stream.step();
      // Same chains, same streams, same product shapes: bit-identical.
      EXPECT_EQ(streamed, batch) << "Ns = " << ns << ", runs = " << p.runs;
      EXPECT_EQ(stream.time(), 20);
    }
  }
}

// Generating sequences of different lengths together equals generating each alone, up to the
// rounding of differently sized products (1e-10; a Bernoulli draw flipped by rounding would
// show as an O(1) difference, with probability ~1e-13).
TEST(Generator, BatchedAcrossSequencesEqualsOneByOne) {
  const auto model = random_model(2, 3, 5, 2, 3, test_seed());
  const auto data = random_sequences(2, 3, {15, 40, 2, 28}, 4);
  const Generator<double> gen(model, stochastic(2));
  const auto together = gen.generate(data);
  ASSERT_EQ(together.size(), 4u);
  EXPECT_EQ(together[2], data.output(2));  // shorter than the seed block: all true frames
  for (Index n : {0, 1, 3}) {
    GeneratorStream<double> stream(model, stochastic(2), data.output(n).topRows(3),
                                   static_cast<std::uint64_t>(n));
    MatrixXd alone(data.frames(n), 3);
    for (Index t = 0; t < data.frames(n); ++t) alone.row(t) = stream.step(data.input(n).row(t));
    EXPECT_EIGEN_NEAR(together[static_cast<std::size_t>(n)], alone, 1e-10) << "sequence " << n;
  }
}

// With W = 0 and C, P, c from the AR ridge fit, generation is the AR baseline run
// autoregressively from the same true frames (1e-10: the two sum the same products in
// different orders over 40 frames of feedback).
TEST(Generator, ZeroWGeneratesLikeTheArBaseline) {
  const auto data = random_sequences(2, 3, {50, 50, 50}, 5);
  IotrbmParams mp;
  mp.hidden_units = 3;
  mp.input_order = 2;
  mp.output_order = 3;
  Iotrbm<double> model(mp, 2, 3);
  const RidgeFit fit = fit_autoregressive(data, valid_frames(data, 2, 3), 2, 3, 0.1);
  set_autoregressive(model, fit);
  model.d().setConstant(0.7);  // the hidden units do not matter when W = 0
  const MatrixXd generated = Generator<double>(model, stochastic(2)).generate(data)[1];
  MatrixXd ar = data.output(1);
  RowVectorXd x(model.history_dims());
  for (Index t = 3; t < 50; ++t) {
    write_history_row(ar, data.input(1), t, 2, 3, x);
    ar.row(t) = fit.predict(x);
  }
  EXPECT_EIGEN_NEAR(generated, ar, 1e-10);
}

// Float generation follows double generation in deterministic mode (float rounding, ~1e-7
// relative per operation, grows over 20 frames of feedback; 1e-4 leaves a wide margin).
TEST(Generator, FloatFollowsDouble) {
  const auto model = random_model(2, 3, 4, 2, 2, test_seed());
  const auto data = random_sequences(2, 3, {20}, 6);
  const Iotrbm<float> model_f = Iotrbm<float>::from_json(nlohmann::json::parse(model.to_json().dump()));
  GeneratorParams p;
  p.deterministic = true;
  const MatrixXd d = Generator<double>(model, p).generate(data)[0];
  const MatrixXf f = Generator<float>(model_f, p)
                         .generate({data.input(0).cast<float>()}, {data.output(0).topRows(2).cast<float>()})[0];
  EXPECT_EIGEN_NEAR(f.cast<double>(), d, 1e-4);
}

TEST(Generator, RejectsMismatchedShapes) {
  const auto model = random_model(2, 3, 4, 2, 2, test_seed());
  const Generator<double> gen(model, stochastic(1));
  EXPECT_THROW(gen.generate({MatrixXd::Zero(10, 3)}, {MatrixXd::Zero(2, 3)}), ShapeError);
  EXPECT_THROW(gen.generate({MatrixXd::Zero(10, 2)}, {MatrixXd::Zero(1, 3)}), ShapeError);
  EXPECT_THROW(gen.generate({MatrixXd::Zero(10, 2)}, {}), ShapeError);
  EXPECT_THROW(GeneratorStream<double>(model, stochastic(1), MatrixXd::Zero(1, 3)), ShapeError);
  GeneratorStream<double> stream(model, stochastic(1), MatrixXd::Zero(2, 3));
  EXPECT_THROW(stream.step(RowVectorXd::Zero(3)), ShapeError);
  GeneratorParams bad;
  bad.gibbs_steps = 0;
  EXPECT_THROW(Generator<double>(model, bad), InvalidArgument);
}

}  // namespace
}  // namespace fetrans
