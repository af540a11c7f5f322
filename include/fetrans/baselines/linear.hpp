#pragma once
/// @file linear.hpp
/// The paper's linear baselines (MODEL.md section 4), both ridge regressions with the penalty
/// chosen by cross-validation over whole training sequences (never over frames, whose
/// neighbours would leak into the held-out fold):
/// - LR: the current input frame to the current output frame, o_t ≈ s_t B + b;
/// - AR: the N-frame input window and the M-frame output history to the output frame,
///   o_t ≈ [Xo | Xs] B + b, fitted teacher-forced and run autoregressively.

#include <vector>

#include "fetrans/baselines/ridge.hpp"
#include "fetrans/baselines/sequence_model.hpp"
#include "fetrans/core/params.hpp"

namespace fetrans {

/// The ridge penalty's parameters, shared by LR and AR (declared once here).
template <class V>
void visit_ridge_params(V&& v, int& cv_folds, double& ridge_lambda) {
  v(param("cv_folds", cv_folds, 5)
        .min(0)
        .max(100)
        .help("folds (by sequence) to choose the ridge penalty; 0: use ridge_lambda as given"));
  v(param("ridge_lambda", ridge_lambda, 1.0)
        .min(0.0)
        .help("ridge penalty when cv_folds is 0"));
}

struct LrParams {
  int cv_folds;
  double ridge_lambda;
  FETRANS_PARAMS(LrParams)
  template <class V>
  void visit(V&& v) {
    visit_ridge_params(v, cv_folds, ridge_lambda);
  }
};

struct ArParams {
  int input_order;
  int output_order;
  int cv_folds;
  double ridge_lambda;
  FETRANS_PARAMS(ArParams)
  template <class V>
  void visit(V&& v) {
    v(param("input_order", input_order, 4).min(1).max(1000).help("input window N (frames)"));
    v(param("output_order", output_order, 6).min(1).max(1000).help("output history M (frames)"));
    visit_ridge_params(v, cv_folds, ridge_lambda);
  }
};

/// One candidate penalty and its cross-validated mean squared error per output value.
struct RidgeCvPoint {
  double lambda;
  double mse;
};

/// Chooses λ from the grid n·10^k, k = −8 … 1 (n = training frames; with unit-variance features
/// the Gram matrix's diagonal is about n, so the grid spans no shrinkage to strong shrinkage),
/// by `folds`-fold cross-validation over the given per-sequence design matrices (sequence i in
/// fold i mod folds). Returns the grid with its errors; the best is the minimum.
/// @param X  per sequence: #frames × #inputs
/// @param Y  per sequence: #frames × #outputs
std::vector<RidgeCvPoint> cross_validate_ridge(const std::vector<MatrixXd>& X,
                                               const std::vector<MatrixXd>& Y, int folds);

/// Fits a ridge regression on the stacked sequences with λ chosen by cross_validate_ridge
/// (cv_folds ≥ 2), or λ = ridge_lambda (cv_folds = 0). `owner` names the model in errors.
RidgeFit fit_ridge_by_sequence(const std::vector<MatrixXd>& X, const std::vector<MatrixXd>& Y,
                               int cv_folds, double ridge_lambda, const std::string& owner,
                               std::vector<RidgeCvPoint>* cv = nullptr);

class LrModel : public SequenceModel {
 public:
  explicit LrModel(LrParams params = LrParams()) : params_(params) { validate(params_); }
  std::string kind() const override { return "lr"; }
  int input_order() const override { return 1; }
  int output_order() const override { return 0; }
  void fit(const SequenceSet<double>& train) override;
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t seed) const override;
  nlohmann::ordered_json to_json() const override;
  static LrModel from_json(const nlohmann::json& j);

  const LrParams& params() const { return params_; }
  const RidgeFit& ridge() const { return ridge_; }
  const std::vector<RidgeCvPoint>& cross_validation() const { return cv_; }

 private:
  LrParams params_;
  RidgeFit ridge_;
  std::vector<RidgeCvPoint> cv_;
};

class ArModel : public SequenceModel {
 public:
  explicit ArModel(ArParams params = ArParams()) : params_(params) { validate(params_); }
  std::string kind() const override { return "ar"; }
  int input_order() const override { return params_.input_order; }
  int output_order() const override { return params_.output_order; }
  void fit(const SequenceSet<double>& train) override;
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t seed) const override;
  nlohmann::ordered_json to_json() const override;
  static ArModel from_json(const nlohmann::json& j);

  const ArParams& params() const { return params_; }
  /// Coefficients over [Xo | Xs] (layout of sequences.hpp) and the intercept.
  const RidgeFit& ridge() const { return ridge_; }
  const std::vector<RidgeCvPoint>& cross_validation() const { return cv_; }

 private:
  ArParams params_;
  Index input_dims_ = 0;
  RidgeFit ridge_;
  std::vector<RidgeCvPoint> cv_;
};

/// Per-sequence design matrices of the AR regression: history rows [Xo | Xs] and targets o_t
/// of every valid frame (the helper the AR baseline and the IOTRBM's AR initialiser share).
void ar_design(const SequenceSet<double>& data, int input_order, int output_order,
               std::vector<MatrixXd>& X, std::vector<MatrixXd>& Y);

}  // namespace fetrans
