#include "fetrans/synth/face.hpp"

#include <cmath>

#include "streams.hpp"

namespace fetrans::synth {

namespace {

// A template marker: position on the face surface (x, y) plus an offset from it (dz), or an
// absolute position (skull markers on a headband). `mirror` adds the subject's right twin
// (x -> -x, name _L -> _R).
struct Spec {
  const char* name;  // without the _L/_R suffix when mirrored
  double x, y, dz;
  const char* group;
  bool stable;
  LipSide lip;
  bool inner;
  bool mirror;
  bool absolute;  // dz is the absolute z
};

// The face surface: an ellipsoid-like cap, z in mm as a function of (x, y).
double surface_z(double x, double y) {
  return 95.0 - 0.0115 * x * x - 0.0025 * (y + 20.0) * (y + 20.0);
}

constexpr LipSide kNo = LipSide::None, kUp = LipSide::Upper, kLo = LipSide::Lower;

// 16 stable markers, then the non-rigid face (87): 103 in all.
const Spec kSpecs[] = {
    // forehead (rigid: the upper forehead barely moves with the brows)
    {"FH_C", 0, 62, 0, "forehead", true, kNo, false, false, false},
    {"FH_UC", 0, 80, 0, "forehead", true, kNo, false, false, false},
    {"FH_1", 22, 60, 0, "forehead", true, kNo, false, true, false},
    {"FH_2", 42, 52, 0, "forehead", true, kNo, false, true, false},
    {"FH_U", 25, 78, 0, "forehead", true, kNo, false, true, false},
    // headband markers on the skull
    {"FHD", 58, 72, 52, "skull", true, kNo, false, true, true},
    {"BHD", 55, 66, -72, "skull", true, kNo, false, true, true},
    {"TEMPLE", 66, 22, 0, "skull", true, kNo, false, true, false},
    // nose bridge
    {"NB_TOP", 0, 12, -4, "nose_bridge", true, kNo, false, false, false},
    {"NB_MID", 0, -5, 8, "nose_bridge", true, kNo, false, false, false},
    // nose
    {"NOSE_TIP", 0, -30, 24, "nose", false, kNo, false, false, false},
    {"NOSE_BASE", 0, -42, 12, "nose", false, kNo, false, false, false},
    {"NOSTRIL", 12, -36, 8, "nose", false, kNo, false, true, false},
    {"NOSE_SIDE", 10, -15, 8, "nose", false, kNo, false, true, false},
    // brows, inner (1) to outer (5)
    {"BROW_1", 14, 18, 2, "brows", false, kNo, false, true, false},
    {"BROW_2", 24, 21, 1, "brows", false, kNo, false, true, false},
    {"BROW_3", 34, 22, 0, "brows", false, kNo, false, true, false},
    {"BROW_4", 44, 20, -1, "brows", false, kNo, false, true, false},
    {"BROW_5", 52, 15, -2, "brows", false, kNo, false, true, false},
    // lower forehead, moved by the brows
    {"LFH_1", 12, 36, 0, "lower_forehead", false, kNo, false, true, false},
    {"LFH_2", 28, 38, 0, "lower_forehead", false, kNo, false, true, false},
    {"LFH_3", 44, 34, 0, "lower_forehead", false, kNo, false, true, false},
    // eyelids and eye corners
    {"UPLID", 30, 6, -6, "eyelids", false, kNo, false, true, false},
    {"LOLID", 30, -6, -7, "eyelids", false, kNo, false, true, false},
    {"CANTH_IN", 16, 0, -8, "eye_corners", false, kNo, false, true, false},
    {"CANTH_OUT", 45, 1, -9, "eye_corners", false, kNo, false, true, false},
    // cheeks: malar, infraorbital, mid, lower (buccal), lateral
    {"CHEEK_1", 44, -14, 0, "cheeks", false, kNo, false, true, false},
    {"CHEEK_2", 32, -22, 2, "cheeks", false, kNo, false, true, false},
    {"CHEEK_3", 48, -40, 0, "cheeks", false, kNo, false, true, false},
    {"CHEEK_4", 46, -62, -2, "cheeks", false, kNo, false, true, false},
    {"CHEEK_5", 58, -22, -2, "cheeks", false, kNo, false, true, false},
    // nasolabial folds, top to bottom
    {"NLF_1", 20, -38, 4, "nasolabial", false, kNo, false, true, false},
    {"NLF_2", 27, -50, 3, "nasolabial", false, kNo, false, true, false},
    {"NLF_3", 32, -62, 2, "nasolabial", false, kNo, false, true, false},
    // philtrum
    {"PHIL_C", 0, -49, 11, "philtrum", false, kNo, false, false, false},
    {"PHIL", 7, -48, 10, "philtrum", false, kNo, false, true, false},
    // outer lips
    {"ULIP_C", 0, -58, 10, "outer_lips", false, kUp, false, false, false},
    {"ULIP_1", 8, -57.5, 9.5, "outer_lips", false, kUp, false, true, false},
    {"ULIP_2", 15, -59, 8, "outer_lips", false, kUp, false, true, false},
    {"ULIP_3", 21, -62, 6, "outer_lips", false, kUp, false, true, false},
    {"LLIP_C", 0, -72, 9, "outer_lips", false, kLo, false, false, false},
    {"LLIP_1", 8, -71.5, 8.5, "outer_lips", false, kLo, false, true, false},
    {"LLIP_2", 15, -70, 7, "outer_lips", false, kLo, false, true, false},
    {"LLIP_3", 21, -67, 5, "outer_lips", false, kLo, false, true, false},
    {"CORNER", 25, -64.5, 3, "mouth_corners", false, LipSide::Corner, false, true, false},
    // inner lips
    {"UIN_C", 0, -63.5, 9, "inner_lips", false, kUp, true, false, false},
    {"UIN_1", 7, -63.7, 8.5, "inner_lips", false, kUp, true, true, false},
    {"UIN_2", 14, -64, 7, "inner_lips", false, kUp, true, true, false},
    {"LIN_C", 0, -65.5, 8.5, "inner_lips", false, kLo, true, false, false},
    {"LIN_1", 7, -65.4, 8, "inner_lips", false, kLo, true, true, false},
    {"LIN_2", 14, -65, 6.5, "inner_lips", false, kLo, true, true, false},
    // chin and mentolabial sulcus
    {"ML_C", 0, -84, 5, "chin", false, kNo, false, false, false},
    {"ML", 14, -82, 3, "chin", false, kNo, false, true, false},
    {"CHIN_C", 0, -100, 6, "chin", false, kNo, false, false, false},
    {"CHIN", 16, -97, 3, "chin", false, kNo, false, true, false},
    // jaw line, chin (1) to angle (3)
    {"JAW_1", 30, -95, -2, "jaw", false, kNo, false, true, false},
    {"JAW_2", 48, -82, -4, "jaw", false, kNo, false, true, false},
    {"JAW_3", 62, -60, -6, "jaw", false, kNo, false, true, false},
};

struct Template {
  std::vector<MarkerInfo> info;
  MatrixXd rest;
};

const Template& the_template() {
  static const Template t = [] {
    Template out;
    std::vector<Eigen::Vector3d> points;
    auto add = [&](const Spec& s, const std::string& name, double x) {
      out.info.push_back({name, s.group, s.stable, s.lip, s.inner});
      const double z = s.absolute ? s.dz : surface_z(x, s.y) + s.dz;
      points.emplace_back(x, s.y, z);
    };
    for (const Spec& s : kSpecs) {
      if (s.mirror) {
        add(s, std::string(s.name) + "_L", s.x);
        add(s, std::string(s.name) + "_R", -s.x);
      } else {
        add(s, s.name, s.x);
      }
    }
    out.rest.resize(static_cast<Index>(points.size()), 3);
    for (std::size_t m = 0; m < points.size(); ++m) out.rest.row(static_cast<Index>(m)) = points[m];
    return out;
  }();
  return t;
}

}  // namespace

const std::vector<MarkerInfo>& marker_set() { return the_template().info; }

std::vector<std::string> marker_names() {
  std::vector<std::string> names;
  names.reserve(marker_set().size());
  for (const auto& m : marker_set()) names.push_back(m.name);
  return names;
}

std::vector<Index> stable_markers() {
  std::vector<Index> out;
  for (std::size_t m = 0; m < marker_set().size(); ++m)
    if (marker_set()[m].stable) out.push_back(static_cast<Index>(m));
  return out;
}

Face template_face() {
  Face face;
  face.rest = the_template().rest;
  face.jaw_pivot = Eigen::Vector3d(0.0, -20.0, 5.0);  // near the temporomandibular joints
  return face;
}

Face speaker_face(std::uint64_t seed, int speaker) {
  Face face = template_face();
  const auto& info = marker_set();
  auto rng = detail::stream(seed, detail::Purpose::SpeakerFace, static_cast<std::uint64_t>(speaker));
  // Proportions: about 4 % in overall scale, 3 % in width, height and depth.
  const double scale = 1.0 + 0.04 * rng.normal();
  const double width = 1.0 + 0.03 * rng.normal();
  const double height = 1.0 + 0.03 * rng.normal();
  const double depth = 1.0 + 0.03 * rng.normal();
  const double eye_spacing = 1.0 + 0.04 * rng.normal();
  const double mouth_width = 1.0 + 0.05 * rng.normal();
  // A smooth asymmetry: low-order polynomial displacement, about a millimetre.
  Eigen::Matrix3d asym;
  for (int i = 0; i < 9; ++i) asym(i / 3, i % 3) = 0.012 * rng.normal();
  for (Index m = 0; m < kMarkerCount; ++m) {
    Eigen::Vector3d p = face.rest.row(m).transpose();
    const std::string& g = info[m].group;
    if (g == "eyelids" || g == "eye_corners" || g == "brows") p.x() *= eye_spacing;
    if (info[m].lip != LipSide::None) p.x() *= mouth_width;
    p = Eigen::Vector3d(p.x() * width, p.y() * height, p.z() * depth) * scale;
    p += asym * Eigen::Vector3d(p.x(), p.y(), p.x() * p.y() / 100.0);
    face.rest.row(m) = p.transpose();
  }
  // Each marker is glued a little differently on each speaker (tangential, ~1 mm); the inner
  // lip markers keep their height so that the lips still touch at rest.
  for (Index m = 0; m < kMarkerCount; ++m) {
    const double dx = 1.0 * rng.normal(), dy = 1.0 * rng.normal();
    face.rest(m, 0) += dx;
    if (!info[m].inner_lip && info[m].lip == LipSide::None) face.rest(m, 1) += dy;
  }
  face.jaw_pivot *= scale;

  auto style_rng = detail::stream(seed, detail::Purpose::SpeakerStyle, static_cast<std::uint64_t>(speaker));
  face.style.jaw_gain = std::exp(0.12 * style_rng.normal());
  face.style.lip_gain = std::exp(0.10 * style_rng.normal());
  face.style.rate = std::exp(0.08 * style_rng.normal());
  face.style.expressivity = std::exp(0.12 * style_rng.normal());
  return face;
}

}  // namespace fetrans::synth
