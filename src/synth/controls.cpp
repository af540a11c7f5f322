#include "fetrans/synth/controls.hpp"

#include <algorithm>
#include <cmath>

#include "fetrans/core/errors.hpp"

namespace fetrans::synth {

namespace {

constexpr double kJawMaxAngle = 0.26;  // radians at activation 1 (about 15 degrees)

Index find(const std::string& name) {
  const auto& set = marker_set();
  for (std::size_t m = 0; m < set.size(); ++m)
    if (set[m].name == name) return static_cast<Index>(m);
  throw InvalidArgument("synth: no marker named '" + name + "' in the marker set");
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

double gauss(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double sigma) {
  return std::exp(-(p - centre).squaredNorm() / (2.0 * sigma * sigma));
}

// Lips in contact once the closure gesture passes a threshold: bilabials close completely
// even when coarticulation keeps their control a little below 1.
double contact(double closure) { return smoothstep((closure - 0.1) / 0.55); }

}  // namespace

const char* control_name(Control c) {
  static const char* const names[kControlCount] = {
      "jaw_open",        "lip_round",     "lip_protrude",     "lip_spread",       "lip_close",
      "lip_press",       "labiodental",   "upper_lip_raise",  "lower_lip_depress", "corner_pull",
      "corner_depress",  "cheek_raise",   "inner_brow_raise", "outer_brow_raise", "brow_lower",
      "nose_wrinkle",    "squint",        "blink"};
  return names[static_cast<int>(c)];
}

FaceRig::FaceRig(const Face& face) : face_(face) {
  const auto& info = marker_set();
  const Index n = kMarkerCount;
  const MatrixXd& rest = face_.rest;
  auto pos = [&](Index m) -> Eigen::Vector3d { return rest.row(m).transpose(); };
  auto mid = [&](const char* a, const char* b) -> Eigen::Vector3d {
    return 0.5 * (pos(find(a)) + pos(find(b)));
  };
  auto mirror = [](Eigen::Vector3d p) { p.x() = -p.x(); return p; };

  linear_.setZero(n * 3, kControlCount);
  jaw_weight_.setZero(n);
  upper_weight_.setZero(n);
  closure_weight_.setZero(n);
  closure_pair_.setConstant(n, -1);

  const Eigen::Vector3d corner_l = pos(find("CORNER_L")), corner_r = pos(find("CORNER_R"));
  const double mouth_x = 0.5 * (corner_l.x() + corner_r.x());
  const double half_width = 0.5 * (corner_l.x() - corner_r.x());
  const double mouth_y = 0.5 * (corner_l.y() + corner_r.y());

  const char* pair_names[5][2] = {{"UIN_C", "LIN_C"}, {"UIN_1_L", "LIN_1_L"}, {"UIN_2_L", "LIN_2_L"},
                                  {"UIN_1_R", "LIN_1_R"}, {"UIN_2_R", "LIN_2_R"}};
  for (int k = 0; k < 5; ++k) {
    inner_upper_[k] = find(pair_names[k][0]);
    inner_lower_[k] = find(pair_names[k][1]);
    rest_gap_[k] = rest(inner_upper_[k], 1) - rest(inner_lower_[k], 1);
  }

  auto set = [&](Index m, Control c, const Eigen::Vector3d& d) {
    linear_.block<3, 1>(m * 3, static_cast<int>(c)) += d;
  };

  // Lip gestures, defined on the lip markers as functions of the position along the mouth
  // (u = -1 right corner .. 1 left corner), then extended smoothly to the skin around.
  std::vector<Index> lips;
  for (Index m = 0; m < n; ++m) {
    const LipSide side = info[m].lip;
    if (side == LipSide::None) continue;
    lips.push_back(m);
    const double xr = rest(m, 0) - mouth_x;
    const double u = std::clamp(xr / half_width, -1.0, 1.0);
    const double s = xr >= 0 ? 1.0 : -1.0;
    const double body = 1.0 - u * u;  // 1 mid-lip, 0 at the corners
    const double vert = side == LipSide::Upper ? 1.0 : side == LipSide::Lower ? -1.0 : 0.0;
    const double near_corner = std::exp(-(1.0 - std::abs(u)) * (1.0 - std::abs(u)) / (2 * 0.35 * 0.35));
    const bool upper = side == LipSide::Upper, lower = side == LipSide::Lower;
    const bool corner = side == LipSide::Corner;
    upper_weight_[m] = upper ? 1.0 : lower ? 0.0 : 0.5;

    set(m, Control::LipRound, {-0.30 * xr, 0.8 * vert * body, 5.0 * (1.0 - 0.3 * u * u)});
    set(m, Control::LipProtrude, {-0.08 * xr, 1.2 * vert * body, 5.5 * (1.0 - 0.2 * u * u)});
    // spread thins the lips: the outer contour moves towards the inner one
    set(m, Control::LipSpread, {0.22 * xr, info[m].inner_lip ? 0.0 : -0.4 * vert * body, -2.0 * u * u});
    // labiodental: the lower lip goes back under the upper teeth (and up, in deform_frame)
    if (lower) set(m, Control::LabioDental, Eigen::Vector3d(0, 0, -3.5) * (1.0 - 0.5 * u * u));
    if (upper) set(m, Control::LabioDental, Eigen::Vector3d(0, 0.8, 0.5) * body);
    if (corner) set(m, Control::LabioDental, {0, 0.5, -0.5});
    if (upper) set(m, Control::UpperLipRaise, {0, 4.0 * (1.0 - 0.6 * u * u), 1.0});
    if (corner) set(m, Control::UpperLipRaise, {s * 0.5, 1.5, 0});
    if (lower) set(m, Control::LowerLipDepress, {s * 0.5 * std::abs(u), -4.0 * (1.0 - 0.5 * u * u), 1.0});
    if (corner) set(m, Control::LowerLipDepress, {0, -1.0, 0});
    set(m, Control::CornerPull, Eigen::Vector3d(s * 5.5, 5.0, -2.5) * near_corner);
    set(m, Control::CornerDepress, Eigen::Vector3d(s * 1.0, -4.0, -0.5) * near_corner);
    if (info[m].inner_lip) set(m, Control::LipPress, {0, 0, -2.0});
    else if (!corner) set(m, Control::LipPress, Eigen::Vector3d(0, -1.2 * vert, -1.5) * (1.0 - 0.5 * u * u));
    jaw_weight_[m] = upper ? 0.0 : lower ? 1.0 : 0.45;
    closure_weight_[m] = corner ? 0.3 : 1.0;
    // the inner pair nearest along the mouth carries this marker's local gap
    double best = 1e300;
    for (int k = 0; k < 5; ++k) {
      const double dist = std::abs(rest(inner_upper_[k], 0) - rest(m, 0));
      if (dist < best) { best = dist; closure_pair_[m] = k; }
    }
  }

  // Skin around the mouth follows the lips it is nearest to: a Gaussian-weighted average of
  // the lip displacements, fading with the distance to the lips. Skin above the mouth line
  // follows the upper lip, skin below the lower one.
  const Control lip_controls[] = {Control::LipRound, Control::LipProtrude, Control::LipSpread,
                                  Control::LabioDental, Control::UpperLipRaise,
                                  Control::LowerLipDepress, Control::CornerPull,
                                  Control::CornerDepress, Control::LipPress};
  for (Index m = 0; m < n; ++m) {
    if (info[m].lip != LipSide::None || info[m].stable) continue;
    const bool above = rest(m, 1) > mouth_y;
    double nearest = 1e300, total = 0.0;
    Eigen::Matrix<double, 3, Eigen::Dynamic> sum = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, kControlCount);
    for (Index l : lips) {
      const LipSide side = info[l].lip;
      if ((above && side == LipSide::Lower) || (!above && side == LipSide::Upper)) continue;
      const double d = (pos(m) - pos(l)).norm();
      nearest = std::min(nearest, d);
      const double g = std::exp(-d * d / (2.0 * 10.0 * 10.0));
      total += g;
      for (Control c : lip_controls)
        sum.col(static_cast<int>(c)) += g * linear_.block<3, 1>(l * 3, static_cast<int>(c));
    }
    const double fade = std::exp(-nearest * nearest / (2.0 * 12.0 * 12.0));
    if (total > 0)
      for (Control c : lip_controls)
        linear_.block<3, 1>(m * 3, static_cast<int>(c)) = fade * sum.col(static_cast<int>(c)) / total;
    upper_weight_[m] = above ? 1.0 : 0.0;
    closure_weight_[m] = 0.5 * fade;
    const double nearest_x = rest(m, 0);
    double best = 1e300;
    for (int k = 0; k < 5; ++k) {
      const double dist = std::abs(rest(inner_upper_[k], 0) - nearest_x);
      if (dist < best) { best = dist; closure_pair_[m] = k; }
    }
    // The mandible: everything well below the mouth line turns with the jaw.
    jaw_weight_[m] = smoothstep((mouth_y + 8.0 - rest(m, 1)) / 28.0);
  }

  // Upper-face controls: Gaussian fields centred on landmarks of this face, both sides.
  const Eigen::Vector3d brow_in = pos(find("BROW_1_L")), brow_out = pos(find("BROW_4_L"));
  const Eigen::Vector3d cheek = mid("CHEEK_1_L", "CHEEK_2_L");
  const Eigen::Vector3d nose = mid("NOSTRIL_L", "NOSE_SIDE_L");
  const Eigen::Vector3d eye = mid("CANTH_IN_L", "CANTH_OUT_L");
  const Eigen::Vector3d lid_up = pos(find("UPLID_L")), lid_lo = pos(find("LOLID_L"));
  for (Index m = 0; m < n; ++m) {
    if (info[m].stable || info[m].lip != LipSide::None) continue;
    const Eigen::Vector3d p = pos(m);
    const double s = p.x() >= 0 ? 1.0 : -1.0;
    // evaluate each field on the marker's own side
    auto side = [&](const Eigen::Vector3d& c) { return s > 0 ? c : mirror(c); };
    set(m, Control::CheekRaise, Eigen::Vector3d(s * 0.5, 3.0, 1.5) * gauss(p, side(cheek), 14.0));
    set(m, Control::InnerBrowRaise, Eigen::Vector3d(0, 5.0, 0.5) * gauss(p, side(brow_in), 11.0));
    set(m, Control::OuterBrowRaise, Eigen::Vector3d(0, 4.5, 0.3) * gauss(p, side(brow_out), 11.0));
    set(m, Control::BrowLower, Eigen::Vector3d(-s * 2.5, -4.0, 1.0) *
                                   gauss(p, side(0.5 * (brow_in + pos(find("BROW_2_L")))), 11.0));
    set(m, Control::NoseWrinkle, Eigen::Vector3d(0, 2.5, 0.5) * gauss(p, side(nose), 10.0) +
                                     Eigen::Vector3d(0, -1.5, 0) * gauss(p, side(brow_in), 8.0));
    const double ge = gauss(p, side(eye), 8.0);
    set(m, Control::Squint, Eigen::Vector3d(0, -3.3 * std::tanh((p.y() - eye.y()) / 4.0), 0) * ge);
    // The lids themselves close in deform_frame; the skin around follows a little.
    if (info[m].group != "eyelids")
      set(m, Control::Blink, Eigen::Vector3d(0, -10.0, 0.8) * gauss(p, side(lid_up), 5.0) +
                                 Eigen::Vector3d(0, 1.0, 0) * gauss(p, side(lid_lo), 5.0));
  }
  lids_ = {{{find("UPLID_L"), find("LOLID_L")}, {find("UPLID_R"), find("LOLID_R")}}};
  // The stable markers stay rigid by definition (their skin slide is added separately).
  for (Index m = 0; m < n; ++m)
    if (info[m].stable) {
      linear_.middleRows(m * 3, 3).setZero();
      jaw_weight_[m] = 0.0;
      closure_weight_[m] = 0.0;
      closure_pair_[m] = -1;
    }
}

MatrixXd FaceRig::deform(const MatrixXd& activations) const {
  if (activations.cols() != kControlCount)
    throw ShapeError("FaceRig::deform: activations have " + std::to_string(activations.cols()) +
                     " columns, expected " + std::to_string(kControlCount));
  const Index frames = activations.rows();
  const int close = static_cast<int>(Control::LipClose), press = static_cast<int>(Control::LipPress);
  // Pressing needs the lips in contact: open lips can only tense, not press.
  MatrixXd a = activations;
  for (Index t = 0; t < frames; ++t) a(t, press) *= 0.3 + 0.7 * contact(a(t, close));
  a.col(close).setZero();  // closure is not a fixed displacement, see deform_frame
  const MatrixXd rest_t = face_.rest.transpose();  // column-major: x, y, z of marker 0, ...
  Eigen::Map<const RowVectorXd> rest_flat(rest_t.data(), kMarkerCount * 3);
  MatrixXd out = a * linear_.transpose();
  out.rowwise() += rest_flat;
  for (Index t = 0; t < frames; ++t) {
    ControlVector row = activations.row(t).transpose();
    VectorXd frame = out.row(t).transpose();
    deform_frame(row, frame.data());
    out.row(t) = frame.transpose();
  }
  return out;
}

void FaceRig::deform_frame(const ControlVector& a, double* p) const {
  // Jaw: rotation about the jaw axis (x through the pivot), each marker by its share.
  const double angle = kJawMaxAngle * std::max(a[static_cast<int>(Control::JawOpen)], -0.05);
  const Eigen::Vector3d& pivot = face_.jaw_pivot;
  for (Index m = 0; m < kMarkerCount; ++m) {
    const double w = jaw_weight_[m];
    if (w <= 0) continue;
    const double c = std::cos(w * angle), s = std::sin(w * angle);
    const double y = p[m * 3 + 1] - pivot.y(), z = p[m * 3 + 2] - pivot.z();
    // positive angle: the chin goes down and back
    p[m * 3 + 1] = pivot.y() + c * y - s * z;
    p[m * 3 + 2] = pivot.z() + s * y + c * z;
  }
  // Blink: the upper lid comes down over what is left of the opening (whatever squint and
  // cheek raise did), the lower lid rises a little; the lid margins stop 1 mm apart.
  const double blink = std::clamp(a[static_cast<int>(Control::Blink)], 0.0, 1.0);
  if (blink > 0)
    for (const auto& [up, lo] : lids_) {
      const double opening = std::max(0.0, p[up * 3 + 1] - p[lo * 3 + 1] - 1.0);
      p[up * 3 + 1] -= blink * 0.9 * opening;
      p[up * 3 + 2] += blink * 0.8;  // over the cornea
      p[lo * 3 + 1] += blink * 0.1 * opening;
    }
  // Closure: remove the part of each local lip gap beyond contact, the lower lip doing most.
  // Labiodental: the lower lip alone rises to the upper teeth, just behind the upper lip,
  // over what closure left of the gap.
  const double closure = contact(a[static_cast<int>(Control::LipClose)]);
  const double labiodental = std::clamp(a[static_cast<int>(Control::LabioDental)], 0.0, 1.0);
  if (closure <= 0 && labiodental <= 0) return;
  double excess[5];
  for (int k = 0; k < 5; ++k)
    excess[k] = std::max(0.0, p[inner_upper_[k] * 3 + 1] - p[inner_lower_[k] * 3 + 1] - rest_gap_[k]);
  for (Index m = 0; m < kMarkerCount; ++m) {
    const Index k = closure_pair_[m];
    if (k < 0 || closure_weight_[m] <= 0) continue;
    const double upper = upper_weight_[m], lower = 1.0 - upper;
    const double share = upper * -0.35 + lower * 0.65;
    const double tuck = lower * labiodental * (1.0 - closure);
    p[m * 3 + 1] += closure_weight_[m] * (closure * share + tuck) * excess[k];
  }
}

}  // namespace fetrans::synth
