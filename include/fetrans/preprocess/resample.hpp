#pragma once
/// @file resample.hpp
/// Resampling of sequences at fractional frame times: the emotional take on the neutral frame
/// grid through a time map, or a gap bridged in time.

#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

/// How values between two frames are interpolated.
enum class Interpolation {
  Linear,  ///< straight line between the two neighbouring frames
  Cubic    ///< Catmull-Rom cubic (passes through the frames, continuous first derivative)
};

/// Values of X at fractional row indices. Times outside [0, #rows − 1] are clamped to the first
/// or last row (a time map may reach a fraction of a frame past either end); NaN values of X
/// propagate to the rows that use them.
/// @param X      #frames × #dims, one row per frame
/// @param times  #out, fractional row indices into X, each finite
/// @return       #out × #dims
/// Throws ShapeError for an empty X and InvalidArgument for a non-finite time.
MatrixXd resample(const Eigen::Ref<const MatrixXd>& X, const Eigen::Ref<const VectorXd>& times,
                  Interpolation interpolation = Interpolation::Linear);

/// The clip at fractional frame indices `times` (see resample() above); the result has
/// times.size() frames at `fps` frames per second and keeps the marker names and the source.
MotionClip resample(const MotionClip& clip, const Eigen::Ref<const VectorXd>& times, double fps,
                    Interpolation interpolation = Interpolation::Linear);

}  // namespace fetrans
