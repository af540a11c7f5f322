#pragma once
// EXPECT_EIGEN_NEAR(a, b, tol): element-wise |a - b| <= tol * max(1, |b|), i.e. an absolute
// tolerance near zero and a relative one elsewhere. On failure it prints the shapes, the worst
// element and the difference.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace fetrans::testing {

template <class A, class B>
::testing::AssertionResult eigen_near(const char* a_text, const char* b_text, const char*,
                                      const Eigen::MatrixBase<A>& a,
                                      const Eigen::MatrixBase<B>& b, double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << a_text << " is " << a.rows() << "x" << a.cols()
                                         << " but " << b_text << " is " << b.rows() << "x"
                                         << b.cols();
  }
  double worst = -1.0;
  Eigen::Index worst_r = 0, worst_c = 0;
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (Eigen::Index r = 0; r < a.rows(); ++r) {
      const double x = static_cast<double>(a(r, c)), y = static_cast<double>(b(r, c));
      const double excess = std::abs(x - y) / std::max(1.0, std::abs(y));
      // NaN anywhere is a failure, whatever the tolerance.
      const double score = std::isnan(excess) ? INFINITY : excess;
      if (score > worst) {
        worst = score;
        worst_r = r;
        worst_c = c;
      }
    }
  }
  if (worst <= tol) return ::testing::AssertionSuccess();
  std::ostringstream msg;
  msg.precision(17);
  msg << a_text << " and " << b_text << " differ by " << worst << " (scaled) > " << tol
      << " at (" << worst_r << ", " << worst_c << "): " << a(worst_r, worst_c) << " vs "
      << b(worst_r, worst_c);
  return ::testing::AssertionFailure() << msg.str();
}

}  // namespace fetrans::testing

#define EXPECT_EIGEN_NEAR(a, b, tol) EXPECT_PRED_FORMAT3(::fetrans::testing::eigen_near, a, b, tol)
#define ASSERT_EIGEN_NEAR(a, b, tol) ASSERT_PRED_FORMAT3(::fetrans::testing::eigen_near, a, b, tol)
