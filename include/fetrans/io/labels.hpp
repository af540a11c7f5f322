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

}  // namespace fetrans
