#pragma once
/// @file motion_clip.hpp
/// MotionClip: one take of marker motion, the value every reader returns and every writer takes.

#include <string>
#include <vector>

#include "fetrans/core/types.hpp"

namespace fetrans {

/// One take of marker motion in millimetres (readers convert), one row per frame.
/// Column `m * dims + a` holds axis a (x, y[, z]) of marker m; a gap is NaN in all of a
/// marker's axes for that frame.
struct MotionClip {
  MatrixXd data;                          ///< #frames × (#markers · dims), mm, NaN = gap
  int dims = 3;                           ///< 2 (x, y tracking) or 3 (mocap)
  double fps = 100.0;                     ///< frames per second
  std::vector<std::string> marker_names;  ///< one per marker, in column order
  std::string source;                     ///< where it came from (a path), for messages

  Index frames() const { return data.rows(); }
  Index markers() const { return static_cast<Index>(marker_names.size()); }

  /// The dims columns of marker m (#frames × dims).
  auto marker(Index m) { return data.middleCols(m * dims, dims); }
  auto marker(Index m) const { return data.middleCols(m * dims, dims); }

  /// True where marker m is missing in frame t.
  bool is_gap(Index t, Index m) const;
  /// Number of (frame, marker) cells that are gaps.
  Index gap_count() const;

  /// Index of the marker called `name`, matched exactly or after removing a Vicon-style
  /// `Subject:` prefix from either side; -1 when absent.
  Index find_marker(const std::string& name) const;

  /// A clip with just the named markers, in the order given. Throws InvalidArgument naming
  /// the first marker that is missing (and the source).
  MotionClip select(const std::vector<std::string>& names) const;

  /// Throws ShapeError unless dims is 2 or 3, the columns match markers × dims, fps > 0 and the
  /// names are unique.
  void validate() const;
};

/// `name` without a Vicon-style `Subject:` prefix (the text up to the last ':').
std::string strip_subject_prefix(const std::string& name);

}  // namespace fetrans
