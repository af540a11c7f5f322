#include "fetrans/preprocess/pca.hpp"

#include <cmath>
#include <string>

#include "detail.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {

namespace {

void check_finite(const Eigen::Ref<const MatrixXd>& X, const char* who) {
  if (X.allFinite()) return;
  for (Index c = 0; c < X.cols(); ++c)
    for (Index r = 0; r < X.rows(); ++r)
      if (!std::isfinite(X(r, c)))
        throw InvalidArgument(std::string(who) + ": the data has a non-finite value at frame " +
                              std::to_string(r) + ", dimension " + std::to_string(c));
}

}  // namespace

Pca::Pca(PcaParams params) : params_(params) { validate(params_); }

void Pca::fit(const Eigen::Ref<const MatrixXd>& X) {
  const Index n = X.rows(), d = X.cols();
  if (params_.n_components > d)
    throw InvalidArgument("Pca::fit: n_components (" + std::to_string(params_.n_components) +
                          ") exceeds the data's " + std::to_string(d) + " dimensions");
  if (n < 2)
    throw InvalidArgument("Pca::fit: " + std::to_string(n) +
                          " frame(s) given; at least 2 are needed");
  check_finite(X, "Pca::fit");
  mean_ = X.colwise().mean();
  const MatrixXd centred = X.rowwise() - mean_;
  MatrixXd cov(d, d);
  cov.setZero();
  cov.selfadjointView<Eigen::Lower>().rankUpdate(centred.transpose(), 1.0 / double(n - 1));
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(cov.selfadjointView<Eigen::Lower>());
  if (eig.info() != Eigen::Success)
    throw NumericalError("Pca::fit: the eigendecomposition of the covariance did not converge");
  // Eigen sorts ascending; keep descending order, negative round-off clamped to zero.
  const VectorXd variance = eig.eigenvalues().reverse().cwiseMax(0.0);
  total_variance_ = variance.sum();
  if (!(total_variance_ > 0))
    throw InvalidArgument("Pca::fit: the data has no variance (every frame is the same)");
  Index k = params_.n_components;
  if (k == 0) {
    double kept = 0;
    while (k < d && kept < params_.variance_fraction * total_variance_ * (1 - 1e-12))
      kept += variance(k++);
  }
  components_ = eig.eigenvectors().rowwise().reverse().leftCols(k);
  for (Index c = 0; c < k; ++c) {
    Index arg = 0;
    components_.col(c).cwiseAbs().maxCoeff(&arg);
    if (components_(arg, c) < 0) components_.col(c) *= -1.0;
  }
  explained_variance_ = variance.head(k);
}

void Pca::check_fitted(const char* who, Index cols, Index expected) const {
  if (!fitted()) throw InvalidArgument(std::string(who) + ": the PCA has not been fitted");
  if (cols != expected)
    throw ShapeError(std::string(who) + ": " + std::to_string(cols) + " columns given, " +
                     std::to_string(expected) + " expected");
}

MatrixXd Pca::transform(const Eigen::Ref<const MatrixXd>& X) const {
  check_fitted("Pca::transform", X.cols(), dims());
  return (X.rowwise() - mean_) * components_;
}

MatrixXd Pca::inverse_transform(const Eigen::Ref<const MatrixXd>& Z) const {
  check_fitted("Pca::inverse_transform", Z.cols(), n_components());
  return (Z * components_.transpose()).rowwise() + mean_;
}

double Pca::retained_variance_fraction() const {
  return total_variance_ > 0 ? explained_variance_.sum() / total_variance_ : 0.0;
}

nlohmann::ordered_json Pca::to_json() const {
  using preprocess_detail::matrix_to_json;
  nlohmann::ordered_json j;
  j["params"] = params_to_json(params_);
  j["mean"] = matrix_to_json(mean_);
  j["components"] = matrix_to_json(components_);
  j["explained_variance"] = matrix_to_json(explained_variance_);
  j["total_variance"] = total_variance_;
  return j;
}

Pca Pca::from_json(const nlohmann::json& j) {
  using preprocess_detail::matrix_from_json;
  using preprocess_detail::required;
  const std::string owner = "Pca::from_json";
  PcaParams params;
  params_from_json(params, required(j, "params", owner));
  Pca pca(params);
  pca.mean_ = preprocess_detail::row_vector_from_json(required(j, "mean", owner), owner + ": mean");
  pca.components_ = matrix_from_json(required(j, "components", owner), owner + ": components");
  pca.explained_variance_ =
      preprocess_detail::vector_from_json(required(j, "explained_variance", owner),
                                          owner + ": explained_variance");
  const auto& total = required(j, "total_variance", owner);
  if (!total.is_number()) throw InvalidArgument(owner + ": total_variance must be a number");
  pca.total_variance_ = total.get<double>();
  if (pca.mean_.cols() != pca.components_.rows() ||
      pca.explained_variance_.size() != pca.components_.cols())
    throw InvalidArgument(owner + ": mean (" + std::to_string(pca.mean_.cols()) +
                          "), components (" + std::to_string(pca.components_.rows()) + " x " +
                          std::to_string(pca.components_.cols()) + ") and explained_variance (" +
                          std::to_string(pca.explained_variance_.size()) + ") do not fit");
  return pca;
}

}  // namespace fetrans
