#pragma once
/// @file mlp.hpp
/// The paper's MLP baseline (MODEL.md section 4): one hidden layer from the history row
/// [Xo | Xs] to o_t, trained on the mean squared error by nonlinear conjugate gradient
/// (Polak–Ribière+, strong-Wolfe line search), with early stopping on validation sequences, and
/// run autoregressively like AR.

#include <functional>
#include <vector>

#include "fetrans/baselines/sequence_model.hpp"
#include "fetrans/core/params.hpp"

namespace fetrans {

enum class MlpActivation { Tanh, Sigmoid };

struct MlpParams {
  int hidden_units;
  MlpActivation activation;
  int input_order;
  int output_order;
  int mlp_iterations;
  double mlp_weight_decay;
  double validation_fraction;
  int mlp_patience;
  std::int64_t seed;
  FETRANS_PARAMS(MlpParams)
  template <class V>
  void visit(V&& v) {
    v(param("hidden_units", hidden_units, 10).min(1).max(100000).help("hidden units"));
    v(param("activation", activation, MlpActivation::Tanh)
          .choices({{"tanh", MlpActivation::Tanh}, {"sigmoid", MlpActivation::Sigmoid}})
          .help("hidden nonlinearity"));
    v(param("input_order", input_order, 4).min(1).max(1000).help("input window N (frames)"));
    v(param("output_order", output_order, 6).min(1).max(1000).help("output history M (frames)"));
    v(param("mlp_iterations", mlp_iterations, 300).min(1).max(1000000)
          .help("conjugate-gradient iterations (line searches) of the MLP at most"));
    v(param("mlp_weight_decay", mlp_weight_decay, 1e-4).min(0.0)
          .help("L2 penalty on the MLP's weight matrices (not the biases)"));
    v(param("validation_fraction", validation_fraction, 0.1).min(0.0).max(0.9)
          .help("fraction of training sequences held out for early stopping (0: none)"));
    v(param("mlp_patience", mlp_patience, 20).min(1)
          .help("MLP iterations without a better validation error before stopping"));
    v(param("seed", seed, std::int64_t{1}).min(0).help("seed of the initial weights and the validation split"));
  }
};

/// The network's parameters flattened into one vector θ = [W1 | b1 | W2 | b2] (column-major
/// blocks), with the objective the trainer minimises:
///   f(θ) = ½ mean over frames of ‖Y − ŷ‖² + ½ λ (‖W1‖² + ‖W2‖²),
///   ŷ = act(X W1 + b1) W2 + b2,   W1: D × H,  W2: H × No.
class MlpNetwork {
 public:
  MlpNetwork() = default;
  MlpNetwork(Index inputs, Index hidden, Index outputs, MlpActivation activation);

  Index parameter_count() const { return inputs_ * hidden_ + hidden_ + hidden_ * outputs_ + outputs_; }
  Index inputs() const { return inputs_; }
  Index outputs() const { return outputs_; }

  /// Predictions for rows of X (#frames × D) → #frames × No.
  MatrixXd predict(const Eigen::Ref<const VectorXd>& theta, const Eigen::Ref<const MatrixXd>& X) const;
  /// f(θ) and, when `gradient` is given, ∇f(θ) (resized to parameter_count()).
  double objective(const Eigen::Ref<const VectorXd>& theta, const Eigen::Ref<const MatrixXd>& X,
                   const Eigen::Ref<const MatrixXd>& Y, double weight_decay,
                   VectorXd* gradient) const;


 private:
  Index inputs_ = 0, hidden_ = 0, outputs_ = 0;
  MlpActivation activation_ = MlpActivation::Tanh;
};

/// Minimises f by nonlinear conjugate gradient (Polak–Ribière+ with automatic restarts) and a
/// line search satisfying the strong Wolfe conditions (c1 = 1e-4, c2 = 0.1).
/// @param f          (θ, gradient*) → f(θ)
/// @param on_iterate called after each accepted step with (iteration, θ, f); returning false stops
/// @return the last iterate
VectorXd minimise_conjugate_gradient(
    const std::function<double(const VectorXd&, VectorXd*)>& f, VectorXd theta, int max_iterations,
    const std::function<bool(int, const VectorXd&, double)>& on_iterate);

class MlpModel : public SequenceModel {
 public:
  explicit MlpModel(MlpParams params = MlpParams()) : params_(params) { validate(params_); }
  std::string kind() const override { return "mlp"; }
  int input_order() const override { return params_.input_order; }
  int output_order() const override { return params_.output_order; }
  void fit(const SequenceSet<double>& train) override;
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t seed) const override;
  nlohmann::ordered_json to_json() const override;
  static MlpModel from_json(const nlohmann::json& j);

  const MlpParams& params() const { return params_; }
  /// The training objective after each iteration (non-increasing).
  const std::vector<double>& objective_history() const { return objective_history_; }
  /// Validation MSE after each iteration (empty without validation sequences).
  const std::vector<double>& validation_history() const { return validation_history_; }

 private:
  MlpParams params_;
  Index input_dims_ = 0;
  MlpNetwork network_;
  VectorXd theta_;
  std::vector<double> objective_history_, validation_history_;
};

}  // namespace fetrans
