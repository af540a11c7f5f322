#include "fetrans/baselines/mlp.hpp"

#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/baselines/linear.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::normal_matrix;

TEST(MlpNetwork, GradientMatchesFiniteDifferences) {
  RandomStream rng(testing::test_seed(), {1});
  const MatrixXd X = normal_matrix(7, 4, rng), Y = normal_matrix(7, 3, rng);
  for (auto activation : {MlpActivation::Tanh, MlpActivation::Sigmoid}) {
    const MlpNetwork net(4, 5, 3, activation);
    const VectorXd theta = normal_matrix(net.parameter_count(), 1, rng, 0.5);
    VectorXd g;
    net.objective(theta, X, Y, 0.01, &g);
    VectorXd numeric(theta.size());
    const double h = 1e-6;
    for (Index i = 0; i < theta.size(); ++i) {
      VectorXd up = theta, down = theta;
      up(i) += h;
      down(i) -= h;
      numeric(i) = (net.objective(up, X, Y, 0.01, nullptr) - net.objective(down, X, Y, 0.01, nullptr)) / (2 * h);
    }
    // Central differences: truncation error O(h²) ≈ 1e-12, rounding ≈ 1e-10 / h ≈ 1e-10.
    EXPECT_EIGEN_NEAR(g, numeric, 1e-7);
  }
}

TEST(ConjugateGradient, MinimisesTheRosenbrockFunction) {
  auto rosenbrock = [](const VectorXd& x, VectorXd* g) {
    const double a = 1 - x(0), b = x(1) - x(0) * x(0);
    if (g) {
      g->resize(2);
      (*g)(0) = -2 * a - 400 * x(0) * b;
      (*g)(1) = 200 * b;
    }
    return a * a + 100 * b * b;
  };
  VectorXd start(2);
  start << -1.2, 1.0;
  std::vector<double> values;
  const VectorXd x = minimise_conjugate_gradient(rosenbrock, start, 500, [&](int, const VectorXd&, double f) {
    values.push_back(f);
    return true;
  });
  VectorXd expected(2);
  expected << 1.0, 1.0;
  EXPECT_EIGEN_NEAR(x, expected, 1e-4);
  for (std::size_t i = 1; i < values.size(); ++i) EXPECT_LE(values[i], values[i - 1]);  // Armijo
}

// o_t = 2 tanh(1.5 s_t · a): a smooth nonlinear map of the current input that no linear model
// can fit; the MLP's error on held-out sequences must be well below the AR ridge's.
TEST(MlpModel, FitsANonlinearMapBetterThanRidge) {
  RandomStream rng(testing::test_seed(), {2});
  VectorXd a(2);
  a << 1.0, -0.7;
  auto make = [&](Index frames) {
    MatrixXd S = normal_matrix(frames, 2, rng);
    MatrixXd O = (2.0 * (1.5 * (S * a).array()).tanh()).matrix();
    O += normal_matrix(frames, 1, rng, 0.05);
    return std::pair<MatrixXd, MatrixXd>(S, O);
  };
  SequenceSet<double> train(2, 1);
  for (int n = 0; n < 10; ++n) {
    auto [S, O] = make(60);
    train.add(S, O);
  }
  MlpParams mp;
  mp.hidden_units = 8;
  mp.input_order = 1;
  mp.output_order = 1;
  MlpModel mlp(mp);
  mlp.fit(train);
  ArParams ap;
  ap.input_order = 1;
  ap.output_order = 1;
  ArModel ar(ap);
  ar.fit(train);

  const auto& history = mlp.objective_history();
  ASSERT_GE(history.size(), 2u);
  for (std::size_t i = 1; i < history.size(); ++i) EXPECT_LE(history[i], history[i - 1]);
  EXPECT_LT(history.back(), 0.2 * history.front());
  EXPECT_FALSE(mlp.validation_history().empty());

  double mlp_se = 0, ar_se = 0;
  for (int n = 0; n < 5; ++n) {
    auto [S, O] = make(60);
    mlp_se += (mlp.predict_sequence(S, O.topRows(1), 0) - O).bottomRows(59).squaredNorm();
    ar_se += (ar.predict_sequence(S, O.topRows(1), 0) - O).bottomRows(59).squaredNorm();
  }
  EXPECT_LT(mlp_se, 0.3 * ar_se) << "MLP " << mlp_se << " vs AR " << ar_se;
}

TEST(MlpModel, JsonRoundTripAndDeterminism) {
  RandomStream rng(testing::test_seed(), {3});
  SequenceSet<double> train(2, 2);
  for (int n = 0; n < 5; ++n) train.add(normal_matrix(30, 2, rng), normal_matrix(30, 2, rng));
  MlpParams p;
  p.mlp_iterations = 20;
  MlpModel first(p), second(p);
  first.fit(train);
  second.fit(train);
  EXPECT_EQ(first.to_json().dump(), second.to_json().dump());  // same seed, same weights
  const std::string text = first.to_json().dump();
  const auto back = sequence_model_from_json(nlohmann::json::parse(text));
  EXPECT_EQ(back->to_json().dump(), text);
  const MatrixXd S = normal_matrix(15, 2, rng), given = normal_matrix(6, 2, rng);
  EXPECT_EIGEN_NEAR(back->predict_sequence(S, given, 0), first.predict_sequence(S, given, 0), 0.0);
  auto j = nlohmann::json::parse(text);
  j["params"]["hidden_units"] = 11;  // weights no longer fit the declared shape
  EXPECT_THROW(sequence_model_from_json(j), ShapeError);
}

}  // namespace
}  // namespace fetrans
