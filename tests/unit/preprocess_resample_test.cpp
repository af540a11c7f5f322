#include "fetrans/preprocess/resample.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {
namespace {

using testing::error_of;

TEST(Resample, LinearHitsFramesAndMidpoints) {
  MatrixXd X(3, 2);
  X << 0, 10, 2, 20, 6, 40;
  VectorXd t(5);
  t << 0, 0.5, 1, 1.75, 2;
  MatrixXd expected(5, 2);
  expected << 0, 10, 1, 15, 2, 20, 5, 35, 6, 40;
  EXPECT_EIGEN_NEAR(resample(X, t), expected, 1e-15);
}

TEST(Resample, CubicReproducesQuadraticsAwayFromTheEnds) {
  VectorXd frames = VectorXd::LinSpaced(10, 0, 9);
  MatrixXd X(10, 1);
  X.col(0) = (3 * frames.array().square() - 2 * frames.array() + 1).matrix();
  VectorXd t = VectorXd::LinSpaced(29, 1, 8);  // quarter frames, interior segments only
  MatrixXd expected(29, 1);
  expected.col(0) = (3 * t.array().square() - 2 * t.array() + 1).matrix();
  // Central-difference tangents are exact for a quadratic, so the cubic is too (round-off).
  EXPECT_EIGEN_NEAR(resample(X, t, Interpolation::Cubic), expected, 1e-12);
  // Linear interpolation is not: at t = 1.5 it is off by 3 · 0.5 · 0.5 = 0.75.
  EXPECT_NEAR(resample(X, t, Interpolation::Linear)(2, 0) - expected(2, 0), 0.75, 1e-12);
}

TEST(Resample, TimesOutsideTheClipAreClampedAndNanIsRefused) {
  MatrixXd X(2, 1);
  X << 1, 3;
  VectorXd t(2);
  t << -0.4, 1.3;
  EXPECT_EIGEN_NEAR(resample(X, t), Eigen::Vector2d(1, 3), 0.0);
  t(1) = NAN;
  EXPECT_EQ(error_of([&] { resample(X, t); }), "resample: time 1 is not finite");
  EXPECT_EQ(error_of([&] { resample(MatrixXd(0, 1), t); }), "resample: the input has no frames");
}

TEST(Resample, ClipKeepsNamesAndTakesTheNewRate) {
  MotionClip clip;
  clip.dims = 2;
  clip.fps = 120;
  clip.marker_names = {"A"};
  clip.source = "emotional.trc";
  clip.data.resize(3, 2);
  clip.data << 0, 0, 1, 2, 2, 4;
  VectorXd t(2);
  t << 0.5, 1.5;
  const MotionClip out = resample(clip, t, 100.0);
  EXPECT_EQ(out.marker_names, clip.marker_names);
  EXPECT_EQ(out.source, "emotional.trc");
  EXPECT_DOUBLE_EQ(out.fps, 100.0);
  MatrixXd expected(2, 2);
  expected << 0.5, 1, 1.5, 3;
  EXPECT_EIGEN_NEAR(out.data, expected, 1e-15);
}

}  // namespace
}  // namespace fetrans
