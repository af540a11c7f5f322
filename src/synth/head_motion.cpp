#include "fetrans/synth/head_motion.hpp"

#include <cmath>

#include "fetrans/core/errors.hpp"
#include "signals.hpp"

namespace fetrans::synth {

namespace {

using detail::kPi;
using detail::Wiggle;
constexpr double kDeg = kPi / 180.0;

void check(const MatrixXd& m, const HeadTrajectory& pose, const char* what) {
  if (m.rows() != pose.frames() || m.cols() % 3 != 0)
    throw ShapeError(std::string(what) + ": positions are " + std::to_string(m.rows()) + "x" +
                     std::to_string(m.cols()) + " for a pose of " + std::to_string(pose.frames()) +
                     " frames (expected #frames x (#markers * 3))");
}

}  // namespace

Eigen::Matrix3d HeadTrajectory::rotation_matrix(Index t) const {
  return Eigen::Quaterniond(rotation(t, 0), rotation(t, 1), rotation(t, 2), rotation(t, 3))
      .toRotationMatrix();
}

HeadTrajectory head_motion(Index frames, double fps, double scale, const std::vector<Nod>& nods,
                     RandomStream& rng) {
  // Resting pose in the capture volume: where the subject sits and looks.
  const Eigen::Vector3d rest_angles(4.0 * rng.normal(), 5.0 * rng.normal(), 2.0 * rng.normal());
  const Eigen::Vector3d rest_offset(20.0 * rng.normal(), 20.0 * rng.normal(), 20.0 * rng.normal());
  const Wiggle pitch(rng, 0.08, 0.7), yaw(rng, 0.05, 0.5), roll(rng, 0.05, 0.5);
  const Wiggle tx(rng, 0.05, 0.4), ty(rng, 0.05, 0.4), tz(rng, 0.05, 0.4);
  // Rotation about the top of the neck, below and behind the face.
  const Eigen::Vector3d pivot(0.0, -110.0, -50.0);
  HeadTrajectory pose;
  pose.rotation.resize(frames, 4);
  pose.translation.resize(frames, 3);
  for (Index f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / fps;
    double nod = 0.0;
    for (const Nod& n : nods) {
      const double x = (t - n.centre_s) / n.width_s;
      if (std::abs(x) < 0.5) nod += n.amplitude_deg * 0.5 * (1.0 + std::cos(2 * kPi * x));
    }
    const double p = (rest_angles.x() + scale * 1.8 * pitch(t)) * kDeg + nod * kDeg;
    const double y = (rest_angles.y() + scale * 2.2 * yaw(t)) * kDeg;
    const double r = (rest_angles.z() + scale * 1.0 * roll(t)) * kDeg;
    const Eigen::Quaterniond q = Eigen::AngleAxisd(r, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(p, Eigen::Vector3d::UnitX());
    const Eigen::Vector3d shift = rest_offset + scale * Eigen::Vector3d(5.0 * tx(t), 3.0 * ty(t), 5.0 * tz(t));
    pose.rotation.row(f) << q.w(), q.x(), q.y(), q.z();
    pose.translation.row(f) = (pivot - q.toRotationMatrix() * pivot + shift).transpose();
  }
  return pose;
}

MatrixXd apply_pose(const MatrixXd& head, const HeadTrajectory& pose) {
  check(head, pose, "apply_pose");
  MatrixXd out(head.rows(), head.cols());
  const Index markers = head.cols() / 3;
  for (Index f = 0; f < head.rows(); ++f) {
    const Eigen::Matrix3d R = pose.rotation_matrix(f);
    const Eigen::Vector3d T = pose.translation.row(f).transpose();
    for (Index m = 0; m < markers; ++m)
      out.block<1, 3>(f, m * 3) = (R * head.block<1, 3>(f, m * 3).transpose() + T).transpose();
  }
  return out;
}

MatrixXd remove_pose(const MatrixXd& world, const HeadTrajectory& pose) {
  check(world, pose, "remove_pose");
  MatrixXd out(world.rows(), world.cols());
  const Index markers = world.cols() / 3;
  for (Index f = 0; f < world.rows(); ++f) {
    const Eigen::Matrix3d Rt = pose.rotation_matrix(f).transpose();
    const Eigen::Vector3d T = pose.translation.row(f).transpose();
    for (Index m = 0; m < markers; ++m)
      out.block<1, 3>(f, m * 3) = (Rt * (world.block<1, 3>(f, m * 3).transpose() - T)).transpose();
  }
  return out;
}

}  // namespace fetrans::synth
