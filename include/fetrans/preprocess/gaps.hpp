#pragma once
/// @file gaps.hpp
/// Gap filling: markers lost for a few frames (occlusion) are bridged in time (held at the
/// nearest valid position at either end of a take); longer gaps are reported and left as NaN.
///
/// "trbm" fills a gap from a TRBM (an Iotrbm with no input, the paper's section IV) conditioned
/// on the past, as the paper suggests: see fill_gaps.

#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/preprocess/resample.hpp"

namespace fetrans {

/// How a gap is bridged: in time per marker (linear, cubic), or by a TRBM.
enum class GapMethod { Linear, Cubic, Trbm };

struct GapParams {
  int max_gap;
  GapMethod interpolation;
  FETRANS_PARAMS(GapParams)
  template <class V>
  void visit(V&& v) {
    v(param("max_gap", max_gap, 20).min(0).help("longest gap (frames) that is filled"));
    v(param("gap_interpolation", interpolation, GapMethod::Cubic)
          .choices({{"linear", GapMethod::Linear}, {"cubic", GapMethod::Cubic},
                    {"trbm", GapMethod::Trbm}})
          .help("how a gap is bridged: in time per marker (linear, cubic), or by a TRBM trained "
                "on the take's own complete frames and conditioned on the past (trbm)"));
  }
};

/// The TRBM gap filler's settings (fill_gaps), fixed: a small model of a few markers, trained
/// briefly, as each take trains its own.
inline constexpr int kTrbmNeighbours = 6;   ///< context markers besides the lost one
inline constexpr int kTrbmOrder = 3;        ///< frames of history M
inline constexpr int kTrbmHidden = 8;       ///< hidden units
inline constexpr int kTrbmEpochs = 20;      ///< CD-1 epochs
inline constexpr int kTrbmSteps = 30;       ///< mean-field steps per filled frame
inline constexpr Index kTrbmMinFrames = 50; ///< complete frames needed to train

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
///
/// "trbm": every gap is first filled by the cubic, then each marker m with a gap inside the take
/// is refilled by a TRBM trained on the take itself: its frames are [m | the kTrbmNeighbours
/// markers nearest to m] (z-scored), its training frames every run of frames in which all of
/// them were captured, its history the last kTrbmOrder frames. Through the gap, frame by frame,
/// the neighbours stay clamped at their values (captured, or cubic where they are lost too)
/// and m's coordinates follow kTrbmSteps mean-field steps v_m = ĉ_m + (W p)_m,
/// p = sigmoid(d̂ + Wᵀv), started from m's previous frame. A model conditioned on the past only
/// drifts away from where m reappears, so the mismatch of its prediction of the first frame
/// after the gap is removed linearly over the gap. Markers with fewer than kTrbmMinFrames
/// complete training frames, and gaps within kTrbmOrder frames of the start, keep the cubic.
/// Deterministic (the training seed is fixed).
GapReport fill_gaps(MotionClip& clip, const GapParams& params = GapParams());

/// Throws InvalidArgument naming the take, the marker and its first missing frame range if any
/// of the markers `markers` (all markers when empty) still has a gap; `stage` says who needed
/// them, e.g. "Pipeline::transform (after gap filling)".
void require_no_gaps(const MotionClip& clip, const std::string& stage,
                     const std::vector<Index>& markers = {});

}  // namespace fetrans
