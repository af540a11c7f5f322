#pragma once
/// @file row_draws.hpp
/// Random draws for many rows at once (the hidden-unit samples and the Gaussian noise of CD
/// training and of generation), computed in bulk and vectorised instead of one stream call per
/// number, which made the Bernoulli draws the most expensive part of a Gibbs step.
///
/// Row i is named by a 64-bit key, key_i = stream_id({ids…}), exactly as RandomStream(seed, {ids…})
/// names its stream; draw d of row i is that stream's words from block d·2³² on (the stream after
/// seek(d << 32)). So every number depends on (seed, row ids, draw, position) only, never on
/// the thread or on how rows are batched.

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

/// Philox4x32-10 words for `rows` rows of `blocks` blocks each: out[(4b + q)·rows + i] is word
/// q of block b of row i's draw `draw` (column-major, rows × 4·blocks).
void philox_words(std::uint64_t seed, const std::uint64_t* keys, Index rows, Index blocks,
                  std::uint32_t draw, std::uint32_t* out);

/// Draws for a set of rows, each with its own key (set them through keys()).
class RowDraws {
 public:
  explicit RowDraws(std::uint64_t seed = 0) : seed_(seed) {}
  void set_seed(std::uint64_t seed) { seed_ = seed; }
  /// One key per row; resize it to the number of rows.
  std::vector<std::uint64_t>& keys() { return keys_; }
  Index rows() const { return static_cast<Index>(keys_.size()); }

  /// H(i, j) = 1 if (w + ½)·2⁻³² < P(i, j), else 0, w the j-th word of row i's draw `draw`.
  /// @param P  rows() × #units   @param H  resized to rows() × #units
  template <class Scalar>
  void bernoulli(const Matrix<Scalar>& P, std::uint32_t draw, Matrix<Scalar>& H);

  /// Adds σ·N(0, 1) to the first `cols` columns of X, by Box–Muller in float precision (ample
  /// for noise) on pairs of 24-bit uniforms from row i's draw `draw`: with p = ⌈cols/2⌉ radii
  /// r_k (words k) and angles a_k (words p + k), column k gets r_k cos a_k and column p + k
  /// gets r_k sin a_k.   @param X  rows() × ≥ cols, either storage order
  template <class Derived>
  void add_normal(Eigen::MatrixBase<Derived>& X, Index cols, double sigma, std::uint32_t draw);

 private:
  /// Fills words_ with ≥ per_row words of every row's draw (column-major, rows() × ·).
  void fill(Index per_row, std::uint32_t draw);

  std::uint64_t seed_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> words_;
  Eigen::ArrayXf radius_, angle_, cosine_, sine_;
};

}  // namespace fetrans

#include "fetrans/model/row_draws_impl.hpp"
