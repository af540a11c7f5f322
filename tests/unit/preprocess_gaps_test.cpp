#include "fetrans/preprocess/gaps.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"

namespace fetrans {
namespace {

// Two 3D markers over 40 frames: A moves on a line, B on a smooth curve.
MotionClip two_markers() {
  MotionClip clip;
  clip.dims = 3;
  clip.marker_names = {"LINE", "CURVE"};
  clip.source = "gappy.c3d";
  clip.data.resize(40, 6);
  for (Index t = 0; t < 40; ++t) {
    const double u = static_cast<double>(t);
    clip.data.row(t) << 2 * u, -u, 5, 10 * std::sin(0.2 * u), 10 * std::cos(0.15 * u), u * u / 40;
  }
  return clip;
}

TEST(Gaps, FindGapsListsRunsPerMarker) {
  MotionClip clip = two_markers();
  clip.data.block(5, 0, 3, 3).setConstant(NAN);
  clip.data(20, 4) = NAN;  // one axis missing is a missing marker
  const auto gaps = find_gaps(clip);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].marker_name, "LINE");
  EXPECT_EQ(gaps[0].first, 5);
  EXPECT_EQ(gaps[0].last, 7);
  EXPECT_EQ(gaps[1].marker, 1);
  EXPECT_EQ(gaps[1].first, 20);
  EXPECT_EQ(gaps[1].length(), 1);
}

TEST(Gaps, LinearFillIsExactOnALine) {
  const MotionClip truth = two_markers();
  MotionClip clip = truth;
  clip.data.block(10, 0, 6, 3).setConstant(NAN);
  GapParams params;
  params.interpolation = GapMethod::Linear;
  const GapReport report = fill_gaps(clip, params);
  ASSERT_EQ(report.filled.size(), 1u);
  EXPECT_TRUE(report.unfilled.empty());
  EXPECT_EIGEN_NEAR(clip.data, truth.data, 1e-12);
}

TEST(Gaps, CubicFillFollowsCurvesBetterThanLinear) {
  const MotionClip truth = two_markers();
  MotionClip cubic = truth, linear = truth;
  cubic.data.block(12, 3, 8, 3).setConstant(NAN);
  linear.data.block(12, 3, 8, 3).setConstant(NAN);
  GapParams params;
  fill_gaps(cubic, params);
  params.interpolation = GapMethod::Linear;
  fill_gaps(linear, params);
  const double cubic_error = (cubic.data - truth.data).cwiseAbs().maxCoeff();
  const double linear_error = (linear.data - truth.data).cwiseAbs().maxCoeff();
  EXPECT_LT(cubic_error, 0.5 * linear_error);
  // An 8-frame gap on a curve of amplitude 10: the cubic stays within a quarter millimetre.
  EXPECT_LT(cubic_error, 0.25);
}

TEST(Gaps, EdgeGapsHoldTheNearestPosition) {
  const MotionClip truth = two_markers();
  MotionClip clip = truth;
  clip.data.block(0, 0, 2, 3).setConstant(NAN);   // at the start
  clip.data.block(37, 3, 3, 3).setConstant(NAN);  // at the end
  const GapReport report = fill_gaps(clip);
  EXPECT_EQ(report.filled.size(), 2u);
  EXPECT_EIGEN_NEAR(clip.data.block(0, 0, 2, 3), truth.data.block(2, 0, 1, 3).replicate(2, 1), 0.0);
  EXPECT_EIGEN_NEAR(clip.data.block(37, 3, 3, 3), truth.data.block(36, 3, 1, 3).replicate(3, 1), 0.0);
}

TEST(Gaps, LongGapsAreReportedAndLeft) {
  MotionClip clip = two_markers();
  clip.data.block(0, 0, 22, 3).setConstant(NAN);   // at the start, longer than max_gap (20)
  clip.data.block(10, 3, 22, 3).setConstant(NAN);  // longer than max_gap
  const GapReport report = fill_gaps(clip);
  EXPECT_TRUE(report.filled.empty());
  ASSERT_EQ(report.unfilled.size(), 2u);
  EXPECT_EQ(report.unfilled[1].marker_name, "CURVE");
  EXPECT_EQ(report.unfilled[1].first, 10);
  EXPECT_EQ(report.unfilled[1].last, 31);
  EXPECT_TRUE(std::isnan(clip.data(15, 4)));
  try {
    require_no_gaps(clip, "Pipeline::prepare");
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(),
                 "Pipeline::prepare: take 'gappy.c3d' has NaN left in marker 'LINE' at frames "
                 "0-21 (2 gap(s) in all)");
  }
  EXPECT_NO_THROW(require_no_gaps(two_markers(), "check"));
  MotionClip lost = two_markers();
  lost.data.middleCols(3, 3).setConstant(NAN);  // missing throughout: nothing to fill from
  GapParams any;
  any.max_gap = 1000;
  EXPECT_EQ(fill_gaps(lost, any).unfilled.size(), 1u);
}

TEST(Gaps, ParamsAreDeclaredOnce) {
  GapParams p;
  EXPECT_EQ(params_to_json(p).dump(), R"({"max_gap":20,"gap_interpolation":"cubic"})");
  set_param(p, "gap_interpolation", "linear");
  EXPECT_EQ(p.interpolation, GapMethod::Linear);
  p.max_gap = -1;
  MotionClip clip = two_markers();
  EXPECT_THROW(fill_gaps(clip, p), InvalidArgument);
}

}  // namespace
}  // namespace fetrans
