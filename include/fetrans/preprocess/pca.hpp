#pragma once
/// @file pca.hpp
/// Principal component analysis of marker frames (one side of the pairs), as the paper reduces
/// each side to 30 dimensions keeping 99% or more of the variance.

#include <nlohmann/json.hpp>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

struct PcaParams {
  int n_components;
  double variance_fraction;
  FETRANS_PARAMS(PcaParams)
  template <class V>
  void visit(V&& v) {
    v(param("n_components", n_components, 30)
          .min(0)
          .help("number of components kept; 0: the fewest reaching variance_fraction"));
    v(param("variance_fraction", variance_fraction, 0.99)
          .above(0.0)
          .max(1.0)
          .help("fraction of the variance to keep when n_components is 0"));
  }
};

/// PCA by the eigendecomposition of the sample covariance (n − 1). Components are sorted by
/// decreasing variance, and each is signed so that its largest-magnitude loading is positive
/// (the first such loading on a tie), which makes the fit reproducible.
class Pca {
 public:
  explicit Pca(PcaParams params = PcaParams());

  /// @param X  #frames × #dims, at least 2 frames, all finite
  /// Throws InvalidArgument for n_components > #dims ("Pca::fit: n_components (40) exceeds the
  /// data's 30 dimensions"), too few frames, non-finite values or data without variance.
  void fit(const Eigen::Ref<const MatrixXd>& X);

  /// Coefficients: (X − mean) · components.   X: #frames × #dims → #frames × #components
  MatrixXd transform(const Eigen::Ref<const MatrixXd>& X) const;
  /// Back to data space: Z · componentsᵀ + mean.   Z: #frames × #components → #frames × #dims
  MatrixXd inverse_transform(const Eigen::Ref<const MatrixXd>& Z) const;

  bool fitted() const { return components_.size() > 0; }
  const PcaParams& params() const { return params_; }
  Index dims() const { return components_.rows(); }
  Index n_components() const { return components_.cols(); }
  const RowVectorXd& mean() const { return mean_; }
  /// #dims × #components, orthonormal columns.
  const MatrixXd& components() const { return components_; }
  /// #components: the variance along each component.
  const VectorXd& explained_variance() const { return explained_variance_; }
  /// The data's total variance (the trace of its covariance).
  double total_variance() const { return total_variance_; }
  /// The fraction of the variance the kept components retain.
  double retained_variance_fraction() const;

  nlohmann::ordered_json to_json() const;
  static Pca from_json(const nlohmann::json& j);

 private:
  void check_fitted(const char* who, Index cols, Index expected) const;

  PcaParams params_;
  RowVectorXd mean_;
  MatrixXd components_;
  VectorXd explained_variance_;
  double total_variance_ = 0;
};

}  // namespace fetrans
