#pragma once
/// @file row_draws_impl.hpp
/// Bodies of row_draws.hpp's templates.

namespace fetrans {

template <class Scalar>
void RowDraws::bernoulli(const Matrix<Scalar>& P, std::uint32_t draw, Matrix<Scalar>& H) {
  const Index n = rows() * P.cols();
  fill(P.cols(), draw);
  H.resize(rows(), P.cols());
  // Both are column-major rows() × #units, so element k of P pairs with word k.
  const Scalar* p = P.data();
  Scalar* h = H.data();
  const std::uint32_t* w = words_.data();
  for (Index k = 0; k < n; ++k)
    h[k] = (static_cast<double>(w[k]) + 0.5) * 0x1.0p-32 < static_cast<double>(p[k]) ? Scalar(1)
                                                                                        : Scalar(0);
}

template <class Derived>
void RowDraws::add_normal(Eigen::MatrixBase<Derived>& X, Index cols, double sigma,
                          std::uint32_t draw) {
  using Scalar = typename Derived::Scalar;
  if (cols <= 0) return;
  const Index pairs = (cols + 1) / 2, rest = cols - pairs, r = rows(), n = r * pairs;
  fill(2 * pairs, draw);
  // Padded to whole SIMD packets (16 floats at most) with a harmless 0.5: every element then
  // takes the vectorised log/cos/sin path, so a row's noise does not depend on how many rows
  // are drawn together (the scalar tail would round differently).
  const Index padded = (n + 15) / 16 * 16;
  radius_.setConstant(padded, 0.5f);
  angle_.setConstant(padded, 0.5f);
  // The uniforms are laid out in X's storage order (words_ is column-major), so that the sums
  // below run along memory; the values do not depend on the layout.
  using Layout = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic,
                               Derived::IsRowMajor ? Eigen::RowMajor : Eigen::ColMajor>;
  const std::uint32_t* w = words_.data();
  for (Index k = 0; k < pairs; ++k)
    for (Index i = 0; i < r; ++i) {
      const Index at = Derived::IsRowMajor ? i * pairs + k : k * r + i;
      radius_(at) = (static_cast<float>(w[k * r + i] >> 8) + 0.5f) * 0x1.0p-24f;
      angle_(at) = (static_cast<float>(w[n + k * r + i] >> 8) + 0.5f) * 0x1.0p-24f;
    }
  radius_ = (-2.0f * radius_.log()).sqrt() * static_cast<float>(sigma);
  angle_ *= 6.2831853f;
  cosine_ = radius_ * angle_.cos();
  sine_ = radius_ * angle_.sin();
  X.leftCols(pairs) += Eigen::Map<const Layout>(cosine_.data(), r, pairs).template cast<Scalar>();
  X.middleCols(pairs, rest) +=
      Eigen::Map<const Layout>(sine_.data(), r, pairs).leftCols(rest).template cast<Scalar>();
}

}  // namespace fetrans
