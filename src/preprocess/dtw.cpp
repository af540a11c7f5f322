#include "fetrans/preprocess/dtw.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "fetrans/core/errors.hpp"

namespace fetrans {

namespace {

void check_finite(const Eigen::Ref<const MatrixXd>& X, const char* name) {
  if (X.allFinite()) return;
  for (Index r = 0; r < X.rows(); ++r)
    if (!X.row(r).allFinite())
      throw InvalidArgument(std::string("dtw: ") + name + " has a NaN or infinite value in row " +
                            std::to_string(r));
}

enum : std::uint8_t { kDiagonal = 0, kFromAbove = 1, kFromLeft = 2 };

// Central differences, one-sided at the ends; zero for a single frame.
MatrixXd differences(const Eigen::Ref<const MatrixXd>& X) {
  const Index n = X.rows();
  MatrixXd d = MatrixXd::Zero(n, X.cols());
  if (n < 2) return d;
  d.middleRows(1, n - 2) = 0.5 * (X.bottomRows(n - 2) - X.topRows(n - 2));
  d.row(0) = X.row(1) - X.row(0);
  d.row(n - 1) = X.row(n - 1) - X.row(n - 2);
  return d;
}

}  // namespace

DtwResult dtw(const Eigen::Ref<const MatrixXd>& x, const Eigen::Ref<const MatrixXd>& y,
              const DtwParams& params) {
  validate(params);
  const Index n = x.rows(), m = y.rows();
  if (n == 0 || m == 0)
    throw ShapeError("dtw: x has " + std::to_string(n) + " frames and y " + std::to_string(m) +
                     "; both need at least one");
  if (x.cols() != y.cols())
    throw ShapeError("dtw: x has " + std::to_string(x.cols()) + " dims but y has " +
                     std::to_string(y.cols()));
  check_finite(x, "x");
  check_finite(y, "y");

  // Band rows: [lo_i, hi_i] around the diagonal (0,0)-(n-1,m-1). Consecutive rows overlap or
  // touch when the half-width is at least half the slope, so a path always exists.
  std::vector<Index> lo(static_cast<std::size_t>(n)), hi(static_cast<std::size_t>(n));
  const double slope = n > 1 ? static_cast<double>(m - 1) / static_cast<double>(n - 1) : 0.0;
  const bool banded = params.band > 0;
  const double radius =
      banded ? std::max({params.band * static_cast<double>(std::max(n, m)), 0.5 * slope, 1.0})
             : 0.0;
  std::vector<Index> offset(static_cast<std::size_t>(n) + 1, 0);
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (banded) {
      const double c = slope * static_cast<double>(i);
      lo[k] = std::max<Index>(0, static_cast<Index>(std::floor(c - radius)));
      hi[k] = std::min<Index>(m - 1, static_cast<Index>(std::ceil(c + radius)));
    } else {
      lo[k] = 0;
      hi[k] = m - 1;
    }
    if (i == n - 1) hi[k] = m - 1;  // the end column is always reachable
    if (i == 0) lo[k] = 0;
    offset[k + 1] = offset[k] + hi[k] - lo[k] + 1;
  }
  std::vector<std::uint8_t> step(static_cast<std::size_t>(offset.back()));

  // Local costs by blocks of rows through one matrix product: ‖a−b‖² = ‖a‖² + ‖b‖² − 2a·b,
  // on data centred by x's mean to keep the cancellation small. The block is stored
  // transposed (one column per x frame) so that a row of the DP reads it contiguously.
  MatrixXd xc = params.derivative ? differences(x) : MatrixXd(x);
  MatrixXd yc = params.derivative ? differences(y) : MatrixXd(y);
  const RowVectorXd centre = xc.colwise().mean();
  xc.rowwise() -= centre;
  yc.rowwise() -= centre;
  const VectorXd xn = xc.rowwise().squaredNorm(), yn = yc.rowwise().squaredNorm();
  constexpr Index kBlock = 64;
  MatrixXd cost_block;
  const double inf = std::numeric_limits<double>::infinity();
  // Accumulated cost of the previous and current rows, shifted by one: row[j + 1] = D(·, j),
  // row[0] the virtual column −1. Cells a row may read outside the previous row's band are
  // kept at +inf, so the recurrence needs no bounds tests. The virtual D(−1, −1) = 0 starts
  // the path at (0, 0) through the diagonal step.
  VectorXd prev = VectorXd::Constant(m + 1, inf), cur = VectorXd::Constant(m + 1, inf);
  prev(0) = 0.0;
  for (Index i0 = 0; i0 < n; i0 += kBlock) {
    const Index rows = std::min(kBlock, n - i0);
    const Index c0 = lo[static_cast<std::size_t>(i0)];
    const Index cols = hi[static_cast<std::size_t>(i0 + rows - 1)] - c0 + 1;
    cost_block.resize(cols, rows);
    cost_block.noalias() = yc.middleRows(c0, cols) * xc.middleRows(i0, rows).transpose();
    cost_block = ((-2.0 * cost_block).colwise() + yn.segment(c0, cols)).rowwise() +
                 xn.segment(i0, rows).transpose();
    cost_block = cost_block.cwiseMax(0.0);
    for (Index r = 0; r < rows; ++r) {
      const Index i = i0 + r;
      const auto k = static_cast<std::size_t>(i);
      const Index jlo = lo[k], jhi = hi[k];
      std::uint8_t* dir = step.data() + offset[k];  // dir[j - jlo]: cell (i, j)
      const double* c = cost_block.col(r).data();  // c[j - c0]: local cost of (i, j)
      const double* above = prev.data() + 1;             // above[j] = D(i − 1, j)
      double* here = cur.data() + 1;
      double left = inf;  // D(i, j − 1)
      for (Index j = jlo; j <= jhi; ++j) {
        const double cj = c[j - c0];
        const double diag = above[j - 1] + 2 * cj;
        const double up = above[j] + cj;
        const double side = left + cj;
        double best = diag;
        std::uint8_t d = kDiagonal;
        if (up < best) best = up, d = kFromAbove;
        if (side < best) best = side, d = kFromLeft;
        here[j] = best;
        dir[j - jlo] = d;
        left = best;
      }
      // What the next row reads beyond this band must be +inf.
      here[jlo - 1] = inf;
      const Index next_hi = i + 1 < n ? hi[k + 1] : jhi;
      for (Index j = jhi + 1; j <= next_hi; ++j) here[j] = inf;
      std::swap(prev, cur);
    }
  }
  const Index plo = lo.back(), phi = hi.back();
  const double* last_row = prev.data() + 1;

  // prev holds the last row. Open end: the best end by normalised cost.
  DtwResult result;
  Index j_end = m - 1;
  if (params.open_end) {
    double best = inf;
    for (Index j = plo; j <= phi; ++j) {
      const double normalised = last_row[j] / static_cast<double>(n + j + 1);
      if (normalised < best) {
        best = normalised;
        j_end = j;
      }
    }
  }
  result.cost = last_row[j_end];
  result.normalised_cost = result.cost / static_cast<double>(n + j_end + 1);
  if (!std::isfinite(result.cost))
    throw NumericalError("dtw: the accumulated cost overflowed (values too large)");
  Index i = n - 1, j = j_end;
  result.path.reserve(static_cast<std::size_t>(n + j_end + 1));
  result.path.push_back({i, j});
  while (i > 0 || j > 0) {
    const auto k = static_cast<std::size_t>(i);
    const std::uint8_t d = step[static_cast<std::size_t>(offset[k] + j - lo[k])];
    if (d == kDiagonal) {
      --i;
      --j;
    } else if (d == kFromAbove) {
      --i;
    } else {
      --j;
    }
    result.path.push_back({i, j});
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

VectorXd dtw_time_map(const DtwResult& result, Index x_frames) {
  if (result.path.empty() || result.path.back()[0] != x_frames - 1)
    throw ShapeError("dtw_time_map: the path does not end at x frame " +
                     std::to_string(x_frames - 1));
  VectorXd sum = VectorXd::Zero(x_frames), count = VectorXd::Zero(x_frames);
  for (const auto& cell : result.path) {
    sum(cell[0]) += static_cast<double>(cell[1]);
    count(cell[0]) += 1;
  }
  return sum.cwiseQuotient(count);
}

}  // namespace fetrans
