#pragma once
/// @file face.hpp
/// The face template: 103 named markers laid out like a VICON facial marker set, in a
/// head-fixed frame (mm; x towards the subject's left, y up, z out of the face), and the
/// per-speaker variation of it.

#include <cstdint>
#include <string>
#include <vector>

#include "fetrans/core/types.hpp"

namespace fetrans::synth {

/// Number of markers of the synthetic marker set.
inline constexpr Index kMarkerCount = 103;

/// Which lip a marker sits on; the jaw and lip closure act on the two lips differently even
/// though their markers lie a few millimetres apart.
enum class LipSide { None, Upper, Lower, Corner };

/// One marker of the template.
struct MarkerInfo {
  std::string name;
  std::string group;     ///< forehead, skull, nose_bridge, nose, brows, eyelids, cheeks, ...
  bool stable = false;   ///< rigid with the skull (used for stabilisation)
  LipSide lip = LipSide::None;
  bool inner_lip = false;  ///< on the inner lip contour (occluded more often)
};

/// Style of one speaker: how widely they articulate and how fast they speak.
struct SpeakerStyle {
  double jaw_gain = 1.0;    ///< multiplies articulatory jaw opening
  double lip_gain = 1.0;    ///< multiplies articulatory lip gestures
  double rate = 1.0;        ///< multiplies phone durations (> 1: slower)
  double expressivity = 1.0;  ///< multiplies tonic expressions
};

/// A speaker's face at rest and their style.
struct Face {
  MatrixXd rest;            ///< #markers × 3, mm, head-fixed frame
  Eigen::Vector3d jaw_pivot;  ///< a point on the jaw's rotation axis (the axis is x), mm
  SpeakerStyle style;
};

/// The marker set in file order (names, groups, stable and lip flags).
const std::vector<MarkerInfo>& marker_set();

/// The marker names in file order.
std::vector<std::string> marker_names();

/// Indices of the stable (rigid) markers, in file order.
std::vector<Index> stable_markers();

/// The average face (#markers × 3, mm) before any speaker variation.
Face template_face();

/// The face of speaker `speaker` for corpus seed `seed`: overall scale, proportions (face
/// width and height, eye spacing, mouth width), a smooth asymmetry and per-marker placement
/// offsets on the skin (about a millimetre), and the speaker's articulation style.
Face speaker_face(std::uint64_t seed, int speaker);

}  // namespace fetrans::synth
