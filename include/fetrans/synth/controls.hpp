#pragma once
/// @file controls.hpp
/// Articulatory and expressive controls in the spirit of FACS action units, and the
/// deformation they cause. Each control moves markers through a smooth spatial influence field
/// computed from the speaker's rest face; the jaw is a rotation about the jaw axis (marker
/// paths are arcs), and lip closure brings the lips into contact whatever the jaw does.

#include <array>
#include <utility>
#include <string>

#include "fetrans/core/types.hpp"
#include "fetrans/synth/face.hpp"

namespace fetrans::synth {

/// The controls. Activations are dimensionless, about 0..1 (squint may be negative: eyes
/// widened).
enum class Control : int {
  JawOpen,          ///< rotation about the jaw axis, 1 = 15 degrees
  LipRound,         ///< corners drawn in, lips forward (pucker)
  LipProtrude,      ///< lips forward and everted (SH, CH)
  LipSpread,        ///< corners drawn back and out (IY)
  LipClose,         ///< lips brought into contact (P, B, M)
  LipPress,         ///< lips pressed together and rolled in
  LabioDental,      ///< lower lip raised to the upper teeth (F, V)
  UpperLipRaise,    ///< levator labii
  LowerLipDepress,  ///< depressor labii
  CornerPull,       ///< zygomaticus major: the smile
  CornerDepress,    ///< depressor anguli oris
  CheekRaise,       ///< cheeks and lower lids up
  InnerBrowRaise,
  OuterBrowRaise,
  BrowLower,        ///< corrugator: brows down and together
  NoseWrinkle,
  Squint,           ///< lids narrowed (negative: widened)
  Blink,            ///< 1 = lids closed
};

inline constexpr int kControlCount = 18;

/// A value per control.
using ControlVector = Eigen::Matrix<double, kControlCount, 1>;

/// The control's name, e.g. "jaw_open".
const char* control_name(Control c);

/// The influence fields of one face: everything the deformation needs, computed once per
/// speaker.
class FaceRig {
 public:
  explicit FaceRig(const Face& face);

  /// Marker positions for the activations of each frame.
  /// @param activations  #frames × kControlCount, one row per frame
  /// @return             #frames × (#markers · 3), head-fixed frame, mm
  MatrixXd deform(const MatrixXd& activations) const;

  const Face& face() const { return face_; }

 private:
  void deform_frame(const ControlVector& a, double* out) const;

  Face face_;
  MatrixXd linear_;          // (#markers · 3) × kControlCount: displacement per unit activation
  VectorXd jaw_weight_;      // per marker: fraction of the jaw rotation it follows
  VectorXd upper_weight_;    // per marker: 1 on the upper lip, 0 on the lower, between at corners
  VectorXd closure_weight_;  // per marker: how much of the local lip gap closure removes
  std::array<Index, 5> inner_upper_{}, inner_lower_{};  // inner lip pairs, same x
  Eigen::Matrix<Index, Eigen::Dynamic, 1> closure_pair_;  // nearest inner pair per marker, -1 none
  double rest_gap_[5] = {};  // inner lip separation at rest (contact), per pair
  std::array<std::pair<Index, Index>, 2> lids_{};  // (upper, lower) lid markers, left and right
};

}  // namespace fetrans::synth
