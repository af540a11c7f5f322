#pragma once
/// @file head_motion.hpp
/// Rigid head motion: a smooth random rotation about the neck (a few degrees) and translation
/// (a few centimetres), with nods added on stressed syllables.

#include <vector>

#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans::synth {

/// The head pose of each frame: world = R(t) · head + T(t).
struct HeadTrajectory {
  MatrixXd rotation;     ///< #frames × 4, unit quaternion (w, x, y, z)
  MatrixXd translation;  ///< #frames × 3, mm

  Index frames() const { return rotation.rows(); }
  Eigen::Matrix3d rotation_matrix(Index t) const;
};

/// A nod: a pitch pulse (head down and back up), raised-cosine shaped.
struct Nod {
  double centre_s;
  double width_s;
  double amplitude_deg;
};

/// Smooth random head motion for one take.
/// @param scale  1 = about 2 degrees and 5 mm of motion around a random resting pose
HeadTrajectory head_motion(Index frames, double fps, double scale, const std::vector<Nod>& nods,
                     RandomStream& rng);

/// Applies the pose to head-fixed positions.
/// @param head  #frames × (#markers · 3), head-fixed frame
/// @return      #frames × (#markers · 3), world frame
MatrixXd apply_pose(const MatrixXd& head, const HeadTrajectory& pose);

/// The inverse of apply_pose: world positions back into the head-fixed frame.
MatrixXd remove_pose(const MatrixXd& world, const HeadTrajectory& pose);

}  // namespace fetrans::synth
