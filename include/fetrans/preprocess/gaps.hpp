#pragma once
/// @file gaps.hpp
/// Gap filling: markers lost for a few frames (occlusion) are bridged in time (held at the
/// nearest valid position at either end of a take); longer gaps are reported and left as NaN.

#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/preprocess/resample.hpp"

namespace fetrans {

struct GapParams {
  int max_gap;
  Interpolation interpolation;
  FETRANS_PARAMS(GapParams)
  template <class V>
  void visit(V&& v) {
    v(param("max_gap", max_gap, 20).min(0).help("longest gap (frames) that is filled"));
    v(param("gap_interpolation", interpolation, Interpolation::Cubic)
          .choices({{"linear", Interpolation::Linear}, {"cubic", Interpolation::Cubic}})
          .help("how a gap is bridged in time, per marker"));
  }
};

/// A run of frames [first, last] (inclusive) in which one marker is missing.
struct Gap {
  Index marker = 0;
  std::string marker_name;
  Index first = 0;
  Index last = 0;
  Index length() const { return last - first + 1; }
};

/// What fill_gaps did: the gaps it bridged and those it left (longer than max_gap, or a marker
/// missing in every frame).
struct GapReport {
  std::vector<Gap> filled;
  std::vector<Gap> unfilled;
};

/// Every gap of the clip, marker by marker in time order.
std::vector<Gap> find_gaps(const MotionClip& clip);

/// Fills the gaps of at most params.max_gap frames in place, each marker's axes interpolated in
/// time from the frames around the gap (linear, or a cubic through two frames on each side where
/// they exist); a gap at the start or the end of the take holds the nearest valid position. A
/// marker with a gap in some but not all of its axes counts as missing there.
GapReport fill_gaps(MotionClip& clip, const GapParams& params = GapParams());

/// Throws InvalidArgument naming the take, the marker and its first missing frame range if any
/// of the markers `markers` (all markers when empty) still has a gap; `stage` says who needed
/// them, e.g. "Pipeline::transform (after gap filling)".
void require_no_gaps(const MotionClip& clip, const std::string& stage,
                     const std::vector<Index>& markers = {});

}  // namespace fetrans
