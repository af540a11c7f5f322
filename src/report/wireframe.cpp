#include "fetrans/report/wireframe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "fetrans/core/errors.hpp"

namespace fetrans {

std::vector<std::array<int, 2>> wireframe_links(const Eigen::Ref<const MatrixXd>& points, int neighbours,
                                                double max_ratio) {
  if (points.cols() != 2 && points.cols() != 3)
    throw ShapeError("wireframe_links: points has " + std::to_string(points.cols()) + " columns; expected 2 or 3");
  if (neighbours < 1) throw InvalidArgument("wireframe_links: neighbours (" + std::to_string(neighbours) + ") must be at least 1");
  if (!(max_ratio > 0.0)) throw InvalidArgument("wireframe_links: max_ratio must be positive");
  std::vector<int> valid;
  for (Index i = 0; i < points.rows(); ++i)
    if (points.row(i).allFinite()) valid.push_back(static_cast<int>(i));
  const int n = static_cast<int>(valid.size());
  if (n < 2) return {};

  MatrixXd distance(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) distance(a, b) = (points.row(valid[a]) - points.row(valid[b])).norm();
  distance.diagonal().setConstant(std::numeric_limits<double>::infinity());

  // Each marker's nearest `k` others, nearest first.
  const int k = std::min(neighbours, n - 1);
  std::vector<std::vector<int>> nearest(static_cast<std::size_t>(n));
  std::vector<double> first_distance(static_cast<std::size_t>(n));
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + k, order.end(),
                      [&](int x, int y) { return distance(a, x) < distance(a, y); });
    nearest[static_cast<std::size_t>(a)].assign(order.begin(), order.begin() + k);
    first_distance[static_cast<std::size_t>(a)] = distance(a, order[0]);
  }
  std::vector<double> sorted = first_distance;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double limit = max_ratio * sorted[static_cast<std::size_t>(n / 2)];

  std::vector<std::array<int, 2>> links;
  links.reserve(static_cast<std::size_t>(n * k));
  for (int a = 0; a < n; ++a)
    for (int j = 0; j < k; ++j) {
      const int b = nearest[static_cast<std::size_t>(a)][static_cast<std::size_t>(j)];
      if (j == 0 || distance(a, b) <= limit)
        links.push_back({std::min(valid[a], valid[b]), std::max(valid[a], valid[b])});
    }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  return links;
}

std::vector<ViewAxes> view_axes(const Eigen::Ref<const MatrixXd>& points) {
  const Index dims = points.cols();
  if (dims != 2 && dims != 3)
    throw ShapeError("view_axes: points has " + std::to_string(dims) + " columns; expected 2 or 3");
  if (dims == 2) return {ViewAxes{0, 1, 1, 1}};
  RowVectorXd sum = RowVectorXd::Zero(3), sum_squared = RowVectorXd::Zero(3);
  Index count = 0;
  for (Index i = 0; i < points.rows(); ++i) {
    if (!points.row(i).allFinite()) continue;
    sum += points.row(i);
    sum_squared += points.row(i).array().square().matrix();
    ++count;
  }
  int depth = 2;  // with no usable marker, the synthetic corpus's convention
  if (count > 0) {
    const RowVectorXd mean = sum / static_cast<double>(count);
    const RowVectorXd variance = sum_squared / static_cast<double>(count) - mean.array().square().matrix();
    Index smallest = 0;
    variance.minCoeff(&smallest);
    depth = static_cast<int>(smallest);
  }
  const int up = depth == 2 ? 1 : 2;
  const int right = 3 - depth - up;
  return {ViewAxes{right, up, 1, 1}, ViewAxes{depth, up, 1, 1}};
}

}  // namespace fetrans
