#include "fetrans/preprocess/gaps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "eigen_near.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

/// Ten 3D markers over 800 frames, each a fixed random mix (scale 5 mm) of three smooth latent
/// signals of periods 97, 41 and 63 frames around its own rest position, plus 0.05 mm of noise:
/// the neighbours of a lost marker tell where it is.
MotionClip latent_face(std::uint64_t seed) {
  const Index frames = 800, markers = 10;
  RandomStream rng(seed, {41});
  MotionClip clip;
  clip.dims = 3;
  clip.source = "latent.c3d";
  for (Index k = 0; k < markers; ++k) clip.marker_names.push_back("M" + std::to_string(k));
  MatrixXd rest(markers, 3), mix(markers * 3, 3);
  for (Index i = 0; i < rest.size(); ++i) rest(i) = 40.0 * rng.normal();
  for (Index i = 0; i < mix.size(); ++i) mix(i) = 5.0 * rng.normal();
  clip.data.resize(frames, markers * 3);
  for (Index t = 0; t < frames; ++t) {
    const double u = static_cast<double>(t), two_pi = 6.283185307179586;
    const Eigen::Vector3d z(std::sin(two_pi * u / 97), std::sin(two_pi * u / 41 + 1),
                            std::cos(two_pi * u / 63));
    for (Index k = 0; k < markers; ++k)
      for (int a = 0; a < 3; ++a)
        clip.data(t, 3 * k + a) = rest(k, a) + mix.row(3 * k + a).dot(z) + 0.05 * rng.normal();
  }
  return clip;
}

double gap_rms(const MotionClip& filled, const MotionClip& truth, Index first, Index length,
               Index marker) {
  return std::sqrt((filled.data.block(first, 3 * marker, length, 3) -
                    truth.data.block(first, 3 * marker, length, 3))
                       .squaredNorm() /
                   static_cast<double>(length));
}

// Two 20-frame gaps (the longest filled by default) in two markers. The TRBM fill is finite,
// leaves every captured value as it was, and is deterministic; its RMS marker error over the
// gaps is compared with the linear and the cubic fills. Measured over test seeds 1-5 and the
// default: the TRBM 0.13-0.16 mm, the cubic 0.52-1.40 mm, linear 3.2-8.2 mm (a gap spans a
// quarter to half a period of the faster signals, which interpolation cannot follow; the
// clamped neighbours tell the TRBM where the marker is). Asserted: the TRBM below 0.5 mm (the
// markers move with an RMS amplitude of about 8 mm; the noise is 0.05 mm) and below the cubic.
TEST(GapsTrbm, FillsLongGapsFromTheNeighboursAndThePast) {
  const MotionClip truth = latent_face(fetrans::testing::test_seed());
  MotionClip lost = truth;
  lost.data.block(300, 0, 20, 3).setConstant(NAN);
  lost.data.block(520, 9, 20, 3).setConstant(NAN);
  MotionClip linear = lost, cubic = lost, trbm = lost, again = lost;
  GapParams params;
  params.interpolation = GapMethod::Linear;
  fill_gaps(linear, params);
  params.interpolation = GapMethod::Cubic;
  fill_gaps(cubic, params);
  params.interpolation = GapMethod::Trbm;
  const GapReport report = fill_gaps(trbm, params);
  fill_gaps(again, params);
  EXPECT_EQ(report.filled.size(), 2u);
  ASSERT_TRUE(trbm.data.allFinite());
  EXPECT_EQ(trbm.data, again.data);
  for (Index t = 0; t < truth.frames(); ++t)
    for (Index c = 0; c < truth.data.cols(); ++c)
      if (!std::isnan(lost.data(t, c))) ASSERT_EQ(trbm.data(t, c), lost.data(t, c)) << t << ", " << c;
  const auto error = [&](const MotionClip& filled) {
    return std::sqrt(0.5 * (std::pow(gap_rms(filled, truth, 300, 20, 0), 2) +
                            std::pow(gap_rms(filled, truth, 520, 20, 3), 2)));
  };
  std::cout << "RMS marker error over the gaps (mm): linear " << error(linear) << ", cubic "
            << error(cubic) << ", trbm " << error(trbm) << "\n";
  EXPECT_LT(error(trbm), 0.5);
  EXPECT_LT(error(trbm), error(cubic));
}

// Too few complete frames to train on (a 40-frame take): the TRBM option keeps the cubic fill.
TEST(GapsTrbm, ShortTakesKeepTheCubicFill) {
  MotionClip lost = latent_face(fetrans::testing::test_seed());
  lost.data.conservativeResize(40, Eigen::NoChange);
  lost.data.block(10, 0, 8, 3).setConstant(NAN);
  MotionClip cubic = lost, trbm = lost;
  GapParams params;
  fill_gaps(cubic, params);
  params.interpolation = GapMethod::Trbm;
  fill_gaps(trbm, params);
  EXPECT_EQ(trbm.data, cubic.data);
  set_param(params, "gap_interpolation", "trbm");
  EXPECT_EQ(params.interpolation, GapMethod::Trbm);
}

}  // namespace
}  // namespace fetrans
