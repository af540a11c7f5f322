#include "fetrans/baselines/trivial.hpp"

#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {
namespace {

SequenceSet<double> one_pair(Index ns, Index no) {
  SequenceSet<double> data(ns, no);
  data.add(MatrixXd::Random(10, ns), MatrixXd::Random(10, no));
  return data;
}

TEST(ZeroVelocity, HoldsTheLastGivenFrame) {
  ZeroVelocityModel model;
  model.fit(one_pair(2, 3));
  MatrixXd given(2, 3);
  given << 1, 2, 3, 4, 5, 6;
  const MatrixXd out = model.predict_sequence(MatrixXd::Zero(5, 2), given, 0);
  MatrixXd expected(5, 3);
  expected << 1, 2, 3, 4, 5, 6, 4, 5, 6, 4, 5, 6, 4, 5, 6;
  EXPECT_EIGEN_NEAR(out, expected, 0.0);
  const auto back = sequence_model_from_json(nlohmann::json::parse(model.to_json().dump()));
  EXPECT_EIGEN_NEAR(back->predict_sequence(MatrixXd::Zero(5, 2), given, 0), expected, 0.0);
}

TEST(CopyInput, AppliesTheMapThroughMarkerSpace) {
  MatrixXd A(2, 1);
  A << 2, -1;
  RowVectorXd b(1);
  b << 0.5;
  CopyInputModel model(A, b);
  model.fit(one_pair(2, 1));
  MatrixXd S(3, 2);
  S << 1, 1, 2, 0, 0, 3;
  MatrixXd given(1, 1);
  given << 9;
  MatrixXd expected(3, 1);
  expected << 9, 4.5, -2.5;
  EXPECT_EIGEN_NEAR(model.predict_sequence(S, given, 0), expected, 1e-15);
  const auto back = sequence_model_from_json(nlohmann::json::parse(model.to_json().dump()));
  EXPECT_EQ(back->kind(), "copy_input");
  EXPECT_EIGEN_NEAR(back->predict_sequence(S, given, 0), expected, 1e-15);
}

TEST(CopyInput, IdentityNeedsEqualDimensionsAndMapsMustFit) {
  CopyInputModel identity;
  identity.fit(one_pair(3, 3));
  const MatrixXd S = MatrixXd::Random(4, 3);
  EXPECT_EIGEN_NEAR(identity.predict_sequence(S, MatrixXd::Zero(0, 3), 0), S, 0.0);
  CopyInputModel mismatched;
  EXPECT_THROW(mismatched.fit(one_pair(3, 2)), ShapeError);
  CopyInputModel wrong(MatrixXd::Zero(2, 2), RowVectorXd::Zero(2));
  EXPECT_THROW(wrong.fit(one_pair(3, 2)), ShapeError);
  EXPECT_THROW(CopyInputModel(MatrixXd::Zero(2, 2), RowVectorXd::Zero(3)), ShapeError);
}

}  // namespace
}  // namespace fetrans
