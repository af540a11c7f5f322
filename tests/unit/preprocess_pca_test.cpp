#include "fetrans/preprocess/pca.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::error_of;

// 8 frames whose 4 columns are orthogonal, zero-mean ±1 patterns (columns 1-4 of the Sylvester
// Hadamard matrix), scaled to sample variances 90, 9, 0.9, 0.1 exactly, then rotated by Q.
MatrixXd hadamard_data(const MatrixXd& Q) {
  MatrixXd H(8, 8);
  H(0, 0) = 1;
  for (Index size = 1; size < 8; size *= 2) {
    H.block(0, size, size, size) = H.block(0, 0, size, size);
    H.block(size, 0, size, size) = H.block(0, 0, size, size);
    H.block(size, size, size, size) = -H.block(0, 0, size, size);
  }
  const Eigen::Vector4d variance(90, 9, 0.9, 0.1);
  MatrixXd X = H.middleCols(1, 4);
  for (int c = 0; c < 4; ++c) X.col(c) *= std::sqrt(variance(c) * 7.0 / 8.0);  // (n−1)/n
  return (X * Q.transpose()).rowwise() + Eigen::RowVector4d(1, 2, 3, 4);
}

MatrixXd rotation4() {
  // An orthogonal matrix from the QR decomposition of a fixed matrix.
  MatrixXd M(4, 4);
  M << 2, 1, 0, 1, 1, 3, 1, 0, 0, 1, 4, 1, 1, 0, 1, 5;
  return Eigen::HouseholderQR<MatrixXd>(M).householderQ();
}

TEST(Pca, KnownAnswerWithSignConvention) {
  const MatrixXd Q = rotation4();
  PcaParams params;
  params.n_components = 4;
  Pca pca(params);
  pca.fit(hadamard_data(Q));
  // Exact construction: the variances and axes are known up to round-off.
  EXPECT_EIGEN_NEAR(pca.explained_variance(), Eigen::Vector4d(90, 9, 0.9, 0.1), 1e-10);
  EXPECT_NEAR(pca.total_variance(), 100.0, 1e-10);
  EXPECT_EIGEN_NEAR(pca.mean(), Eigen::RowVector4d(1, 2, 3, 4), 1e-12);
  for (int c = 0; c < 4; ++c) {
    // Each component is ±Q.col(c); the convention picks the sign whose largest loading is > 0.
    Index arg = 0;
    Q.col(c).cwiseAbs().maxCoeff(&arg);
    const VectorXd expected = Q(arg, c) > 0 ? VectorXd(Q.col(c)) : VectorXd(-Q.col(c));
    EXPECT_EIGEN_NEAR(pca.components().col(c), expected, 1e-9);
  }
}

TEST(Pca, VarianceFractionChoosesTheFewestComponents) {
  PcaParams params;
  params.n_components = 0;
  params.variance_fraction = 0.95;
  Pca pca(params);
  pca.fit(hadamard_data(rotation4()));
  EXPECT_EQ(pca.n_components(), 2);  // 90 + 9 of 100
  EXPECT_NEAR(pca.retained_variance_fraction(), 0.99, 1e-12);
  params.variance_fraction = 0.99;  // reached exactly by 2 (up to round-off)
  Pca exact(params);
  exact.fit(hadamard_data(rotation4()));
  EXPECT_EQ(exact.n_components(), 2);
  params.variance_fraction = 0.995;
  Pca more(params);
  more.fit(hadamard_data(rotation4()));
  EXPECT_EQ(more.n_components(), 3);
}

TEST(Pca, AllComponentsRoundTripExactlyAndTruncationLosesTheRest) {
  RandomStream rng(testing::test_seed(), {21});
  MatrixXd X(200, 12);
  for (Index k = 0; k < X.size(); ++k) X.data()[k] = rng.normal();
  X.col(3) += 2 * X.col(0);  // some correlation
  PcaParams params;
  params.n_components = 12;
  Pca full(params);
  full.fit(X);
  EXPECT_EIGEN_NEAR(full.inverse_transform(full.transform(X)), X, 1e-12);
  EXPECT_NEAR(full.retained_variance_fraction(), 1.0, 1e-12);
  // Orthonormal components.
  EXPECT_EIGEN_NEAR(MatrixXd(full.components().transpose() * full.components()),
                    MatrixXd::Identity(12, 12), 1e-12);
  params.n_components = 5;
  Pca part(params);
  part.fit(X);
  const MatrixXd residual = X - part.inverse_transform(part.transform(X));
  // The squared reconstruction error is the discarded variance, times (n − 1).
  const double discarded = part.total_variance() - part.explained_variance().sum();
  EXPECT_NEAR(residual.squaredNorm() / 199.0, discarded, 1e-9 * discarded);
}

TEST(Pca, ErrorsSayWhatIsWrong) {
  MatrixXd X = MatrixXd::Random(50, 30);
  PcaParams params;
  params.n_components = 40;
  EXPECT_EQ(error_of([&] { Pca(params).fit(X); }),
            "Pca::fit: n_components (40) exceeds the data's 30 dimensions");
  params.n_components = 3;
  EXPECT_EQ(error_of([&] { Pca(params).fit(X.topRows(1)); }),
            "Pca::fit: 1 frame(s) given; at least 2 are needed");
  X(7, 4) = NAN;
  EXPECT_EQ(error_of([&] { Pca(params).fit(X); }),
            "Pca::fit: the data has a non-finite value at frame 7, dimension 4");
  EXPECT_EQ(error_of([&] { Pca(params).fit(MatrixXd::Ones(5, 3)); }),
            "Pca::fit: the data has no variance (every frame is the same)");
  EXPECT_EQ(error_of([&] { Pca(params).transform(X); }),
            "Pca::transform: the PCA has not been fitted");
  Pca pca(params);
  pca.fit(MatrixXd::Random(50, 30));
  EXPECT_EQ(error_of([&] { pca.transform(MatrixXd::Zero(2, 29)); }),
            "Pca::transform: 29 columns given, 30 expected");
  params.variance_fraction = 0;
  EXPECT_EQ(error_of([&] { Pca bad(params); }),
            "PcaParams: variance_fraction (0) must be greater than 0");
}

TEST(Pca, JsonRoundTripGivesTheSameBytes) {
  RandomStream rng(testing::test_seed(), {22});
  MatrixXd X(40, 6);
  for (Index k = 0; k < X.size(); ++k) X.data()[k] = rng.normal();
  PcaParams params;
  params.n_components = 4;
  Pca pca(params);
  pca.fit(X);
  const std::string text = pca.to_json().dump(2);
  const Pca back = Pca::from_json(nlohmann::json::parse(text));
  EXPECT_EQ(back.to_json().dump(2), text);
  EXPECT_EIGEN_NEAR(back.transform(X), pca.transform(X), 0.0);
}

}  // namespace
}  // namespace fetrans
