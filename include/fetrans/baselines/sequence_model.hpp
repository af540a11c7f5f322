#pragma once
/// @file sequence_model.hpp
/// The one contract every transfer model meets (IOTRBM, LR, AR, MLP, the trivial baselines), so
/// that the evaluator, the CLI and Python treat them all the same way: fit on aligned feature
/// sequences, predict an output sequence from an input sequence and the first true output
/// frames, save to and load from JSON.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "fetrans/core/types.hpp"
#include "fetrans/model/sequences.hpp"

namespace fetrans {

class SequenceModel {
 public:
  virtual ~SequenceModel() = default;

  /// The model's name in files and on the command line: "iotrbm", "lr", "ar", "mlp",
  /// "copy_input", "zero_velocity".
  virtual std::string kind() const = 0;
  /// Frames of input the model reads at once, s_t … s_{t−N+1} (N; 1 when only s_t).
  virtual int input_order() const = 0;
  /// Frames of output history it conditions on, o_{t−1} … o_{t−M} (M; 0 for none).
  virtual int output_order() const = 0;
  /// True when predictions depend on the seed (sampling models).
  virtual bool stochastic() const { return false; }

  /// Fits the model on aligned sequences (inputs #frames × Ns, outputs #frames × No).
  virtual void fit(const SequenceSet<double>& train) = 0;

  /// Generates the output sequence of `input`, online: frame t only sees inputs up to t and the
  /// model's own earlier outputs.
  /// @param input           #frames × Ns
  /// @param initial_output  k × No: the first k output frames, copied to the result, with
  ///                        k ≥ first_valid_time(input_order(), output_order())
  /// @param seed            seed of the random draws of stochastic models
  /// @return #frames × No
  virtual MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                    const Eigen::Ref<const MatrixXd>& initial_output,
                                    std::uint64_t seed) const = 0;

  /// {"kind": kind(), "params": {...}, ...the fitted state}; read back by
  /// sequence_model_from_json.
  virtual nlohmann::ordered_json to_json() const = 0;

 protected:
  /// Checks the arguments of predict_sequence; `fitted_input_dims` / `fitted_output_dims` are
  /// the fitted model's Ns and No. Throws ShapeError / InvalidArgument naming the model.
  void check_predict_arguments(const Eigen::Ref<const MatrixXd>& input,
                               const Eigen::Ref<const MatrixXd>& initial_output,
                               Index fitted_input_dims, Index fitted_output_dims) const;
  /// Throws InvalidArgument "<kind>: not fitted" unless `fitted`.
  void require_fitted(bool fitted) const;
};

/// The online loop of the deterministic autoregressive models (AR, MLP): copies
/// `initial_output` (k rows), then for t = k … T−1 builds the history row [Xo | Xs] of time t
/// from the outputs so far and the inputs (layout of sequences.hpp) and sets o_t =
/// next_frame(row). @param next_frame  callable (const RowVectorXd& row) → RowVectorXd (1 × No)
template <class NextFrame>
MatrixXd autoregressive_rollout(const Eigen::Ref<const MatrixXd>& input,
                                const Eigen::Ref<const MatrixXd>& initial_output, int input_order,
                                int output_order, NextFrame&& next_frame) {
  const Index T = input.rows(), k = initial_output.rows(), no = initial_output.cols();
  MatrixXd output(T, no);
  output.topRows(k) = initial_output;
  const MatrixXd inputs = input;
  RowVectorXd row(history_dims(input.cols(), no, input_order, output_order));
  for (Index t = k; t < T; ++t) {
    write_history_row(output, inputs, t, input_order, output_order, row);
    output.row(t) = next_frame(row);
  }
  return output;
}

/// Reads a model written by SequenceModel::to_json, whatever its kind.
std::unique_ptr<SequenceModel> sequence_model_from_json(const nlohmann::json& j);

}  // namespace fetrans
