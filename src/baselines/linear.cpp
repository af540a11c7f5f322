#include "fetrans/baselines/linear.hpp"

#include <cmath>
#include <limits>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"

namespace fetrans {

namespace {

// Sufficient statistics of one fold for ridge with an unpenalised intercept: the Gram matrix
// of [X 1], its product with Y, the sum of squared targets and the number of frames.
struct FoldStats {
  MatrixXd gram;
  MatrixXd cross;
  double y_squared = 0.0;
  Index frames = 0;
};

FoldStats fold_stats(const MatrixXd& X, const MatrixXd& Y) {
  MatrixXd Xa(X.rows(), X.cols() + 1);
  Xa << X, MatrixXd::Ones(X.rows(), 1);
  FoldStats s;
  s.gram = Xa.transpose() * Xa;
  s.cross = Xa.transpose() * Y;
  s.y_squared = Y.squaredNorm();
  s.frames = Y.rows();
  return s;
}

void check_design(const std::vector<MatrixXd>& X, const std::vector<MatrixXd>& Y,
                  const std::string& owner) {
  if (X.size() != Y.size() || X.empty())
    throw ShapeError(owner + ": " + std::to_string(X.size()) + " input and " +
                     std::to_string(Y.size()) + " output sequences (need the same number, >= 1)");
  for (std::size_t i = 0; i < X.size(); ++i)
    if (X[i].rows() != Y[i].rows() || X[i].cols() != X[0].cols() || Y[i].cols() != Y[0].cols())
      throw ShapeError(owner + ": sequence " + std::to_string(i) + " does not match the others' shape");
}

MatrixXd stack(const std::vector<MatrixXd>& parts) {
  Index rows = 0;
  for (const auto& p : parts) rows += p.rows();
  MatrixXd out(rows, parts.front().cols());
  Index r = 0;
  for (const auto& p : parts) {
    out.middleRows(r, p.rows()) = p;
    r += p.rows();
  }
  return out;
}

nlohmann::ordered_json cv_to_json(const std::vector<RidgeCvPoint>& cv) {
  auto out = nlohmann::ordered_json::array();
  for (const auto& point : cv) out.push_back({{"lambda", point.lambda}, {"mse", point.mse}});
  return out;
}

std::vector<RidgeCvPoint> cv_from_json(const nlohmann::json& j, const std::string& owner) {
  std::vector<RidgeCvPoint> cv;
  if (!j.is_array()) throw InvalidArgument(owner + ": 'cross_validation' must be an array");
  for (const auto& point : j)
    cv.push_back({required_field(point, "lambda", owner).get<double>(),
                  required_field(point, "mse", owner).get<double>()});
  return cv;
}

nlohmann::ordered_json ridge_to_json(const RidgeFit& fit, const std::string& owner) {
  nlohmann::ordered_json j;
  j["lambda"] = fit.lambda;
  j["coefficients"] = matrix_to_json(fit.coefficients, owner + " coefficients");
  j["intercept"] = matrix_to_json(fit.intercept, owner + " intercept");
  return j;
}

RidgeFit ridge_from_json(const nlohmann::json& j, const std::string& owner, Index inputs,
                         Index outputs) {
  RidgeFit fit;
  fit.lambda = required_field(j, "lambda", owner).get<double>();
  fit.coefficients =
      matrix_from_json(required_field(j, "coefficients", owner), owner + " coefficients", inputs, outputs);
  fit.intercept = matrix_from_json(required_field(j, "intercept", owner), owner + " intercept", 1, outputs);
  return fit;
}


template <class Params>
Params params_field(const nlohmann::json& j, const std::string& owner) {
  Params params;
  params_from_json(params, required_field(j, "params", owner));
  return params;
}

}  // namespace

std::vector<RidgeCvPoint> cross_validate_ridge(const std::vector<MatrixXd>& X,
                                               const std::vector<MatrixXd>& Y, int folds) {
  check_design(X, Y, "cross_validate_ridge");
  const auto n_seq = static_cast<int>(X.size());
  if (folds < 2 || n_seq < 2)
    throw InvalidArgument("cross_validate_ridge: needs at least 2 folds and 2 sequences (got " +
                          std::to_string(folds) + " folds, " + std::to_string(n_seq) +
                          " sequences)");
  folds = std::min(folds, n_seq);
  std::vector<FoldStats> stats(static_cast<std::size_t>(folds));
  for (int f = 0; f < folds; ++f) {
    std::vector<MatrixXd> xs, ys;
    for (int i = f; i < n_seq; i += folds) {
      xs.push_back(X[static_cast<std::size_t>(i)]);
      ys.push_back(Y[static_cast<std::size_t>(i)]);
    }
    stats[static_cast<std::size_t>(f)] = fold_stats(stack(xs), stack(ys));
  }
  FoldStats total = stats[0];
  for (int f = 1; f < folds; ++f) {
    total.gram += stats[static_cast<std::size_t>(f)].gram;
    total.cross += stats[static_cast<std::size_t>(f)].cross;
    total.frames += stats[static_cast<std::size_t>(f)].frames;
  }
  const Index p = X[0].cols();
  VectorXd penalty = VectorXd::Ones(p + 1);
  penalty(p) = 0.0;  // the intercept is not penalised
  std::vector<RidgeCvPoint> grid;
  for (int k = -8; k <= 1; ++k) {
    const double lambda = static_cast<double>(total.frames) * std::pow(10.0, k);
    double rss = 0.0;
    Index frames = 0;
    for (const auto& held_out : stats) {
      MatrixXd A = total.gram - held_out.gram;
      A.diagonal() += lambda * penalty;
      const MatrixXd W = A.ldlt().solve(total.cross - held_out.cross);
      // ‖Y − Xa W‖² from the held-out fold's statistics.
      rss += held_out.y_squared - 2.0 * (W.cwiseProduct(held_out.cross)).sum() +
             (W.cwiseProduct(held_out.gram * W)).sum();
      frames += held_out.frames;
    }
    const double mse = rss / static_cast<double>(frames * Y[0].cols());
    grid.push_back({lambda, std::isfinite(mse) ? mse : std::numeric_limits<double>::infinity()});
  }
  return grid;
}

RidgeFit fit_ridge_by_sequence(const std::vector<MatrixXd>& X, const std::vector<MatrixXd>& Y,
                               int cv_folds, double ridge_lambda, const std::string& owner,
                               std::vector<RidgeCvPoint>* cv) {
  check_design(X, Y, owner);
  double lambda = ridge_lambda;
  std::vector<RidgeCvPoint> grid;
  if (cv_folds > 0) {
    if (cv_folds < 2 || X.size() < 2)
      throw InvalidArgument(owner + ": cross-validation needs cv_folds >= 2 and at least 2 "
                            "training sequences (got " + std::to_string(cv_folds) + " folds, " +
                            std::to_string(X.size()) + " sequences); set cv_folds to 0 to use "
                            "ridge_lambda");
    grid = cross_validate_ridge(X, Y, cv_folds);
    auto best = grid.front();
    for (const auto& point : grid)
      if (point.mse < best.mse) best = point;
    lambda = best.lambda;
  }
  if (cv) *cv = grid;
  return fit_ridge(stack(X), stack(Y), lambda);
}

// ---------------------------------------------------------------------------------------- LR

void LrModel::fit(const SequenceSet<double>& train) {
  std::vector<MatrixXd> X, Y;
  for (Index n = 0; n < train.size(); ++n) {
    X.push_back(train.input(n));
    Y.push_back(train.output(n));
  }
  ridge_ = fit_ridge_by_sequence(X, Y, params_.cv_folds, params_.ridge_lambda, "LrModel::fit", &cv_);
}

MatrixXd LrModel::predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                   const Eigen::Ref<const MatrixXd>& initial_output,
                                   std::uint64_t) const {
  require_fitted(ridge_.coefficients.size() > 0);
  check_predict_arguments(input, initial_output, ridge_.coefficients.rows(), ridge_.coefficients.cols());
  const Index k = initial_output.rows();
  MatrixXd output(input.rows(), initial_output.cols());
  output.topRows(k) = initial_output;
  output.bottomRows(input.rows() - k) = ridge_.predict(input.bottomRows(input.rows() - k));
  return output;
}

nlohmann::ordered_json LrModel::to_json() const {
  require_fitted(ridge_.coefficients.size() > 0);
  nlohmann::ordered_json j;
  j["kind"] = kind();
  j["params"] = params_to_json(params_);
  j["input_dims"] = ridge_.coefficients.rows();
  j["output_dims"] = ridge_.coefficients.cols();
  j["ridge"] = ridge_to_json(ridge_, "LrModel");
  j["cross_validation"] = cv_to_json(cv_);
  return j;
}

LrModel LrModel::from_json(const nlohmann::json& j) {
  const std::string owner = "LrModel::from_json";
  LrModel model(params_field<LrParams>(j, owner));
  model.ridge_ = ridge_from_json(required_field(j, "ridge", owner), owner,
                                 count_field(j, "input_dims", owner), count_field(j, "output_dims", owner));
  model.cv_ = cv_from_json(required_field(j, "cross_validation", owner), owner);
  return model;
}

// ---------------------------------------------------------------------------------------- AR

void ar_design(const SequenceSet<double>& data, int input_order, int output_order,
               std::vector<MatrixXd>& X, std::vector<MatrixXd>& Y) {
  X.clear();
  Y.clear();
  for (Index n = 0; n < data.size(); ++n) {
    const auto frames = valid_frames(data, input_order, output_order, {n});
    if (frames.empty()) continue;
    MatrixXd O, H;
    gather_frames(data, frames.data(), static_cast<Index>(frames.size()), input_order,
                  output_order, O, H);
    X.push_back(std::move(H));
    Y.push_back(std::move(O));
  }
}

void ArModel::fit(const SequenceSet<double>& train) {
  std::vector<MatrixXd> X, Y;
  ar_design(train, params_.input_order, params_.output_order, X, Y);
  if (X.empty())
    throw InvalidArgument("ArModel::fit: no training sequence is longer than the history (" +
                          std::to_string(first_valid_time(params_.input_order, params_.output_order)) +
                          " frames)");
  ridge_ = fit_ridge_by_sequence(X, Y, params_.cv_folds, params_.ridge_lambda, "ArModel::fit", &cv_);
  input_dims_ = train.input_dims();
}

MatrixXd ArModel::predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                   const Eigen::Ref<const MatrixXd>& initial_output,
                                   std::uint64_t) const {
  require_fitted(ridge_.coefficients.size() > 0);
  check_predict_arguments(input, initial_output, input_dims_, ridge_.coefficients.cols());
  return autoregressive_rollout(input, initial_output, params_.input_order, params_.output_order,
                                [&](const RowVectorXd& row) -> RowVectorXd {
                                  return row * ridge_.coefficients + ridge_.intercept;
                                });
}

nlohmann::ordered_json ArModel::to_json() const {
  require_fitted(ridge_.coefficients.size() > 0);
  nlohmann::ordered_json j;
  j["kind"] = kind();
  j["params"] = params_to_json(params_);
  j["input_dims"] = input_dims_;
  j["output_dims"] = ridge_.coefficients.cols();
  j["ridge"] = ridge_to_json(ridge_, "ArModel");
  j["cross_validation"] = cv_to_json(cv_);
  return j;
}

ArModel ArModel::from_json(const nlohmann::json& j) {
  const std::string owner = "ArModel::from_json";
  ArModel model(params_field<ArParams>(j, owner));
  model.input_dims_ = count_field(j, "input_dims", owner);
  const Index no = count_field(j, "output_dims", owner);
  model.ridge_ = ridge_from_json(required_field(j, "ridge", owner), owner,
                                 history_dims(model.input_dims_, no, model.params_.input_order,
                                              model.params_.output_order),
                                 no);
  model.cv_ = cv_from_json(required_field(j, "cross_validation", owner), owner);
  return model;
}

}  // namespace fetrans
