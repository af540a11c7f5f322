#include "fetrans/preprocess/normalise.hpp"

#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::error_of;

MatrixXd data(std::uint64_t stream) {
  RandomStream rng(testing::test_seed(), {stream});
  MatrixXd X(100, 3);
  for (Index r = 0; r < 100; ++r) X.row(r) << 5 + 2 * rng.normal(), -1 + 0.1 * rng.normal(), rng.normal();
  return X;
}

TEST(Normalise, PerDimensionGivesZeroMeanUnitVariance) {
  const MatrixXd X = data(31);
  Normaliser norm;
  norm.fit(X);
  const MatrixXd Z = norm.transform(X);
  EXPECT_EIGEN_NEAR(Z.colwise().mean(), RowVectorXd::Zero(3), 1e-12);
  const RowVectorXd var = Z.colwise().squaredNorm() / 99.0;
  EXPECT_EIGEN_NEAR(var, RowVectorXd::Ones(3), 1e-12);
  EXPECT_EIGEN_NEAR(norm.inverse_transform(Z), X, 1e-12);
}

TEST(Normalise, GlobalUsesOneAverageStandardDeviation) {
  const MatrixXd X = data(32);
  NormaliseParams params;
  params.mode = NormaliseMode::Global;
  Normaliser norm(params);
  norm.fit(X);
  const RowVectorXd sd =
      ((X.rowwise() - X.colwise().mean()).colwise().squaredNorm() / 99.0).cwiseSqrt();
  EXPECT_EIGEN_NEAR(norm.scale(), RowVectorXd::Constant(3, sd.mean()), 1e-12);
  EXPECT_EIGEN_NEAR(norm.inverse_transform(norm.transform(X)), X, 1e-12);
}

TEST(Normalise, ZeroVarianceNamesTheDimension) {
  MatrixXd X = data(33);
  X.col(2).setConstant(4.0);
  EXPECT_EQ(error_of([&] { Normaliser().fit(X); }),
            "Normaliser::fit: dimension 2 has zero variance (std 0); per-dimension "
            "normalisation cannot scale it");
  NormaliseParams global;
  global.mode = NormaliseMode::Global;
  EXPECT_NO_THROW(Normaliser(global).fit(X));  // one constant dimension is fine globally
  EXPECT_EQ(error_of([&] { Normaliser(global).fit(MatrixXd::Ones(4, 2)); }),
            "Normaliser::fit: every dimension has zero variance");
  EXPECT_EQ(error_of([&] { Normaliser().fit(X.topRows(1)); }),
            "Normaliser::fit: 1 frame(s) given; at least 2 are needed");
  EXPECT_EQ(error_of([&] { Normaliser().transform(X); }),
            "Normaliser::transform: the normaliser has not been fitted");
}

TEST(Normalise, JsonRoundTripAndParams) {
  Normaliser norm;
  norm.fit(data(34));
  const std::string text = norm.to_json().dump();
  EXPECT_EQ(Normaliser::from_json(nlohmann::json::parse(text)).to_json().dump(), text);
  NormaliseParams p;
  set_param(p, "normalise_mode", "global");
  EXPECT_EQ(p.mode, NormaliseMode::Global);
  EXPECT_EQ(error_of([&] { set_param(p, "normalise_mode", "minmax"); }),
            "NormaliseParams: normalise_mode (minmax) must be one of: per_dim, global");
}

}  // namespace
}  // namespace fetrans
