#include "fetrans/model/iotrbm.hpp"

#include "fetrans/core/json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "eigen_near.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using fetrans::testing::test_seed;

template <class Scalar>
Iotrbm<Scalar> random_model(Index ns, Index no, int nh, int n, int m, std::uint64_t seed) {
  IotrbmParams p;
  p.hidden_units = nh;
  p.input_order = n;
  p.output_order = m;
  Iotrbm<Scalar> model(p, ns, no);
  RandomStream rng(seed, {1});
  model.W() = testing::normal_matrix<Scalar>(no, nh, rng, 0.8);
  model.directed() = testing::normal_matrix<Scalar>(no + nh, model.history_dims(), rng, 0.3);
  model.biases() = testing::normal_matrix<Scalar>(no + nh, 1, rng, 0.5);
  return model;
}

TEST(Iotrbm, ShapesOfTheNamedBlocks) {
  const auto model = random_model<double>(2, 3, 4, 2, 5, test_seed());
  EXPECT_EQ(model.W().rows(), 3);
  EXPECT_EQ(model.W().cols(), 4);
  EXPECT_EQ(model.c().size(), 3);
  EXPECT_EQ(model.d().size(), 4);
  EXPECT_EQ(model.C().rows(), 3);
  EXPECT_EQ(model.C().cols(), 15);  // M·No
  EXPECT_EQ(model.P().cols(), 4);   // N·Ns
  EXPECT_EQ(model.D().rows(), 4);
  EXPECT_EQ(model.Q().rows(), 4);
  EXPECT_EQ(model.history_dims(), 19);
  const auto trbm = random_model<double>(0, 3, 4, 2, 5, test_seed());
  EXPECT_EQ(trbm.P().size(), 0);
  EXPECT_EQ(trbm.Q().size(), 0);
  EXPECT_EQ(trbm.history_dims(), 15);
}

TEST(Iotrbm, DynamicBiasesAndConditionalsFollowTheEquations) {
  const auto model = random_model<double>(2, 3, 4, 2, 2, test_seed());
  RandomStream rng(test_seed(), {2});
  const MatrixXd X = testing::normal_matrix<double>(5, model.history_dims(), rng, 1.0);
  const MatrixXd O = testing::normal_matrix<double>(5, 3, rng, 1.0);
  const MatrixXd hat = model.dynamic_biases(X);
  const MatrixXd Xo = X.leftCols(6), Xs = X.rightCols(4);
  // eqs. (8), (9) written with the named blocks; 1e-12: a few dozen roundings.
  const MatrixXd chat = (Xo * model.C().transpose() + Xs * model.P().transpose()).rowwise() +
                        model.c().transpose();
  const MatrixXd dhat = (Xo * model.D().transpose() + Xs * model.Q().transpose()).rowwise() +
                        model.d().transpose();
  EXPECT_EIGEN_NEAR(hat.leftCols(3), chat, 1e-12);
  EXPECT_EIGEN_NEAR(hat.rightCols(4), dhat, 1e-12);
  const MatrixXd ph = model.hidden_probabilities(O, dhat);
  for (Index i = 0; i < 5; ++i)
    for (Index j = 0; j < 4; ++j)
      EXPECT_NEAR(ph(i, j), 1.0 / (1.0 + std::exp(-(dhat(i, j) + O.row(i).dot(model.W().col(j))))),
                  1e-14);
  const MatrixXd mean = model.output_means(ph, chat);
  EXPECT_EIGEN_NEAR(mean, chat + ph * model.W().transpose(), 1e-12);
}

TEST(Iotrbm, SigmoidAndSoftplusStayFiniteForHugeActivations) {
  auto model = random_model<double>(1, 1, 2, 1, 1, test_seed());
  model.W() << 1e6, -1e6;
  MatrixXd O(2, 1);
  O << 1e3, -1e3;
  const MatrixXd X = MatrixXd::Zero(2, model.history_dims());
  const MatrixXd ph = model.hidden_probabilities(O, model.dynamic_biases(X).rightCols(2));
  EXPECT_TRUE(ph.allFinite());
  EXPECT_EQ(ph(0, 0), 1.0);
  EXPECT_EQ(ph(0, 1), 0.0);
  EXPECT_TRUE(model.free_energy(O, X).allFinite());
}

// Central differences of Σ F(o) against free_energy_gradient for every element of every named
// parameter. Step 1e-5 in double: truncation error ~h² ≈ 1e-10 times third derivatives of order
// one, rounding ~1e-16/h ≈ 1e-11 times |F| ~ 10; tolerance 1e-7 relative leaves a wide margin.
TEST(Iotrbm, FreeEnergyGradientMatchesFiniteDifferences) {
  for (Index ns : {Index{2}, Index{0}}) {
    auto model = random_model<double>(ns, 3, 4, 2, 2, test_seed() + ns);
    RandomStream rng(test_seed(), {3, static_cast<std::uint64_t>(ns)});
    const MatrixXd X = testing::normal_matrix<double>(6, model.history_dims(), rng, 1.0);
    const MatrixXd O = testing::normal_matrix<double>(6, 3, rng, 1.0);
    const auto g = model.free_energy_gradient(O, X);
    const Index no = 3, nh = 4, mo = 6, ni = 2 * ns;
    const double h = 1e-5;
    auto check = [&](const std::string& name, auto block, auto expected) {
      ASSERT_EQ(block.rows(), expected.rows()) << name;
      ASSERT_EQ(block.cols(), expected.cols()) << name;
      MatrixXd numeric(block.rows(), block.cols());
      for (Index r = 0; r < block.rows(); ++r)
        for (Index c = 0; c < block.cols(); ++c) {
          const double saved = block(r, c);
          block(r, c) = saved + h;
          const double up = model.free_energy(O, X).sum();
          block(r, c) = saved - h;
          const double down = model.free_energy(O, X).sum();
          block(r, c) = saved;
          numeric(r, c) = (up - down) / (2 * h);
        }
      EXPECT_EIGEN_NEAR(numeric, MatrixXd(expected), 1e-7) << name << " (Ns = " << ns << ")";
    };
    check("W", model.W().block(0, 0, no, nh), g.W);
    check("c", model.biases().segment(0, no), g.b.head(no));
    check("d", model.biases().segment(no, nh), g.b.tail(nh));
    check("C", model.C(), g.A.topLeftCorner(no, mo));
    check("D", model.D(), g.A.bottomLeftCorner(nh, mo));
    check("P", model.P(), g.A.topRightCorner(no, ni));
    check("Q", model.Q(), g.A.bottomRightCorner(nh, ni));
  }
}

// The exact conditional density integrates to one (1-D output, trapezoid rule on [-25, 25] with
// step 1e-3: the Gaussian tails beyond are < 1e-30, the rule's error ~1e-9).
TEST(Iotrbm, ExactLikelihoodIsANormalisedDensity) {
  const auto model = random_model<double>(1, 1, 5, 2, 2, test_seed());
  RandomStream rng(test_seed(), {4});
  const MatrixXd x = testing::normal_matrix<double>(1, model.history_dims(), rng, 1.0);
  const Index points = 50001;
  MatrixXd O(points, 1);
  for (Index i = 0; i < points; ++i) O(i, 0) = -25.0 + 1e-3 * static_cast<double>(i);
  const MatrixXd X = x.replicate(points, 1);
  const VectorXd density = model.log_likelihood(O, X).array().exp();
  const double integral = 1e-3 * (density.sum() - 0.5 * (density(0) + density(points - 1)));
  EXPECT_NEAR(integral, 1.0, 1e-7);
}

// With W = 0 the conditional density is exactly Normal(ĉ, I).
TEST(Iotrbm, ExactLikelihoodWithoutHiddenCouplingIsGaussian) {
  auto model = random_model<double>(2, 3, 3, 2, 2, test_seed());
  model.W().setZero();
  RandomStream rng(test_seed(), {5});
  const MatrixXd X = testing::normal_matrix<double>(4, model.history_dims(), rng, 1.0);
  const MatrixXd O = testing::normal_matrix<double>(4, 3, rng, 1.0);
  const MatrixXd chat = model.dynamic_biases(X).leftCols(3);
  const VectorXd expected =
      -0.5 * (O - chat).rowwise().squaredNorm().array() - 1.5 * std::log(2 * M_PI);
  EXPECT_EIGEN_NEAR(model.log_likelihood(O, X), expected, 1e-12);
}

// Samples from sample_exact have the density's mean: compare with the mean computed by the same
// quadrature as above. 20000 draws of a unit-variance-ish mixture: standard error ≈ 0.01;
// tolerance 0.05 is 5 standard errors.
TEST(Iotrbm, ExactSamplesHaveTheDensitysMean) {
  const auto model = random_model<double>(1, 1, 3, 1, 1, test_seed());
  RandomStream rng(test_seed(), {6});
  const MatrixXd x = testing::normal_matrix<double>(1, model.history_dims(), rng, 1.0);
  const Index points = 20001;
  MatrixXd O(points, 1);
  for (Index i = 0; i < points; ++i) O(i, 0) = -20.0 + 2e-3 * static_cast<double>(i);
  const VectorXd density = model.log_likelihood(O, x.replicate(points, 1)).array().exp();
  const double mean = 2e-3 * density.dot(O.col(0));
  const Index draws = 20000;
  std::vector<RandomStream> streams;
  for (Index i = 0; i < draws; ++i) streams.emplace_back(test_seed(), std::initializer_list<std::uint64_t>{7, static_cast<std::uint64_t>(i)});
  const MatrixXd samples = model.sample_exact(x.replicate(draws, 1), streams);
  EXPECT_NEAR(samples.mean(), mean, 0.05);
}

TEST(Iotrbm, LikelihoodRefusesTooManyHiddenUnits) {
  IotrbmParams p;
  p.hidden_units = 17;
  const Iotrbm<double> model(p, 1, 1);
  const MatrixXd X = MatrixXd::Zero(1, model.history_dims());
  const MatrixXd O = MatrixXd::Zero(1, 1);
  try {
    model.log_likelihood(O, X);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("hidden_units (17)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model.free_energy(MatrixXd::Zero(1, 2), X), ShapeError);
}

template <class Scalar>
void expect_byte_identical_round_trip(Index ns) {
  const auto model = random_model<Scalar>(ns, 3, 4, 2, 3, test_seed());
  const std::string first = model.to_json().dump();
  const auto loaded = Iotrbm<Scalar>::from_json(nlohmann::json::parse(first));
  EXPECT_EQ(loaded.to_json().dump(), first);
  EXPECT_EQ(loaded.W(), model.W());
  EXPECT_EQ(loaded.directed(), model.directed());
  EXPECT_EQ(loaded.biases(), model.biases());
  EXPECT_EQ(loaded.params().output_order, 3);
}

TEST(Iotrbm, JsonRoundTripIsByteIdentical) {
  expect_byte_identical_round_trip<double>(2);
  expect_byte_identical_round_trip<float>(2);
  expect_byte_identical_round_trip<double>(0);
  const auto trbm = random_model<double>(0, 3, 4, 2, 3, test_seed());
  EXPECT_FALSE(trbm.to_json().contains("P"));
  EXPECT_FALSE(trbm.to_json().contains("Q"));
}

std::string load_error(const nlohmann::json& j) {
  try {
    Iotrbm<double>::from_json(j);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(Iotrbm, JsonLoadValidatesShapesWithClearErrors) {
  const nlohmann::json good =
      nlohmann::json::parse(random_model<double>(2, 3, 4, 2, 3, test_seed()).to_json().dump());
  auto j = good;
  j["W"] = nlohmann::json::parse(matrix_to_json(MatrixXd::Zero(3, 5), "W").dump());
  EXPECT_NE(load_error(j).find("'W' (output_dims × hidden_units): expected a 3 x 4 matrix, got 3 x 5"),
            std::string::npos)
      << load_error(j);
  j = good;
  j["Q"]["data"].erase(0);
  EXPECT_NE(load_error(j).find("'Q' (hidden_units × input_order·input_dims): 15 values for a 4 x 4"),
            std::string::npos)
      << load_error(j);
  j = good;
  j.erase("d");
  EXPECT_NE(load_error(j).find("missing field 'd'"), std::string::npos) << load_error(j);
  j = good;
  j["c"]["data"][0] = "x";
  EXPECT_NE(load_error(j).find("'c' (output_dims × 1): value 0 is not a finite number"),
            std::string::npos)
      << load_error(j);
  j = good;
  j["params"]["hidden_units"] = 0;
  EXPECT_NE(load_error(j).find("hidden_units"), std::string::npos) << load_error(j);
  j = good;
  j["extra"] = 1;
  EXPECT_NE(load_error(j).find("unknown field 'extra'"), std::string::npos) << load_error(j);
  j = good;
  j["version"] = 2;
  EXPECT_NE(load_error(j).find("version 2"), std::string::npos) << load_error(j);
}

TEST(Iotrbm, RefusesToSaveNonFiniteWeights) {
  auto model = random_model<double>(2, 3, 4, 2, 3, test_seed());
  model.D()(1, 2) = std::nan("");
  EXPECT_STREQ(model.first_non_finite(), "D");
  try {
    model.to_json();
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("D: non-finite value at (1, 2)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fetrans
