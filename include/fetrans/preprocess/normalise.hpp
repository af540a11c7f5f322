#pragma once
/// @file normalise.hpp
/// Normalisation of features (PCA coefficients) before learning: the IOTRBM's Gaussian units
/// have unit variance, so every dimension should have roughly unit variance (MODEL.md §1).

#include <nlohmann/json.hpp>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

enum class NormaliseMode {
  PerDim,  ///< z-score each dimension
  Global   ///< subtract each dimension's mean, divide all by one average standard deviation (paper)
};

struct NormaliseParams {
  NormaliseMode mode;
  FETRANS_PARAMS(NormaliseParams)
  template <class V>
  void visit(V&& v) {
    v(param("normalise_mode", mode, NormaliseMode::PerDim)
          .choices({{"per_dim", NormaliseMode::PerDim}, {"global", NormaliseMode::Global}})
          .help("z-score per dimension, or the paper's single global scale"));
  }
};

/// x ↦ (x − mean) / scale per dimension; scale is the sample standard deviation (n − 1) of each
/// dimension, or their mean for every dimension in the global mode.
class Normaliser {
 public:
  explicit Normaliser(NormaliseParams params = NormaliseParams());

  /// @param X  #frames × #dims, at least 2 frames, all finite
  /// Throws InvalidArgument naming the dimension when one has zero variance (per_dim), or when
  /// all do (global).
  void fit(const Eigen::Ref<const MatrixXd>& X);
  /// X: #frames × #dims → #frames × #dims
  MatrixXd transform(const Eigen::Ref<const MatrixXd>& X) const;
  MatrixXd inverse_transform(const Eigen::Ref<const MatrixXd>& Z) const;

  bool fitted() const { return scale_.size() > 0; }
  const NormaliseParams& params() const { return params_; }
  Index dims() const { return scale_.size(); }
  const RowVectorXd& mean() const { return mean_; }
  const RowVectorXd& scale() const { return scale_; }

  nlohmann::ordered_json to_json() const;
  static Normaliser from_json(const nlohmann::json& j);

 private:
  void check_fitted(const char* who, Index cols) const;

  NormaliseParams params_;
  RowVectorXd mean_;
  RowVectorXd scale_;
};

}  // namespace fetrans
