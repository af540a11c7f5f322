// Stabilisation and PCA on real facial marker capture (FETRANS_REALDATA/facial_mocap: 41
// markers, 60 fps, read from centimetres into millimetres).
#include <gtest/gtest.h>

#include <cmath>

#include "fetrans/io/motion_io.hpp"
#include "fetrans/preprocess/gaps.hpp"
#include "fetrans/preprocess/pca.hpp"
#include "fetrans/preprocess/stabilise.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

const std::vector<std::string> kForehead{"ForeHead_L", "ForeHead_M", "ForeHead_R"};

MotionClip read_take(const char* name) {
  MotionClip clip = read_motion((testing::realdata_dir() / "facial_mocap" / name).string());
  fill_gaps(clip);
  return clip;
}

// Sum over the markers' coordinates of their variance over the take (mm²).
double variance_of(const MotionClip& clip, const std::vector<std::string>& names) {
  const MatrixXd X = clip.select(names).data;
  return ((X.rowwise() - X.colwise().mean()).colwise().squaredNorm() /
          static_cast<double>(X.rows() - 1)).sum();
}

struct Take {
  const char* file;
  double max_ratio;  // forehead variance after / before stabilisation
};

// gtest prints a failing case's parameter with this (instead of a byte dump).
void PrintTo(const Take& take, std::ostream* os) { *os << take.file; }

class RealData : public ::testing::TestWithParam<Take> {};

// The takes are animation-smooth (the noise estimated from second differences is ~1e-4 mm²), so
// what stabilisation leaves on the forehead is skin that moves, not noise: the forehead holds
// still to 99% in the cheek and jaw exercises, and to 95-98% where the exercise itself moves
// the forehead (eyebrows: up to 2.4 mm of fit residual; nose wrinkling).
TEST_P(RealData, StabilisingOnTheForeheadHoldsTheForeheadStill) {
  FETRANS_REQUIRE_REALDATA();
  const MotionClip take = read_take(GetParam().file);
  Stabiliser stabiliser({kForehead, {}, {}});
  stabiliser.fit(take);
  const StabiliseResult r = stabiliser.apply(take);
  const double before = variance_of(take, kForehead), after = variance_of(r.clip, kForehead);
  EXPECT_LT(after, GetParam().max_ratio * before) << before << " -> " << after << " mm²";
  // A rigid head under rigid markers: every pose is a proper rotation.
  for (Index t = 0; t < take.frames(); t += 97)
    EXPECT_NEAR(r.pose.rotation_at(t).determinant(), 1.0, 1e-12);
}

TEST_P(RealData, ThirtyComponentsKeepTheVarianceTheyReport) {
  FETRANS_REQUIRE_REALDATA();
  const MotionClip take = read_take(GetParam().file);
  Stabiliser stabiliser({kForehead, {}, {}});
  stabiliser.fit(take);
  const MatrixXd X = stabiliser.apply(take).clip.data;
  Pca pca;  // 30 components, the paper's choice
  pca.fit(X);
  ASSERT_EQ(pca.n_components(), 30);
  const MatrixXd centred = X.rowwise() - X.colwise().mean();
  const double kept = 1.0 - (X - pca.inverse_transform(pca.transform(X))).squaredNorm() /
                                centred.squaredNorm();
  // The reported fraction is what the reconstruction keeps (round-off only); measured 0.9978
  // (cheeks) to 0.9997 (eyebrows), the paper's "99% or more".
  EXPECT_NEAR(kept, pca.retained_variance_fraction(), 1e-9);
  EXPECT_GT(pca.retained_variance_fraction(), 0.99);
}

INSTANTIATE_TEST_SUITE_P(FacialMocap, RealData,
                         ::testing::Values(Take{"CheeksMoCap_60fps_cm.csv", 0.01},
                                           Take{"EyebrowsMoCap_60fps_cm.csv", 0.05},
                                           Take{"JawMoCap_60fps_cm.csv", 0.01},
                                           Take{"NoseMoCap_60fps_cm.csv", 0.02}),
                         // "CheeksMoCap_60fps_cm.csv" -> FacialMocap/RealData.<test>/CheeksMoCap
                         [](const ::testing::TestParamInfo<Take>& info) {
                           const std::string file = info.param.file;
                           return file.substr(0, file.find('_'));
                         });

}  // namespace
}  // namespace fetrans
