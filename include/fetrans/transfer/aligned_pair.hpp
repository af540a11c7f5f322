#pragma once
/// @file aligned_pair.hpp
/// One training or evaluation pair after stabilisation and time alignment.

#include <string>

#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

/// A neutral take and its emotional twin, both stabilised (head motion removed, in the
/// reference frame's coordinates), the emotional one resampled on the neutral take's frames, so
/// that frame t of one matches frame t of the other. The emotional clip is the truth the
/// evaluation measures against.
struct AlignedPair {
  std::string id;        ///< e.g. "s01_0012" (speaker and sentence)
  MotionClip neutral;    ///< the model's input side
  MotionClip emotional;  ///< the model's output side, same frames and fps as `neutral`
};

}  // namespace fetrans
