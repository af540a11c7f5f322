#pragma once
/// @file phoneme_warp.hpp
/// Alignment of an emotional take to its neutral twin through their phone labels: a
/// piecewise-linear time map through the matching phone boundaries (optionally refined by DTW
/// inside each phone), then resample() puts the emotional take on the neutral frame grid.

#include <array>
#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/labels.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

struct PhonemeWarpParams {
  std::string silences;
  double label_tolerance;
  bool dtw_in_segments;
  FETRANS_PARAMS(PhonemeWarpParams)
  template <class V>
  void visit(V&& v) {
    v(param("silences", silences, "sil,sp,spn,pau,<sil>")
          .help("comma-separated labels that are silence (compared case-insensitively; an empty "
                "label is always silence)"));
    v(param("label_tolerance", label_tolerance, 0.05)
          .min(0.0)
          .help("seconds by which the labels may end before or after the motion"));
    v(param("dtw_in_segments", dtw_in_segments, false)
          .help("refine the map by DTW of the takes' values inside each phone"));
  }
};

/// A phone label as matched: upper case, stress digits removed ("ah0" → "AH").
std::string normalise_phone(const std::string& label);

/// The knots of the time map, (neutral s, emotional s), non-decreasing in both: the starts and
/// ends of the matching phones (silences dropped). Where a pause exists in one take only, two
/// knots share a neutral (or an emotional) time, so pauses may differ.
/// Throws InvalidArgument when the tracks are malformed (naming the track and the interval) or
/// when the phone sequences differ (naming the position and both phones, with their times).
std::vector<std::array<double, 2>> phone_boundaries(const PhonemeTrack& neutral,
                                                    const PhonemeTrack& emotional,
                                                    const PhonemeWarpParams& params = PhonemeWarpParams());

/// For each neutral frame t (time t / neutral_take.fps), the fractional emotional frame it maps
/// to: piecewise linear through (0, 0), the phone boundaries and (end, end). With
/// params.dtw_in_segments, DTW of the takes' values (e.g. stabilised markers, which must have no
/// gaps) refines the map inside each segment, its ends held where the linear map puts them.
/// Throws InvalidArgument naming the take when a label track does not cover its motion (within
/// label_tolerance) or runs past it.
/// @return  #neutral frames, emotional frame indices for resample()
VectorXd phoneme_time_map(const PhonemeTrack& neutral_labels, const PhonemeTrack& emotional_labels,
                          const MotionClip& neutral_take, const MotionClip& emotional_take,
                          const PhonemeWarpParams& params = PhonemeWarpParams());

}  // namespace fetrans
