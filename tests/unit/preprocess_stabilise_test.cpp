#include "fetrans/preprocess/stabilise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::error_of;

Eigen::Matrix3d rotation(double ax, double ay, double az) {
  return (Eigen::AngleAxisd(az, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(ay, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(ax, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double angle_between(const MatrixXd& A, const MatrixXd& B) {
  const double c = ((A.transpose() * B).trace() - 1.0) / 2.0;
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}

// A face of 5 stable markers (first) and 10 moving ones, under a smooth head motion that is the
// identity at frame 0, plus Gaussian marker noise. The truth is kept for comparison.
struct SyntheticTake {
  MotionClip clip;
  MotionClip face;                  // the markers without head motion or noise
  std::vector<Eigen::Matrix3d> R;   // true head rotation per frame
  std::vector<Eigen::Vector3d> b;   // true head translation per frame
  MarkerRoles roles;
};

SyntheticTake make_take(Index frames, double noise_mm, std::uint64_t seed) {
  RandomStream rng(seed, {1});
  const Index stable = 5, moving = 10, markers = stable + moving;
  MatrixXd base(markers, 3);
  for (Index m = 0; m < markers; ++m)
    for (int a = 0; a < 3; ++a) base(m, a) = 150.0 * (rng.uniform() - 0.5);
  SyntheticTake take;
  take.face.dims = take.clip.dims = 3;
  take.face.fps = take.clip.fps = 100;
  take.clip.source = "synthetic/neutral.c3d";
  for (Index m = 0; m < markers; ++m) {
    const std::string name = (m < stable ? "STABLE" : "FACE") + std::to_string(m);
    take.clip.marker_names.push_back(name);
    if (m < stable) take.roles.stable.push_back(name);
  }
  take.face.marker_names = take.clip.marker_names;
  take.clip.data.resize(frames, markers * 3);
  take.face.data.resize(frames, markers * 3);
  for (Index t = 0; t < frames; ++t) {
    const double u = static_cast<double>(t) / 100.0;
    const Eigen::Matrix3d R = rotation(0.08 * std::sin(1.3 * u), 0.06 * std::sin(0.7 * u + 0.2) -
                                                                     0.06 * std::sin(0.2),
                                       0.05 * std::sin(2.1 * u));
    const Eigen::Vector3d b(20 * std::sin(0.9 * u), 10 * std::sin(1.7 * u), 5 * std::sin(0.4 * u));
    take.R.push_back(R);
    take.b.push_back(b);
    for (Index m = 0; m < markers; ++m) {
      Eigen::Vector3d p = base.row(m).transpose();
      if (m >= stable) p += 4.0 * std::sin(3.0 * u + m) * Eigen::Vector3d(0.3, 1.0, 0.2);
      take.face.data.block(t, m * 3, 1, 3) = p.transpose();
      const Eigen::Vector3d x = R * p + b;
      for (int a = 0; a < 3; ++a) take.clip.data(t, m * 3 + a) = x(a) + noise_mm * rng.normal();
    }
  }
  return take;
}

TEST(FitPose, RigidKnownAnswer) {
  MatrixXd P(5, 3);
  P << 0, 0, 0, 100, 0, 0, 0, 80, 0, 0, 0, 60, 30, 40, 50;
  const Eigen::Matrix3d R = rotation(0.3, -0.2, 0.9);
  const Eigen::Vector3d b(10, -20, 30);
  const MatrixXd Q = (P * R.transpose()).rowwise() + b.transpose();
  const PoseFit fit = fit_pose(P, Q, StabiliseMethod::Rigid);
  // Exact data: only round-off separates the fit from the truth.
  EXPECT_EIGEN_NEAR(fit.linear, MatrixXd(R), 1e-12);
  EXPECT_EIGEN_NEAR(fit.translation, VectorXd(b), 1e-10);
  EXPECT_DOUBLE_EQ(fit.scale, 1.0);
}

TEST(FitPose, SimilarityRecoversScale) {
  MatrixXd P(4, 3);
  P << 0, 0, 0, 100, 0, 0, 0, 80, 0, 0, 0, 60;
  const Eigen::Matrix3d R = rotation(-0.4, 0.1, 0.2);
  const MatrixXd Q = ((1.3 * P * R.transpose()).rowwise() + Eigen::RowVector3d(1, 2, 3));
  const PoseFit fit = fit_pose(P, Q, StabiliseMethod::Similarity);
  EXPECT_NEAR(fit.scale, 1.3, 1e-12);
  EXPECT_EIGEN_NEAR(fit.linear, MatrixXd(1.3 * R), 1e-12);
  EXPECT_EIGEN_NEAR(fit.translation, Eigen::Vector3d(1, 2, 3), 1e-10);
}

// Umeyama's point of departure from Arun et al.: with reflected data the least-squares
// orthogonal matrix is a reflection; the fit must still return a rotation. Checked against a
// brute-force search over the angle (2D), where scale and translation follow in closed form.
TEST(FitPose, ReflectedDataGivesTheBestProperRotation) {
  MatrixXd P(3, 2), Q(3, 2);
  P << 0, 0, 1, 0, 0, 2;
  Q << 0, 0, -1, 0, 0, 2;  // the mirror image of P
  const PoseFit fit = fit_pose(P, Q, StabiliseMethod::Similarity);
  EXPECT_NEAR(fit.linear.determinant() / (fit.scale * fit.scale), 1.0, 1e-12);
  auto cost = [&](double theta) {
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(theta).toRotationMatrix();
    const MatrixXd Pr = P * R.transpose();
    const MatrixXd pc = Pr.rowwise() - Pr.colwise().mean(), qc = Q.rowwise() - Q.colwise().mean();
    // The best scale for this angle; a negative one would be the rotation by θ + π.
    const double s = std::max(0.0, (pc.array() * qc.array()).sum() / pc.squaredNorm());
    return (qc - s * pc).squaredNorm();
  };
  double best = 0, best_cost = INFINITY;
  for (int k = 0; k < 20000; ++k) {
    const double theta = -kPi + 2 * kPi * k / 20000.0;
    if (cost(theta) < best_cost) best_cost = cost(theta), best = theta;
  }
  const MatrixXd R = fit.linear / fit.scale;
  // The grid step is 3e-4 rad; the optimum is found to within it.
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), best, 1e-3);
  const MatrixXd residual = Q - ((P * fit.linear.transpose()).rowwise() + fit.translation.transpose());
  EXPECT_LE(residual.squaredNorm(), best_cost + 1e-12);  // never worse than the search
}

TEST(FitPose, AffineKnownAnswer2DAnd3D) {
  MatrixXd P2(4, 2);
  P2 << 0, 0, 50, 0, 0, 40, 30, 30;
  Eigen::Matrix2d A2;
  A2 << 1.1, 0.2, -0.15, 0.9;
  const MatrixXd Q2 = (P2 * A2.transpose()).rowwise() + Eigen::RowVector2d(5, -7);
  const PoseFit f2 = fit_pose(P2, Q2, StabiliseMethod::Affine);
  EXPECT_EIGEN_NEAR(f2.linear, MatrixXd(A2), 1e-12);
  EXPECT_EIGEN_NEAR(f2.translation, Eigen::Vector2d(5, -7), 1e-10);

  MatrixXd P3(5, 3);
  P3 << 0, 0, 0, 100, 0, 0, 0, 80, 0, 0, 0, 60, 20, 30, 40;
  Eigen::Matrix3d A3;
  A3 << 1.0, 0.1, 0.0, -0.2, 0.95, 0.05, 0.03, 0.0, 1.1;
  const MatrixXd Q3 = (P3 * A3.transpose()).rowwise() + Eigen::RowVector3d(1, 2, 3);
  EXPECT_EIGEN_NEAR(fit_pose(P3, Q3, StabiliseMethod::Affine).linear, MatrixXd(A3), 1e-12);
}

TEST(FitPose, DegenerateAndTooFewPointsAreRefused) {
  MatrixXd line(4, 3);
  line << 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3;
  EXPECT_EQ(error_of([&] { fit_pose(line, line, StabiliseMethod::Rigid); }),
            "fit_pose: the 4 points are degenerate (collinear) for a rigid fit");
  MatrixXd plane(4, 3);
  plane << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  EXPECT_EQ(error_of([&] { fit_pose(plane, plane, StabiliseMethod::Affine); }),
            "fit_pose: the 4 points are degenerate (collinear or coplanar) for an affine fit");
  EXPECT_EQ(error_of([&] { fit_pose(plane.topRows(3), plane.topRows(3), StabiliseMethod::Affine); }),
            "fit_pose: an affine fit needs at least 4 points, got 3");
}

TEST(Stabilise, RecoversHeadPoseUnderNoise) {
  const SyntheticTake take = make_take(400, 0.2, testing::test_seed());
  StabiliseParams params;
  params.reference_frame = 0;
  Stabiliser stabiliser(take.roles, params);
  stabiliser.fit(take.clip);
  const StabiliseResult r = stabiliser.apply(take.clip);
  ASSERT_EQ(r.pose.frames(), 400);
  EXPECT_TRUE(r.interpolated.empty());
  double worst_angle = 0, worst_shift = 0, worst_face = 0;
  for (Index t = 0; t < 400; ++t) {
    worst_angle = std::max(worst_angle, angle_between(r.pose.rotation_at(t), take.R[t]));
    EXPECT_NEAR(r.pose.rotation_at(t).determinant(), 1.0, 1e-12);
    worst_shift = std::max(
        worst_shift, (r.pose.translation.row(t).transpose() - take.b[t]).norm());
    worst_face = std::max(worst_face,
                          (r.clip.data.row(t) - take.face.data.row(t)).cwiseAbs().maxCoeff());
  }
  // 0.2 mm noise on markers ~100 mm apart: about 0.1 degree of rotation error at most; the
  // issue asks for 0.5. Positions: a few times the noise, including the reference frame's own.
  EXPECT_LT(worst_angle, 0.5);
  EXPECT_LT(worst_shift, 2.0);
  EXPECT_LT(worst_face, 3.0);
  // The stable markers' residual is at the noise level (RMS of 3D noise of 0.2 mm per axis
  // is 0.35 mm, doubled by the noise in the reference frame).
  EXPECT_LT(r.residual.maxCoeff(), 1.0);
}

TEST(Stabilise, ApplyHeadMotionUndoesStabilisation) {
  const SyntheticTake take = make_take(50, 0.2, testing::test_seed() + 1);
  for (auto method : {StabiliseMethod::Rigid, StabiliseMethod::Similarity, StabiliseMethod::Affine}) {
    StabiliseParams params;
    params.method = method;
    Stabiliser stabiliser(take.roles, params);
    stabiliser.fit(take.clip);
    const StabiliseResult r = stabiliser.apply(take.clip);
    // Forward and back through the same 3x3 maps: round-off only.
    EXPECT_EIGEN_NEAR(apply_head_motion(r.clip, r.pose).data, take.clip.data, 1e-9);
  }
}

TEST(Stabilise, FramesWithTooFewStableMarkersAreInterpolatedOrRefused) {
  SyntheticTake take = make_take(120, 0.0, testing::test_seed() + 2);
  for (Index m = 0; m < 3; ++m) take.clip.data.block(40, m * 3, 6, 3).setConstant(NAN);
  Stabiliser stabiliser(take.roles);
  stabiliser.fit(take.clip);
  const StabiliseResult r = stabiliser.apply(take.clip);
  ASSERT_EQ(r.interpolated.size(), 1u);
  EXPECT_EQ(r.interpolated[0].first, 40);
  EXPECT_EQ(r.interpolated[0].last, 45);
  EXPECT_TRUE(std::isnan(r.residual(42)));
  // The head turns by about 0.05 degrees per frame: slerp over 7 frames stays far below 0.1.
  for (Index t = 40; t <= 45; ++t) EXPECT_LT(angle_between(r.pose.rotation_at(t), take.R[t]), 0.1);

  StabiliseParams fail;
  fail.missing = MissingPose::Fail;
  Stabiliser strict(take.roles, fail);
  strict.fit(take.clip);
  EXPECT_EQ(error_of([&] { strict.apply(take.clip); }),
            "Stabiliser::apply: take 'synthetic/neutral.c3d': frames 40-45 have fewer than 3 "
            "valid stable markers in a usable layout");
}

TEST(Stabilise, Affine2DTrackingRecoversTheTransform) {
  // 2D tracking: 6 markers, 3 of them stable, under a known per-frame affine map.
  MotionClip clip;
  clip.dims = 2;
  clip.marker_names = {"S1", "S2", "S3", "F1", "F2", "F3"};
  MatrixXd base(6, 2);
  base << 0, 0, 60, 0, 30, 50, 10, 20, 40, 25, 25, 10;
  const Index frames = 30;
  clip.data.resize(frames, 12);
  std::vector<Eigen::Matrix2d> A(frames);
  for (Index t = 0; t < frames; ++t) {
    A[t] << 1 + 0.01 * t, 0.002 * t, -0.003 * t, 1 - 0.005 * t;
    const Eigen::Vector2d b(0.5 * t, -0.2 * t);
    for (Index m = 0; m < 6; ++m)
      clip.data.block(t, 2 * m, 1, 2) = (A[t] * base.row(m).transpose() + b).transpose();
  }
  StabiliseParams params;
  params.method = StabiliseMethod::Affine;
  Stabiliser stabiliser({{"S1", "S2", "S3"}, {}, {}}, params);
  stabiliser.fit(clip);
  const StabiliseResult r = stabiliser.apply(clip);
  for (Index t = 0; t < frames; ++t) {
    EXPECT_EIGEN_NEAR(r.pose.linear_at(t), MatrixXd(A[t]), 1e-10);
    for (Index m = 0; m < 6; ++m)  // every marker back at its frame-0 position
      EXPECT_EIGEN_NEAR(r.clip.data.block(t, 2 * m, 1, 2), base.row(m), 1e-9);
  }
}

TEST(Stabilise, ReferenceIsTheMostClosedMouthWhenLipsAreNamed) {
  SyntheticTake take = make_take(60, 0.0, testing::test_seed() + 3);
  take.roles.upper_lip = {"FACE5"};
  take.roles.lower_lip = {"FACE6"};
  // Put the lower lip 12 mm under the upper one, closing to 1 mm at frame 37.
  for (Index t = 0; t < 60; ++t) {
    const double gap = 1.0 + 0.02 * static_cast<double>((t - 37) * (t - 37));
    take.clip.data.block(t, 18, 1, 3) =
        take.clip.data.block(t, 15, 1, 3) + Eigen::RowVector3d(0, -gap, 0);
  }
  Stabiliser stabiliser(take.roles);
  stabiliser.fit(take.clip);
  EXPECT_EQ(stabiliser.reference_frame(), 37);

  MarkerRoles no_lips = take.roles;
  no_lips.upper_lip.clear();
  no_lips.lower_lip.clear();
  take.clip.data(0, 0) = NAN;  // the first frame lacks a stable marker: the next one is used
  Stabiliser plain(no_lips);
  plain.fit(take.clip);
  EXPECT_EQ(plain.reference_frame(), 1);
}

TEST(Stabilise, BadInputNamesTheTakeAndTheMarker) {
  SyntheticTake take = make_take(10, 0.0, testing::test_seed() + 4);
  MarkerRoles roles = take.roles;
  roles.stable.push_back("NOSE_TIP");
  EXPECT_EQ(error_of([&] { Stabiliser(roles).fit(take.clip); }),
            "Stabiliser::fit: take 'synthetic/neutral.c3d' has no marker 'NOSE_TIP'");
  StabiliseParams late;
  late.reference_frame = 10;
  EXPECT_EQ(error_of([&] { Stabiliser(take.roles, late).fit(take.clip); }),
            "Stabiliser::fit: reference_frame (10) is past the last frame of take "
            "'synthetic/neutral.c3d' (10 frames)");
  EXPECT_EQ(error_of([&] { Stabiliser({{"A", "B"}, {}, {}}); }),
            "Stabiliser: 2 stable markers given; at least 3 are needed");
  EXPECT_EQ(error_of([&] { Stabiliser(take.roles).apply(take.clip); }),
            "Stabiliser::apply: the stabiliser has not been fitted");
  Stabiliser s(take.roles);
  s.fit(take.clip);
  MotionClip other = take.clip;
  other.source = "synthetic/happy.c3d";
  other.marker_names[2] = "RENAMED";
  EXPECT_EQ(error_of([&] { s.apply(other); }),
            "Stabiliser::apply: take 'synthetic/happy.c3d' has no marker 'STABLE2'");
  EXPECT_EQ(error_of([&] { s.apply(other.select({})); }),
            "Stabiliser::apply: take 'synthetic/happy.c3d' has no marker 'STABLE0'");
  MotionClip empty = take.clip;
  empty.data.resize(0, empty.data.cols());
  EXPECT_EQ(error_of([&] { s.apply(empty); }),
            "Stabiliser::apply: take 'synthetic/neutral.c3d' has no frames");
  // Every stable marker lost: nothing to interpolate from.
  other = take.clip;
  for (Index m = 0; m < 5; ++m) other.data.middleCols(3 * m, 3).setConstant(NAN);
  EXPECT_EQ(error_of([&] { s.apply(other); }),
            "Stabiliser::apply: take 'synthetic/neutral.c3d': frames 0-9 have fewer than 3 valid "
            "stable markers in a usable layout (no frame can be fitted)");
}

TEST(Stabilise, JsonRoundTripKeepsTheReference) {
  const SyntheticTake take = make_take(20, 0.1, testing::test_seed() + 5);
  StabiliseParams params;
  params.method = StabiliseMethod::Similarity;
  Stabiliser s(take.roles, params);
  s.fit(take.clip);
  const Stabiliser back = Stabiliser::from_json(nlohmann::json::parse(s.to_json().dump()));
  EXPECT_EQ(back.to_json().dump(), s.to_json().dump());
  EXPECT_EIGEN_NEAR(back.apply(take.clip).clip.data, s.apply(take.clip).clip.data, 0.0);
}

}  // namespace
}  // namespace fetrans
