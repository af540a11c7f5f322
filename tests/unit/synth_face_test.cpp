#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/synth/controls.hpp"
#include "fetrans/synth/face.hpp"

namespace fetrans::synth {
namespace {

Index marker(const char* name) {
  const auto names = marker_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<Index>(it - names.begin());
}

MatrixXd one_frame(Control c, double value) {
  MatrixXd a = MatrixXd::Zero(1, kControlCount);
  a(0, static_cast<int>(c)) = value;
  return a;
}

double y_of(const MatrixXd& frame, const char* name) { return frame(0, marker(name) * 3 + 1); }

TEST(SynthFace, MarkerSetHas103UniqueNamedMarkersWithStableHeadMarkers) {
  const auto names = marker_names();
  ASSERT_EQ(names.size(), 103u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 103u);
  EXPECT_EQ(stable_markers().size(), 16u);
  std::set<std::string> groups;
  for (const auto& m : marker_set()) groups.insert(m.group);
  for (const char* g : {"forehead", "skull", "nose_bridge", "nose", "brows", "eyelids", "cheeks",
                        "nasolabial", "outer_lips", "inner_lips", "mouth_corners", "chin", "jaw"})
    EXPECT_TRUE(groups.count(g)) << g;
  for (Index m : stable_markers()) {
    const std::string& g = marker_set()[static_cast<std::size_t>(m)].group;
    EXPECT_TRUE(g == "forehead" || g == "skull" || g == "nose_bridge") << g;
  }
}

TEST(SynthFace, TemplateIsMirrorSymmetric) {
  const Face face = template_face();
  const auto names = marker_names();
  int pairs = 0;
  for (std::size_t m = 0; m < names.size(); ++m) {
    const std::string& n = names[m];
    if (n.size() < 2 || n.substr(n.size() - 2) != "_L") continue;
    const Index r = marker((n.substr(0, n.size() - 2) + "_R").c_str());
    const Index l = static_cast<Index>(m);
    EXPECT_DOUBLE_EQ(face.rest(l, 0), -face.rest(r, 0)) << n;
    EXPECT_DOUBLE_EQ(face.rest(l, 1), face.rest(r, 1)) << n;
    EXPECT_DOUBLE_EQ(face.rest(l, 2), face.rest(r, 2)) << n;
    EXPECT_GT(face.rest(l, 0), 0.0) << n << " should be on the subject's left (x > 0)";
    ++pairs;
  }
  EXPECT_GT(pairs, 40);
}

TEST(SynthFace, SpeakersVaryDeterministically) {
  const Face a = speaker_face(7, 0), again = speaker_face(7, 0);
  const Face b = speaker_face(7, 1), c = speaker_face(8, 0);
  EXPECT_EQ(a.rest, again.rest);
  // Speakers differ by millimetres, not centimetres.
  const double ab = (a.rest - b.rest).rowwise().norm().mean();
  const double ac = (a.rest - c.rest).rowwise().norm().mean();
  EXPECT_GT(ab, 0.5);
  EXPECT_LT(ab, 15.0);
  EXPECT_GT(ac, 0.5);
}

TEST(SynthRig, RestActivationsGiveTheRestFace) {
  const Face face = speaker_face(3, 0);
  const FaceRig rig(face);
  const MatrixXd out = rig.deform(MatrixXd::Zero(2, kControlCount));
  for (Index m = 0; m < kMarkerCount; ++m)
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(out(1, m * 3 + a), face.rest(m, a));
}

TEST(SynthRig, NoControlMovesTheStableMarkers) {
  const FaceRig rig(speaker_face(3, 0));
  const MatrixXd rest = rig.deform(MatrixXd::Zero(1, kControlCount));
  const MatrixXd all = rig.deform(MatrixXd::Constant(1, kControlCount, 0.8));
  for (Index m : stable_markers())
    EXPECT_EIGEN_NEAR(all.middleCols(m * 3, 3), rest.middleCols(m * 3, 3), 0.0);
}

TEST(SynthRig, JawOpeningIsAnArcAboutTheJawAxis) {
  const Face face = speaker_face(3, 0);
  const FaceRig rig(face);
  const Index chin = marker("CHIN_C");
  Eigen::Vector2d rest_yz(face.rest(chin, 1) - face.jaw_pivot.y(), face.rest(chin, 2) - face.jaw_pivot.z());
  double previous_y = face.rest(chin, 1);
  for (double a : {0.2, 0.5, 1.0}) {
    const MatrixXd f = rig.deform(one_frame(Control::JawOpen, a));
    Eigen::Vector2d yz(f(0, chin * 3 + 1) - face.jaw_pivot.y(), f(0, chin * 3 + 2) - face.jaw_pivot.z());
    // the chin keeps its distance to the axis (1e-9 mm: rounding only) and goes down
    EXPECT_NEAR(yz.norm(), rest_yz.norm(), 1e-9);
    EXPECT_NEAR(f(0, chin * 3), face.rest(chin, 0), 1e-12);
    EXPECT_LT(f(0, chin * 3 + 1), previous_y - 1.0);
    previous_y = f(0, chin * 3 + 1);
  }
  // the upper lip does not follow the jaw
  const MatrixXd open = rig.deform(one_frame(Control::JawOpen, 1.0));
  EXPECT_NEAR(open(0, marker("ULIP_C") * 3 + 1), face.rest(marker("ULIP_C"), 1), 1e-12);
}

TEST(SynthRig, ClosureClosesTheLipsWhateverTheJawDoes) {
  const Face face = speaker_face(3, 0);
  const FaceRig rig(face);
  const double contact = face.rest(marker("UIN_C"), 1) - face.rest(marker("LIN_C"), 1);
  MatrixXd a = MatrixXd::Zero(2, kControlCount);
  a(0, static_cast<int>(Control::JawOpen)) = 0.6;  // open
  a(1, static_cast<int>(Control::JawOpen)) = 0.6;  // open jaw, but a bilabial
  a(1, static_cast<int>(Control::LipClose)) = 1.0;
  const MatrixXd f = rig.deform(a);
  const double open_gap = f(0, marker("UIN_C") * 3 + 1) - f(0, marker("LIN_C") * 3 + 1);
  const double closed_gap = f(1, marker("UIN_C") * 3 + 1) - f(1, marker("LIN_C") * 3 + 1);
  EXPECT_GT(open_gap, contact + 8.0);
  EXPECT_NEAR(closed_gap, contact, 1e-9);  // exact contact, rounding only
}

TEST(SynthRig, ExpressiveControlsMoveTheirRegionsTheRightWay) {
  const Face face = speaker_face(5, 0);
  const FaceRig rig(face);
  const MatrixXd rest = rig.deform(MatrixXd::Zero(1, kControlCount));
  const MatrixXd smile = rig.deform(one_frame(Control::CornerPull, 1.0));
  EXPECT_GT(y_of(smile, "CORNER_L") - y_of(rest, "CORNER_L"), 2.0);
  EXPECT_GT(smile(0, marker("CORNER_L") * 3) - rest(0, marker("CORNER_L") * 3), 2.0);
  EXPECT_LT(smile(0, marker("CORNER_R") * 3) - rest(0, marker("CORNER_R") * 3), -2.0);
  const MatrixXd frown = rig.deform(one_frame(Control::CornerDepress, 1.0));
  EXPECT_LT(y_of(frown, "CORNER_L") - y_of(rest, "CORNER_L"), -2.0);
  const MatrixXd brows = rig.deform(one_frame(Control::InnerBrowRaise, 1.0));
  EXPECT_GT(y_of(brows, "BROW_1_L") - y_of(rest, "BROW_1_L"), 3.0);
  EXPECT_NEAR(y_of(brows, "CHIN_C"), y_of(rest, "CHIN_C"), 1e-6);  // far away: untouched
  const MatrixXd blink = rig.deform(one_frame(Control::Blink, 1.0));
  EXPECT_LT(y_of(blink, "UPLID_L") - y_of(blink, "LOLID_L"), 3.0);  // lids (12 mm apart) nearly meet
  const MatrixXd pucker = rig.deform(one_frame(Control::LipRound, 1.0));
  const double width = rest(0, marker("CORNER_L") * 3) - rest(0, marker("CORNER_R") * 3);
  EXPECT_LT(pucker(0, marker("CORNER_L") * 3) - pucker(0, marker("CORNER_R") * 3), width - 8.0);
}

TEST(SynthRig, LidsAndLipsNeverCrossWhateverTheControls) {
  const Face face = speaker_face(5, 0);
  const FaceRig rig(face);
  // Every control at its extreme, alone and all together, and the expressions that narrow
  // the eyes during a blink (squint, cheek raise).
  MatrixXd a = MatrixXd::Zero(kControlCount + 2, kControlCount);
  for (int c = 0; c < kControlCount; ++c) a(c, c) = 1.0;
  a.row(kControlCount).setOnes();
  a(kControlCount + 1, static_cast<int>(Control::Blink)) = 1.0;
  a(kControlCount + 1, static_cast<int>(Control::Squint)) = 1.0;
  a(kControlCount + 1, static_cast<int>(Control::CheekRaise)) = 1.0;
  const MatrixXd f = rig.deform(a);
  for (Index t = 0; t < f.rows(); ++t) {
    EXPECT_GE(f(t, marker("UPLID_L") * 3 + 1) - f(t, marker("LOLID_L") * 3 + 1), 1.0 - 1e-9) << t;
    EXPECT_GE(f(t, marker("UPLID_R") * 3 + 1) - f(t, marker("LOLID_R") * 3 + 1), 1.0 - 1e-9) << t;
    // lips: the inner contour keeps at least its contact separation minus 0.5 mm
    const double contact = face.rest(marker("UIN_C"), 1) - face.rest(marker("LIN_C"), 1);
    EXPECT_GE(f(t, marker("UIN_C") * 3 + 1) - f(t, marker("LIN_C") * 3 + 1), contact - 0.5) << t;
  }
}

TEST(SynthRig, RejectsActivationsOfTheWrongWidth) {
  const FaceRig rig(template_face());
  try {
    rig.deform(MatrixXd::Zero(3, 5));
    FAIL() << "expected ShapeError";
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find("5 columns, expected 18"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fetrans::synth
