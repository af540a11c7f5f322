#pragma once
/// @file ridge.hpp
/// Ridge regression with an unpenalised intercept: the LR and AR baselines and the initialiser of
/// the IOTRBM's directed weights C and P (MODEL.md section 4).

#include "fetrans/core/types.hpp"

namespace fetrans {

/// A fitted ridge regression Y ≈ X B + 1 b.
struct RidgeFit {
  MatrixXd coefficients;  ///< B: #inputs × #outputs
  RowVectorXd intercept;  ///< b: 1 × #outputs
  double lambda = 0.0;    ///< the penalty it was fitted with

  /// Predictions, one row per frame. @param X  #frames × #inputs  @return #frames × #outputs
  MatrixXd predict(const Eigen::Ref<const MatrixXd>& X) const;
};

/// Minimises ‖Y − X B − 1 b‖² + λ‖B‖² (the intercept b is not penalised), in closed form: the
/// columns are centred, then (Xcᵀ Xc + λ I) B = Xcᵀ Yc is solved by an LDLT factorisation and
/// b = ȳ − x̄ B.
/// @param X       #frames × #inputs (#inputs may be 0: then B is empty and b the mean of Y)
/// @param Y       #frames × #outputs
/// @param lambda  ≥ 0; 0 is ordinary least squares and needs X of full column rank
/// Throws ShapeError for mismatched rows or no frames, InvalidArgument for a negative or
/// non-finite λ or non-finite data, NumericalError when the normal equations are singular.
RidgeFit fit_ridge(const Eigen::Ref<const MatrixXd>& X, const Eigen::Ref<const MatrixXd>& Y,
                   double lambda);

}  // namespace fetrans
