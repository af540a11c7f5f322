#include "fetrans/preprocess/normalise.hpp"

#include <cmath>
#include <string>

#include "detail.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {

Normaliser::Normaliser(NormaliseParams params) : params_(params) { validate(params_); }

void Normaliser::fit(const Eigen::Ref<const MatrixXd>& X) {
  const Index n = X.rows(), d = X.cols();
  if (n < 2)
    throw InvalidArgument("Normaliser::fit: " + std::to_string(n) +
                          " frame(s) given; at least 2 are needed");
  if (d == 0) throw InvalidArgument("Normaliser::fit: the data has no dimensions");
  if (!X.allFinite()) throw InvalidArgument("Normaliser::fit: the data has non-finite values");
  mean_ = X.colwise().mean();
  const RowVectorXd sd =
      ((X.rowwise() - mean_).colwise().squaredNorm() / static_cast<double>(n - 1)).cwiseSqrt();
  // "Zero" relative to the largest spread: what is left of a constant after round-off.
  const double tiny = 1e-10 * sd.maxCoeff();
  if (params_.mode == NormaliseMode::PerDim) {
    for (Index c = 0; c < d; ++c)
      if (!(sd(c) > tiny))
        throw InvalidArgument("Normaliser::fit: dimension " + std::to_string(c) +
                              " has zero variance (std " + preprocess_detail::format_number(sd(c)) +
                              "); per-dimension normalisation cannot scale it");
    scale_ = sd;
  } else {
    const double global = sd.mean();  // the paper's one average standard deviation
    if (!(global > 0))
      throw InvalidArgument("Normaliser::fit: every dimension has zero variance");
    scale_ = RowVectorXd::Constant(d, global);
  }
}

void Normaliser::check_fitted(const char* who, Index cols) const {
  if (!fitted()) throw InvalidArgument(std::string(who) + ": the normaliser has not been fitted");
  if (cols != dims())
    throw ShapeError(std::string(who) + ": " + std::to_string(cols) + " columns given, " +
                     std::to_string(dims()) + " expected");
}

MatrixXd Normaliser::transform(const Eigen::Ref<const MatrixXd>& X) const {
  check_fitted("Normaliser::transform", X.cols());
  return (X.rowwise() - mean_).array().rowwise() / scale_.array();
}

MatrixXd Normaliser::inverse_transform(const Eigen::Ref<const MatrixXd>& Z) const {
  check_fitted("Normaliser::inverse_transform", Z.cols());
  return (Z.array().rowwise() * scale_.array()).matrix().rowwise() + mean_;
}

nlohmann::ordered_json Normaliser::to_json() const {
  nlohmann::ordered_json j;
  j["params"] = params_to_json(params_);
  j["mean"] = preprocess_detail::matrix_to_json(mean_);
  j["scale"] = preprocess_detail::matrix_to_json(scale_);
  return j;
}

Normaliser Normaliser::from_json(const nlohmann::json& j) {
  using preprocess_detail::required;
  const std::string owner = "Normaliser::from_json";
  NormaliseParams params;
  params_from_json(params, required(j, "params", owner));
  Normaliser out(params);
  out.mean_ = preprocess_detail::row_vector_from_json(required(j, "mean", owner), owner + ": mean");
  out.scale_ = preprocess_detail::row_vector_from_json(required(j, "scale", owner), owner + ": scale");
  if (out.mean_.cols() != out.scale_.cols())
    throw InvalidArgument(owner + ": mean and scale must have the same length");
  if (!(out.scale_.array() > 0).all())
    throw InvalidArgument(owner + ": every scale must be positive");
  return out;
}

}  // namespace fetrans
