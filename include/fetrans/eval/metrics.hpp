#pragma once
/// @file metrics.hpp
/// The paper's error measure: RMS marker error in mm, pooled over all markers, frames and test
/// sequences: sqrt(mean of the squared Euclidean distance between predicted and true marker
/// positions). Gaps in the truth (NaN) are left out of the mean; a non-finite prediction is
/// not: it makes the error non-finite, so a failing model cannot look good.

#include <cmath>
#include <string>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

/// Accumulates squared marker distances over sequences; rms() pools them.
class MarkerErrorAccumulator {
 public:
  explicit MarkerErrorAccumulator(int dims) : dims_(dims) {
    if (dims != 2 && dims != 3)
      throw InvalidArgument("MarkerErrorAccumulator: dims (" + std::to_string(dims) +
                            ") must be 2 or 3");
  }

  /// Adds frames [first_frame, #frames) of one sequence.
  /// @param predicted  #frames × (#markers · dims), mm
  /// @param truth      same shape, mm, NaN = gap (not counted)
  template <class A, class B>
  void add(const Eigen::MatrixBase<A>& predicted, const Eigen::MatrixBase<B>& truth,
           Index first_frame = 0) {
    if (predicted.rows() != truth.rows() || predicted.cols() != truth.cols())
      throw ShapeError("MarkerErrorAccumulator::add: prediction is " +
                       std::to_string(predicted.rows()) + "x" + std::to_string(predicted.cols()) +
                       " but truth is " + std::to_string(truth.rows()) + "x" +
                       std::to_string(truth.cols()));
    if (truth.cols() % dims_ != 0)
      throw ShapeError("MarkerErrorAccumulator::add: " + std::to_string(truth.cols()) +
                       " columns is not a whole number of " + std::to_string(dims_) +
                       "-dimensional markers");
    if (first_frame < 0 || first_frame > truth.rows())
      throw InvalidArgument("MarkerErrorAccumulator::add: first_frame (" +
                            std::to_string(first_frame) + ") outside the sequence's " +
                            std::to_string(truth.rows()) + " frames");
    const Index markers = truth.cols() / dims_;
    for (Index t = first_frame; t < truth.rows(); ++t) {
      for (Index m = 0; m < markers; ++m) {
        double squared = 0.0;
        bool gap = false;
        for (int a = 0; a < dims_; ++a) {
          const double y = static_cast<double>(truth(t, m * dims_ + a));
          gap = gap || std::isnan(y);
          const double diff = static_cast<double>(predicted(t, m * dims_ + a)) - y;
          squared += diff * diff;
        }
        if (gap) continue;
        sum_squared_ += squared;
        ++count_;
      }
    }
  }

  /// Adds what another accumulator pooled (merging in a fixed order keeps results reproducible).
  void merge(const MarkerErrorAccumulator& other) {
    if (other.dims_ != dims_) throw ShapeError("MarkerErrorAccumulator::merge: different dims");
    sum_squared_ += other.sum_squared_;
    count_ += other.count_;
  }

  /// The pooled RMS marker error (mm); NaN when nothing was added.
  double rms() const { return count_ ? std::sqrt(sum_squared_ / count_) : std::nan(""); }
  /// Number of (frame, marker) pairs pooled.
  Index count() const { return count_; }

 private:
  int dims_;
  double sum_squared_ = 0.0;
  Index count_ = 0;
};

/// RMS marker error of one sequence from `first_frame` on (see MarkerErrorAccumulator).
template <class A, class B>
double rms_marker_error(const Eigen::MatrixBase<A>& predicted, const Eigen::MatrixBase<B>& truth,
                        int dims, Index first_frame = 0) {
  MarkerErrorAccumulator acc(dims);
  acc.add(predicted, truth, first_frame);
  return acc.rms();
}

}  // namespace fetrans
