#include "fetrans/model/iotrbm_model.hpp"

#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

SequenceSet<double> smooth_pairs(int count, std::uint64_t seed) {
  SequenceSet<double> data(2, 3);
  for (int n = 0; n < count; ++n) {
    RandomStream rng(seed, {static_cast<std::uint64_t>(n)});
    const Index T = 60;
    MatrixXd S(T, 2), O(T, 3);
    const double phase = rng.uniform() * 6.28;
    for (Index t = 0; t < T; ++t) {
      S(t, 0) = std::sin(0.2 * t + phase);
      S(t, 1) = std::cos(0.13 * t + phase);
      O(t, 0) = 0.8 * S(t, 0) + 0.1 * rng.normal();
      O(t, 1) = S(t, 0) * S(t, 1) + 0.1 * rng.normal();
      O(t, 2) = -S(t, 1) + 0.1 * rng.normal();
    }
    data.add(S, O);
  }
  return data;
}

IotrbmModel small_model() {
  IotrbmParams mp;
  mp.hidden_units = 4;
  CdParams cp;
  cp.epochs = 5;
  cp.batch_size = 50;
  cp.threads = 1;
  GeneratorParams gp;
  gp.gibbs_steps = 5;
  return IotrbmModel(mp, cp, gp);
}

TEST(IotrbmModel, PredictsFromTheGivenFramesAndRoundTripsThroughJson) {
  const auto data = smooth_pairs(6, testing::test_seed());
  IotrbmModel model = small_model();
  std::vector<int> epochs_seen;
  model.set_progress([&](const TrainingProgress& p) {
    epochs_seen.push_back(p.epoch);
    return true;
  });
  model.fit(data);
  EXPECT_EQ(epochs_seen, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(model.stochastic());

  const MatrixXd& S = data.input(0);
  const MatrixXd given = data.output(0).topRows(6);
  const MatrixXd a = model.predict_sequence(S, given, 42);
  ASSERT_EQ(a.rows(), S.rows());
  ASSERT_EQ(a.cols(), 3);
  EXPECT_EIGEN_NEAR(a.topRows(6), given, 0.0);
  EXPECT_TRUE(a.allFinite());
  EXPECT_EIGEN_NEAR(model.predict_sequence(S, given, 42), a, 0.0);  // same seed, same output
  EXPECT_GT((model.predict_sequence(S, given, 43) - a).norm(), 0.0);  // another seed differs

  const std::string text = model.to_json().dump();
  const auto back = sequence_model_from_json(nlohmann::json::parse(text));
  EXPECT_EQ(back->kind(), "iotrbm");
  EXPECT_EQ(back->to_json().dump(), text);
  EXPECT_EIGEN_NEAR(back->predict_sequence(S, given, 42), a, 0.0);
}

TEST(IotrbmModel, MoreGivenFramesThanTheHistoryAreAllKept) {
  const auto data = smooth_pairs(4, testing::test_seed() + 1);
  IotrbmModel model = small_model();
  model.fit(data);
  const MatrixXd given = data.output(1).topRows(10);
  const MatrixXd out = model.predict_sequence(data.input(1), given, 7);
  EXPECT_EIGEN_NEAR(out.topRows(10), given, 0.0);
  EXPECT_TRUE(out.bottomRows(50).allFinite());
  EXPECT_THROW(model.predict_sequence(data.input(1), given.topRows(5), 7), InvalidArgument);
}

TEST(IotrbmModel, UnfittedOrMismatchedUseIsRefused) {
  IotrbmModel model = small_model();
  EXPECT_THROW(model.predict_sequence(MatrixXd::Zero(10, 2), MatrixXd::Zero(6, 3), 1), InvalidArgument);
  EXPECT_THROW(model.to_json(), InvalidArgument);
  model.fit(smooth_pairs(3, testing::test_seed() + 2));
  EXPECT_THROW(model.predict_sequence(MatrixXd::Zero(10, 5), MatrixXd::Zero(6, 3), 1), ShapeError);
}

}  // namespace
}  // namespace fetrans
