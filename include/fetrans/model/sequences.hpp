#pragma once
/// @file sequences.hpp
/// The training data of every sequence model (IOTRBM, and the LR / AR / MLP baselines): aligned
/// pairs of an input sequence (neutral features s_t) and an output sequence (emotional features
/// o_t), and the one layout of the history that the ridge initialiser, the trainer and the
/// generator share.
///
/// History layout of the frame at time t (input order N, output order M), one row per frame:
///
///     X = [ Xo | Xs ] = [ o_{t-1}, o_{t-2}, …, o_{t-M} | s_t, s_{t-1}, …, s_{t-N+1} ]
///
/// newest lag first on both sides; Xo has M·No columns, Xs has N·Ns columns. The output history
/// never contains o_t itself; the input window does contain s_t (MODEL.md section 1).

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

/// One target frame: time `time` of sequence `sequence`.
struct FrameIndex {
  Index sequence;
  Index time;
};

/// The first time whose whole history lies inside its sequence: max(M, N − 1).
inline Index first_valid_time(int input_order, int output_order) {
  return std::max<Index>(output_order, input_order - 1);
}

/// Columns of the history row X = [Xo | Xs]: M·No + N·Ns.
inline Index history_dims(Index input_dims, Index output_dims, int input_order,
                          int output_order) {
  return output_order * output_dims + input_order * input_dims;
}

/// A set of aligned sequences: each an input matrix (#frames × Ns) and an output matrix
/// (#frames × No) with the same number of frames. Ns = 0 is the input-free (TRBM) case.
template <class Scalar>
class SequenceSet {
 public:
  SequenceSet() = default;
  /// @param input_dims   Ns, columns of every input matrix (0: no input)
  /// @param output_dims  No, columns of every output matrix (≥ 1)
  SequenceSet(Index input_dims, Index output_dims)
      : input_dims_(input_dims), output_dims_(output_dims) {
    if (input_dims < 0 || output_dims < 1)
      throw InvalidArgument("SequenceSet: input_dims (" + std::to_string(input_dims) +
                            ") must be >= 0 and output_dims (" + std::to_string(output_dims) +
                            ") >= 1");
  }

  /// Adds one aligned pair. @param input  #frames × Ns   @param output  #frames × No
  void add(Matrix<Scalar> input, Matrix<Scalar> output) {
    const std::string where = "SequenceSet::add: sequence " + std::to_string(size());
    if (input.cols() != input_dims_ || output.cols() != output_dims_)
      throw ShapeError(where + " has " + std::to_string(input.cols()) + " input and " +
                       std::to_string(output.cols()) + " output columns, expected " +
                       std::to_string(input_dims_) + " and " + std::to_string(output_dims_));
    if (input.rows() != output.rows())
      throw ShapeError(where + " has " + std::to_string(input.rows()) + " input frames but " +
                       std::to_string(output.rows()) + " output frames");
    if (!input.allFinite() || !output.allFinite())
      throw InvalidArgument(where + " contains non-finite values (fill the gaps first)");
    inputs_.push_back(std::move(input));
    outputs_.push_back(std::move(output));
  }

  /// Adds an output-only sequence (Ns = 0, the TRBM case). @param output  #frames × No
  void add(Matrix<Scalar> output) {
    Matrix<Scalar> none(output.rows(), 0);
    add(std::move(none), std::move(output));
  }

  Index size() const { return static_cast<Index>(outputs_.size()); }
  Index input_dims() const { return input_dims_; }
  Index output_dims() const { return output_dims_; }
  Index frames(Index n) const { return outputs_[static_cast<std::size_t>(n)].rows(); }
  /// #frames × Ns
  const Matrix<Scalar>& input(Index n) const { return inputs_[static_cast<std::size_t>(n)]; }
  /// #frames × No
  const Matrix<Scalar>& output(Index n) const { return outputs_[static_cast<std::size_t>(n)]; }

 private:
  Index input_dims_ = 0;
  Index output_dims_ = 1;
  std::vector<Matrix<Scalar>> inputs_;
  std::vector<Matrix<Scalar>> outputs_;
};

/// The valid target frames of the listed sequences, in order: every (n, t) with
/// t ≥ max(M, N − 1), so that the whole history lies inside sequence n.
template <class Scalar>
std::vector<FrameIndex> valid_frames(const SequenceSet<Scalar>& data, int input_order,
                                     int output_order, const std::vector<Index>& sequences) {
  const Index t0 = first_valid_time(input_order, output_order);
  std::vector<FrameIndex> frames;
  Index total = 0;
  for (Index n : sequences) total += std::max<Index>(0, data.frames(n) - t0);
  frames.reserve(static_cast<std::size_t>(total));
  for (Index n : sequences)
    for (Index t = t0; t < data.frames(n); ++t) frames.push_back({n, t});
  return frames;
}

/// The valid target frames of every sequence.
template <class Scalar>
std::vector<FrameIndex> valid_frames(const SequenceSet<Scalar>& data, int input_order,
                                     int output_order) {
  std::vector<Index> all(static_cast<std::size_t>(data.size()));
  for (Index n = 0; n < data.size(); ++n) all[static_cast<std::size_t>(n)] = n;
  return valid_frames(data, input_order, output_order, all);
}

namespace detail {
/// Whether an Eigen object's rows lie in memory as plain arrays (row-major, direct access,
/// inner stride 1).
template <class T>
constexpr bool contiguous_frames() {
  return T::IsRowMajor && (int(T::Flags) & Eigen::DirectAccessBit) &&
         int(T::InnerStrideAtCompileTime) == 1;
}
}  // namespace detail

/// Writes the history row of time t into `row` (layout in the file comment).
/// @param outputs  #frames × No, rows t−M … t−1 are read
/// @param inputs   #frames × Ns, rows t−N+1 … t are read
/// @param row      1 × (M·No + N·Ns): a row vector or one row of a matrix
template <class DO, class DI, class Row>
void write_history_row(const Eigen::MatrixBase<DO>& outputs, const Eigen::MatrixBase<DI>& inputs,
                       Index t, int input_order, int output_order, Row&& row) {
  const Index no = outputs.cols(), ns = inputs.cols(), offset = output_order * no;
  if constexpr (detail::contiguous_frames<DO>() && detail::contiguous_frames<DI>() &&
                detail::contiguous_frames<std::decay_t<Row>>()) {
    // Whole frames side by side on both ends (FrameTable into a row-major X): plain copies,
    // without the per-segment set-up of Eigen's dynamic-size assignment.
    auto* out = row.data();
    for (int lag = 1; lag <= output_order; ++lag)
      std::copy_n(outputs.derived().data() + (t - lag) * outputs.outerStride(), no, out + (lag - 1) * no);
    for (int k = 0; k < input_order; ++k)
      std::copy_n(inputs.derived().data() + (t - k) * inputs.outerStride(), ns, out + offset + k * ns);
  } else {
    for (int lag = 1; lag <= output_order; ++lag)
      row.segment((lag - 1) * no, no) = outputs.row(t - lag);
    for (int k = 0; k < input_order; ++k) row.segment(offset + k * ns, ns) = inputs.row(t - k);
  }
}

/// The sequences of a SequenceSet stored frame by frame (row-major), so that gathering a history
/// row copies whole frames instead of single values strided by the sequence's length: several
/// times faster, and the trainer gathers every training frame once per epoch.
template <class Scalar>
class FrameTable {
 public:
  explicit FrameTable(const SequenceSet<Scalar>& data)
      : input_dims_(data.input_dims()), output_dims_(data.output_dims()) {
    for (Index n = 0; n < data.size(); ++n) {
      inputs_.emplace_back(data.input(n));
      outputs_.emplace_back(data.output(n));
    }
  }
  Index input_dims() const { return input_dims_; }
  Index output_dims() const { return output_dims_; }
  const RowMajorMatrix<Scalar>& input(Index n) const { return inputs_[static_cast<std::size_t>(n)]; }
  const RowMajorMatrix<Scalar>& output(Index n) const { return outputs_[static_cast<std::size_t>(n)]; }

 private:
  Index input_dims_, output_dims_;
  std::vector<RowMajorMatrix<Scalar>> inputs_, outputs_;
};

/// Gathers `count` target frames: their clean outputs and their history rows.
/// @param data    a SequenceSet, or its FrameTable (the same numbers, gathered faster)
/// @param frames  pointer to `count` valid frames
/// @param O       resized to count × No: o_t
/// @param X       resized to count × (M·No + N·Ns): [Xo | Xs]
template <class Data, class MatrixO, class MatrixX>
void gather_frames(const Data& data, const FrameIndex* frames, Index count, int input_order,
                   int output_order, MatrixO& O, MatrixX& X) {
  O.resize(count, data.output_dims());
  X.resize(count, history_dims(data.input_dims(), data.output_dims(), input_order, output_order));
  for (Index i = 0; i < count; ++i) {
    const FrameIndex& f = frames[i];
    O.row(i) = data.output(f.sequence).row(f.time);
    write_history_row(data.output(f.sequence), data.input(f.sequence), f.time, input_order,
                      output_order, X.row(i));
  }
}

}  // namespace fetrans
