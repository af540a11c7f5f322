#include "fetrans/eval/metrics.hpp"

#include <gtest/gtest.h>

namespace fetrans {
namespace {

TEST(Metrics, HandComputed3D) {
  // Two markers, two frames. Distances: frame 0: 3-4-0 -> 5 and 0; frame 1: 1 and 2.
  MatrixXd truth = MatrixXd::Zero(2, 6);
  MatrixXd pred = MatrixXd::Zero(2, 6);
  pred(0, 0) = 3;
  pred(0, 1) = 4;
  pred(1, 2) = 1;
  pred(1, 5) = -2;
  // mean squared distance = (25 + 0 + 1 + 4) / 4 = 7.5
  EXPECT_DOUBLE_EQ(rms_marker_error(pred, truth, 3), std::sqrt(7.5));
  // From frame 1 on: (1 + 4) / 2 = 2.5
  EXPECT_DOUBLE_EQ(rms_marker_error(pred, truth, 3, 1), std::sqrt(2.5));
}

TEST(Metrics, HandComputed2DAndThe3DReadingDiffers) {
  // The same 6 numbers as three 2D markers: distances 5, 0 and 0 | 0, 1, 2.
  MatrixXd truth = MatrixXd::Zero(2, 6);
  MatrixXd pred = MatrixXd::Zero(2, 6);
  pred(0, 0) = 3;
  pred(0, 1) = 4;
  pred(1, 2) = 1;
  pred(1, 5) = -2;
  // (25 + 1 + 4) / 6 = 5
  EXPECT_DOUBLE_EQ(rms_marker_error(pred, truth, 2), std::sqrt(5.0));
}

TEST(Metrics, PoolsOverSequencesBySquaresNotByMeans) {
  MarkerErrorAccumulator acc(2);
  MatrixXd truth1 = MatrixXd::Zero(1, 2), pred1(1, 2);
  pred1 << 3, 4;  // one distance of 5
  MatrixXd truth2 = MatrixXd::Zero(3, 2), pred2 = MatrixXd::Zero(3, 2);  // three of 0
  acc.add(pred1, truth1);
  acc.add(pred2, truth2);
  EXPECT_EQ(acc.count(), 4);
  EXPECT_DOUBLE_EQ(acc.rms(), std::sqrt(25.0 / 4));  // a mean of per-sequence RMS would be 2.5
}

TEST(Metrics, GapsInTruthAreSkippedNonFinitePredictionsAreNot) {
  MatrixXd truth = MatrixXd::Zero(2, 2), pred = MatrixXd::Ones(2, 2);
  truth(1, 0) = NAN;
  MarkerErrorAccumulator acc(2);
  acc.add(pred, truth);
  EXPECT_EQ(acc.count(), 1);
  EXPECT_DOUBLE_EQ(acc.rms(), std::sqrt(2.0));
  pred(0, 1) = INFINITY;
  EXPECT_FALSE(std::isfinite(rms_marker_error(pred, truth, 2)));
  EXPECT_TRUE(std::isnan(MarkerErrorAccumulator(3).rms()));
}

TEST(Metrics, ShapeErrors) {
  MatrixXd a = MatrixXd::Zero(2, 6), b = MatrixXd::Zero(3, 6), c = MatrixXd::Zero(2, 4);
  EXPECT_THROW(rms_marker_error(a, b, 3), ShapeError);
  EXPECT_THROW(rms_marker_error(c, c, 3), ShapeError);
  EXPECT_THROW(rms_marker_error(a, a, 3, 3), InvalidArgument);
  EXPECT_THROW(MarkerErrorAccumulator(4), InvalidArgument);
}

}  // namespace
}  // namespace fetrans
