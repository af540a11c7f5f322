#include "fetrans/baselines/ridge.hpp"

#include <gtest/gtest.h>

#include <string>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using fetrans::testing::test_seed;

MatrixXd random_matrix(Index rows, Index cols, std::uint64_t stream) {
  RandomStream rng(test_seed(), {41, stream});
  MatrixXd m(rows, cols);
  for (Index c = 0; c < cols; ++c)
    for (Index r = 0; r < rows; ++r) m(r, c) = rng.normal();
  return m;
}

/// The ridge solution from the augmented design Z = [X 1] with the intercept's penalty zero,
/// solved by a QR of the stacked system [Z; sqrt(Λ)] β = [Y; 0]: independent of fit_ridge's
/// centring and LDLT.
MatrixXd direct_solution(const MatrixXd& X, const MatrixXd& Y, double lambda) {
  const Index n = X.rows(), d = X.cols();
  MatrixXd Z = MatrixXd::Zero(n + d, d + 1);
  Z.topLeftCorner(n, d) = X;
  Z.topRightCorner(n, 1).setOnes();
  Z.bottomLeftCorner(d, d) = std::sqrt(lambda) * MatrixXd::Identity(d, d);
  MatrixXd rhs = MatrixXd::Zero(n + d, Y.cols());
  rhs.topRows(n) = Y;
  return Z.colPivHouseholderQr().solve(rhs);  // (d + 1) × k: coefficients, then the intercept
}

// Tolerance 1e-10: two well-conditioned solves (30 × 4 design) of the same system.
TEST(Ridge, ClosedFormMatchesADirectSolve) {
  const MatrixXd X = random_matrix(30, 4, 1);
  const MatrixXd Y = random_matrix(30, 2, 2);
  for (double lambda : {0.0, 0.3, 5.0}) {
    const RidgeFit fit = fit_ridge(X, Y, lambda);
    const MatrixXd beta = direct_solution(X, Y, lambda);
    EXPECT_EIGEN_NEAR(fit.coefficients, beta.topRows(4), 1e-10) << "lambda " << lambda;
    EXPECT_EIGEN_NEAR(fit.intercept, beta.bottomRows(1), 1e-10) << "lambda " << lambda;
    EXPECT_EQ(fit.lambda, lambda);
    EXPECT_EIGEN_NEAR(fit.predict(X), MatrixXd((X * beta.topRows(4)).rowwise() +
                                               RowVectorXd(beta.bottomRows(1))),
                      1e-10);
  }
}

// Noise-free data Y = X B + b: least squares (λ = 0) recovers B and b to rounding (1e-10), and
// a vanishing λ approaches it (λ = 1e-9 moves B by about λ/σ_min² ≈ 1e-10).
TEST(Ridge, VanishingPenaltyRecoversLeastSquares) {
  const MatrixXd X = random_matrix(40, 3, 3);
  MatrixXd B(3, 2);
  B << 1.5, -2.0, 0.25, 0.0, -1.0, 3.0;
  RowVectorXd b(2);
  b << 0.5, -4.0;
  const MatrixXd Y = (X * B).rowwise() + b;
  const RidgeFit exact = fit_ridge(X, Y, 0.0);
  EXPECT_EIGEN_NEAR(exact.coefficients, B, 1e-10);
  EXPECT_EIGEN_NEAR(exact.intercept, b, 1e-10);
  const RidgeFit tiny = fit_ridge(X, Y, 1e-9);
  EXPECT_EIGEN_NEAR(tiny.coefficients, B, 1e-8);
}

// A large penalty shrinks the coefficients towards zero (monotonically in λ) while the
// unpenalised intercept tends to the mean of Y.
TEST(Ridge, LargePenaltyShrinksButKeepsTheIntercept) {
  const MatrixXd X = random_matrix(50, 3, 4);
  const MatrixXd Y = (random_matrix(50, 2, 5).array() + 7.0).matrix();
  double previous = fit_ridge(X, Y, 0.0).coefficients.norm();
  for (double lambda : {1.0, 10.0, 100.0, 1e4}) {
    const double norm = fit_ridge(X, Y, lambda).coefficients.norm();
    EXPECT_LT(norm, previous) << "lambda " << lambda;
    previous = norm;
  }
  const RidgeFit huge = fit_ridge(X, Y, 1e12);
  EXPECT_LT(huge.coefficients.cwiseAbs().maxCoeff(), 1e-9);  // ‖B‖ ~ ‖XᵀY‖/λ ≈ 1e-10
  EXPECT_EIGEN_NEAR(huge.intercept, RowVectorXd(Y.colwise().mean()), 1e-9);
}

TEST(Ridge, NoInputsFitsTheMean) {
  const MatrixXd Y = random_matrix(10, 3, 6);
  const RidgeFit fit = fit_ridge(MatrixXd(10, 0), Y, 1.0);
  EXPECT_EQ(fit.coefficients.rows(), 0);
  EXPECT_EIGEN_NEAR(fit.intercept, RowVectorXd(Y.colwise().mean()), 1e-14);
  EXPECT_EIGEN_NEAR(fit.predict(MatrixXd(4, 0)), RowVectorXd(Y.colwise().mean()).replicate(4, 1),
                    1e-14);
}

template <class E, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(Ridge, ClearErrors) {
  const MatrixXd X = random_matrix(10, 2, 7);
  EXPECT_NE(error_of<ShapeError>([&] { fit_ridge(X, MatrixXd::Zero(9, 1), 1.0); })
                .find("X has 10 rows but Y has 9"),
            std::string::npos);
  EXPECT_NE(error_of<InvalidArgument>([&] { fit_ridge(X, MatrixXd::Zero(10, 1), -1.0); })
                .find("lambda"),
            std::string::npos);
  MatrixXd dependent(10, 2);
  dependent << X.col(0), 2.0 * X.col(0);
  EXPECT_NE(error_of<NumericalError>([&] { fit_ridge(dependent, MatrixXd::Zero(10, 1), 0.0); })
                .find("singular"),
            std::string::npos);
  EXPECT_NO_THROW(fit_ridge(dependent, MatrixXd::Zero(10, 1), 1e-3));
  const RidgeFit fit = fit_ridge(X, MatrixXd::Zero(10, 1), 1.0);
  EXPECT_NE(error_of<ShapeError>([&] { fit.predict(MatrixXd::Zero(3, 5)); })
                .find("X has 5 columns, the fit expects 2"),
            std::string::npos);
}

}  // namespace
}  // namespace fetrans
