#include "fetrans/baselines/ridge.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "fetrans/core/errors.hpp"

namespace fetrans {

MatrixXd RidgeFit::predict(const Eigen::Ref<const MatrixXd>& X) const {
  if (X.cols() != coefficients.rows())
    throw ShapeError("RidgeFit::predict: X has " + std::to_string(X.cols()) +
                     " columns, the fit expects " + std::to_string(coefficients.rows()));
  MatrixXd Y = X * coefficients;
  Y.rowwise() += intercept;
  return Y;
}

RidgeFit fit_ridge(const Eigen::Ref<const MatrixXd>& X, const Eigen::Ref<const MatrixXd>& Y,
                   double lambda) {
  if (X.rows() != Y.rows())
    throw ShapeError("fit_ridge: X has " + std::to_string(X.rows()) + " rows but Y has " +
                     std::to_string(Y.rows()));
  if (X.rows() == 0) throw ShapeError("fit_ridge: no frames to fit");
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw InvalidArgument("fit_ridge: lambda (" + std::to_string(lambda) +
                          ") must be a finite number >= 0");
  if (!X.allFinite() || !Y.allFinite())
    throw InvalidArgument("fit_ridge: X or Y contains non-finite values");

  const RowVectorXd x_mean = X.colwise().mean();
  const RowVectorXd y_mean = Y.colwise().mean();
  RidgeFit fit;
  fit.lambda = lambda;
  if (X.cols() == 0) {
    fit.coefficients.resize(0, Y.cols());
    fit.intercept = y_mean;
    return fit;
  }
  const MatrixXd Xc = X.rowwise() - x_mean;
  MatrixXd gram(X.cols(), X.cols());
  gram.setZero();
  gram.selfadjointView<Eigen::Lower>().rankUpdate(Xc.transpose());
  gram.diagonal().array() += lambda;
  const Eigen::LDLT<MatrixXd> ldlt(gram);
  // A pivot at rounding level of the largest one means a (numerically) singular system.
  const auto pivots = ldlt.vectorD().cwiseAbs();
  const double tiny = pivots.maxCoeff() * static_cast<double>(X.cols()) *
                      std::numeric_limits<double>::epsilon();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > tiny))
    throw NumericalError("fit_ridge: the normal equations are singular (X has dependent or "
                         "constant columns); use lambda > 0");
  fit.coefficients = ldlt.solve(Xc.transpose() * (Y.rowwise() - y_mean));
  fit.intercept = y_mean - x_mean * fit.coefficients;
  if (!fit.coefficients.allFinite())
    throw NumericalError("fit_ridge: the solution is not finite (lambda " +
                         std::to_string(lambda) + ")");
  return fit;
}

}  // namespace fetrans
