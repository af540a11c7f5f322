#pragma once
/// @file labels.hpp
/// Time-aligned labels (phonemes, words) as forced aligners write them.

#include <string>
#include <vector>

namespace fetrans {

/// One labelled interval, times in seconds; start == end for a point.
struct LabelInterval {
  double start = 0.0;
  double end = 0.0;
  std::string label;
};

/// A sequence of non-overlapping intervals in time order: the phones (or words) of one take.
struct PhonemeTrack {
  std::vector<LabelInterval> intervals;
  std::string source;  ///< where it came from (a path and tier), for messages
};

/// A named tier of a TextGrid: intervals, or points (start == end) when is_point_tier.
struct LabelTier {
  std::string name;
  bool is_point_tier = false;
  std::vector<LabelInterval> intervals;
};

/// True for the labels aligners give to silence and unknown words: "", "sil", "sp", "spn"
/// (case-insensitive, surrounding spaces ignored).
bool is_silence_label(const std::string& label);

/// The track without its silence intervals (is_silence_label).
PhonemeTrack without_silence(const PhonemeTrack& track);

/// An ARPAbet phone without its stress digit: "AH0" -> "AH", "IY1" -> "IY"; others unchanged.
std::string strip_stress(const std::string& phone);

/// The track with strip_stress() applied to every label.
PhonemeTrack with_stress_stripped(const PhonemeTrack& track);

/// Throws ParseError naming track.source when the track ends after `duration_s` (the length
/// of the motion it labels) by more than `tolerance_s` seconds.
void check_track_fits(const PhonemeTrack& track, double duration_s, double tolerance_s);

}  // namespace fetrans
