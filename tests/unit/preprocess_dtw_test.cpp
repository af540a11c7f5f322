#include "fetrans/preprocess/dtw.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eigen_near.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::error_of;

// The textbook full-matrix recurrence, written independently of the banded implementation.
DtwResult reference_dtw(const MatrixXd& x, const MatrixXd& y) {
  const Index n = x.rows(), m = y.rows();
  const double inf = std::numeric_limits<double>::infinity();
  MatrixXd D = MatrixXd::Constant(n, m, inf);
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < m; ++j) {
      const double c = (x.row(i) - y.row(j)).squaredNorm();
      if (i == 0 && j == 0) {
        D(0, 0) = 2 * c;
        continue;
      }
      const double diag = i > 0 && j > 0 ? D(i - 1, j - 1) + 2 * c : inf;
      const double up = i > 0 ? D(i - 1, j) + c : inf;
      const double left = j > 0 ? D(i, j - 1) + c : inf;
      D(i, j) = std::min({diag, up, left});
    }
  DtwResult r;
  r.cost = D(n - 1, m - 1);
  Index i = n - 1, j = m - 1;
  r.path.push_back({i, j});
  while (i > 0 || j > 0) {
    const double c = (x.row(i) - y.row(j)).squaredNorm();
    if (i > 0 && j > 0 && D(i, j) == D(i - 1, j - 1) + 2 * c) --i, --j;
    else if (i > 0 && D(i, j) == D(i - 1, j) + c) --i;
    else --j;
    r.path.push_back({i, j});
  }
  std::reverse(r.path.begin(), r.path.end());
  return r;
}

// A smooth 5-dimensional signal whose dimensions are not multiples of each other.
MatrixXd signal_at(const VectorXd& times) {
  MatrixXd s(times.size(), 5);
  for (Index k = 0; k < times.size(); ++k) {
    const double t = times[k] / 100.0;
    s.row(k) << std::sin(2.1 * t), std::cos(3.3 * t + 0.4), std::sin(5.2 * t + 1.0),
        0.5 * std::sin(7.7 * t), std::cos(1.3 * t) * std::sin(4.1 * t);
  }
  return s;
}

// Piecewise-linear map through knots (x → y); and its inverse.
double through(const std::vector<std::array<double, 2>>& knots, double x, int from, int to) {
  for (std::size_t k = 0; k + 1 < knots.size(); ++k)
    if (x <= knots[k + 1][from])
      return knots[k][to] + (knots[k + 1][to] - knots[k][to]) * (x - knots[k][from]) /
                                (knots[k + 1][from] - knots[k][from]);
  return knots.back()[to];
}

TEST(Dtw, HandComputedCosts) {
  MatrixXd x(3, 1), y(4, 1);
  x << 0, 1, 2;
  y << 0, 1, 1, 2;
  const DtwResult r = dtw(x, y);
  EXPECT_DOUBLE_EQ(r.cost, 0.0);
  const std::vector<std::array<Index, 2>> path{{0, 0}, {1, 1}, {1, 2}, {2, 3}};
  EXPECT_EQ(r.path, path);

  // D(0,0) = 2·1, D(1,0) = D(0,0) + 1: the weights of the symmetric pattern.
  MatrixXd a(2, 1), b(1, 1);
  a << 0, 2;
  b << 1;
  const DtwResult s = dtw(a, b);
  EXPECT_DOUBLE_EQ(s.cost, 3.0);
  EXPECT_DOUBLE_EQ(s.normalised_cost, 1.0);  // 3 / (2 + 1 frames)
}

TEST(Dtw, FullMatchesTheTextbookRecurrence) {
  RandomStream rng(testing::test_seed(), {11});
  for (int trial = 0; trial < 5; ++trial) {
    MatrixXd x(30 + 7 * trial, 4), y(41 - 3 * trial, 4);
    for (Index k = 0; k < x.size(); ++k) x.data()[k] = rng.normal();
    for (Index k = 0; k < y.size(); ++k) y.data()[k] = rng.normal();
    const DtwResult fast = dtw(x, y), slow = reference_dtw(x, y);
    // Local costs by the norm expansion differ from direct ones in the last bits.
    EXPECT_NEAR(fast.cost, slow.cost, 1e-9 * slow.cost);
    EXPECT_EQ(fast.path, slow.path);
  }
}

TEST(Dtw, BandedEqualsFullWhenTheOptimalPathLiesInTheBand) {
  // y is x under a mild warp (at most ~8 frames from the diagonal); a 20% band holds the path.
  const std::vector<std::array<double, 2>> knots{{0, 0}, {60, 70}, {130, 135}, {199, 219}};
  VectorXd tx = VectorXd::LinSpaced(200, 0, 199), ty(220);
  for (Index j = 0; j < 220; ++j) ty[j] = through(knots, static_cast<double>(j), 1, 0);
  const MatrixXd x = signal_at(tx), y = signal_at(ty);
  const DtwResult full = dtw(x, y);
  DtwParams banded;
  banded.band = 0.2;
  const DtwResult band = dtw(x, y, banded);
  EXPECT_NEAR(band.cost, full.cost, 1e-12 * full.cost);
  EXPECT_EQ(band.path, full.path);
  // A band too narrow for the warp can only cost more.
  banded.band = 0.01;
  EXPECT_GT(dtw(x, y, banded).cost, full.cost);
}

TEST(Dtw, RecoversAKnownPiecewiseLinearTimeMapWithinTwoFrames) {
  const std::vector<std::array<double, 2>> knots{{0, 0}, {80, 120}, {170, 190}, {260, 300}, {299, 349}};
  VectorXd tx = VectorXd::LinSpaced(300, 0, 299), ty(350);
  for (Index j = 0; j < 350; ++j) ty[j] = through(knots, static_cast<double>(j), 1, 0);
  const VectorXd map = dtw_time_map(dtw(signal_at(tx), signal_at(ty)), 300);
  double worst = 0;
  for (Index i = 0; i < 300; ++i)
    worst = std::max(worst, std::abs(map[i] - through(knots, static_cast<double>(i), 0, 1)));
  EXPECT_LE(worst, 2.0);  // the tolerance for DTW
  for (Index i = 1; i < 300; ++i) EXPECT_GE(map[i], map[i - 1]);
}

TEST(Dtw, OpenEndStopsWhereTheMatchEnds) {
  VectorXd tx = VectorXd::LinSpaced(100, 0, 99);
  const MatrixXd x = signal_at(tx);
  MatrixXd y(160, 5);
  y.topRows(100) = x;
  y.bottomRows(60).setConstant(3.0);  // unrelated frames after the match
  DtwParams open;
  open.open_end = true;
  const DtwResult r = dtw(x, y, open);
  EXPECT_EQ(r.path.back()[0], 99);
  EXPECT_EQ(r.path.back()[1], 99);
  EXPECT_NEAR(r.cost, 0.0, 1e-9);
  EXPECT_EQ(dtw(x, y).path.back()[1], 159);  // closed end: y's last frame is matched
}

TEST(Dtw, DerivativeDtwIgnoresAnOffset) {
  const MatrixXd x = signal_at(VectorXd::LinSpaced(120, 0, 595));  // 5 time units per frame
  const MatrixXd y = x.array() + 0.8;  // the same motion under a held offset
  DtwParams params;
  params.derivative = true;
  const DtwResult r = dtw(x, y, params);
  EXPECT_NEAR(r.cost, 0.0, 1e-9);
  for (const auto& cell : r.path) EXPECT_EQ(cell[0], cell[1]);
  EXPECT_GT(dtw(x, y).cost, 1.0);  // matching values pays for the offset

  // Under a 20% warp with the offset, matching changes still finds the timing.
  const std::vector<std::array<double, 2>> knots{{0, 0}, {60, 72}, {119, 139}};
  VectorXd ty(140);
  for (Index j = 0; j < 140; ++j) ty[j] = 5 * through(knots, static_cast<double>(j), 1, 0);
  const MatrixXd warped = signal_at(ty).array() + 0.8;
  const VectorXd map = dtw_time_map(dtw(x, warped, params), 120);
  double worst = 0;
  for (Index i = 0; i < 120; ++i)
    worst = std::max(worst, std::abs(map[i] - through(knots, static_cast<double>(i), 0, 1)));
  EXPECT_LE(worst, 2.0);
}

TEST(Dtw, NarrowBandOnVeryUnequalLengthsStillGivesAValidPath) {
  RandomStream rng(testing::test_seed(), {12});
  MatrixXd x(10, 2), y(100, 2);
  for (Index k = 0; k < x.size(); ++k) x.data()[k] = rng.normal();
  for (Index k = 0; k < y.size(); ++k) y.data()[k] = rng.normal();
  DtwParams params;
  params.band = 0.01;
  const DtwResult r = dtw(x, y, params);
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), (std::array<Index, 2>{0, 0}));
  EXPECT_EQ(r.path.back(), (std::array<Index, 2>{9, 99}));
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const Index di = r.path[k][0] - r.path[k - 1][0], dj = r.path[k][1] - r.path[k - 1][1];
    EXPECT_TRUE((di == 1 && dj == 1) || (di == 1 && dj == 0) || (di == 0 && dj == 1));
  }
  EXPECT_TRUE(std::isfinite(r.cost));
}

TEST(Dtw, BadInputIsRefused) {
  MatrixXd x(3, 2), y(4, 3), empty(0, 2);
  x.setZero();
  y.setZero();
  EXPECT_EQ(error_of([&] { dtw(x, y); }), "dtw: x has 2 dims but y has 3");
  EXPECT_EQ(error_of([&] { dtw(empty, x); }),
            "dtw: x has 0 frames and y 3; both need at least one");
  MatrixXd z = MatrixXd::Zero(4, 2);
  z(2, 1) = NAN;
  EXPECT_EQ(error_of([&] { dtw(x, z); }), "dtw: y has a NaN or infinite value in row 2");
  DtwParams bad;
  bad.band = 1.5;
  EXPECT_EQ(error_of([&] { dtw(x, x, bad); }), "DtwParams: band (1.5) is above its maximum 1");
}

}  // namespace
}  // namespace fetrans
