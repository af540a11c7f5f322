#pragma once
/// @file iotrbm_impl.hpp
/// Bodies of iotrbm.hpp's templates.

#include <cmath>
#include <string>

#include <algorithm>
#include <iterator>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"

namespace fetrans {

namespace detail {

/// Logistic sigmoid, element-wise in place. 1 / (1 + e^{-x}) is safe in IEEE arithmetic: e^{-x}
/// overflows to +inf for very negative x and the quotient is then 0, never NaN.
template <class Derived>
void sigmoid_in_place(Eigen::MatrixBase<Derived>& m) {
  m.array() = ((-m.array()).exp() + 1).inverse();
}

/// log(1 + e^x) without overflow: max(x, 0) + log1p(e^{-|x|}).
template <class Derived>
auto softplus(const Eigen::ArrayBase<Derived>& x) {
  return x.max(0) + (-x.abs()).exp().log1p();
}

/// The 2^Nh binary hidden states, one per row: S(k, j) = bit j of k.
inline MatrixXd hidden_states(Index hidden_units) {
  const Index count = Index{1} << hidden_units;
  MatrixXd S(count, hidden_units);
  for (Index j = 0; j < hidden_units; ++j)
    for (Index k = 0; k < count; ++k) S(k, j) = static_cast<double>((k >> j) & 1);
  return S;
}

/// Rows per block when a #rows × 2^Nh matrix is formed: about 32 MB of doubles at most.
inline Index exact_block_rows(Index hidden_units) {
  return std::max<Index>(1, (Index{1} << 22) >> hidden_units);
}

}  // namespace detail

// ---- IotrbmGradient ----

template <class Scalar>
IotrbmGradient<Scalar> IotrbmGradient<Scalar>::zeros(Index output_dims, Index hidden_units,
                                                     Index history_dims) {
  IotrbmGradient g;
  g.W = Matrix<Scalar>::Zero(output_dims, hidden_units);
  g.A = Matrix<Scalar>::Zero(output_dims + hidden_units, history_dims);
  g.b = Vector<Scalar>::Zero(output_dims + hidden_units);
  return g;
}

// ---- Iotrbm ----

template <class Scalar>
Iotrbm<Scalar>::Iotrbm(const IotrbmParams& params, Index input_dims, Index output_dims)
    : params_(params), ns_(input_dims), no_(output_dims) {
  validate(params_);
  if (input_dims < 0 || output_dims < 1)
    throw InvalidArgument("Iotrbm: input_dims (" + std::to_string(input_dims) +
                          ") must be >= 0 and output_dims (" + std::to_string(output_dims) +
                          ") >= 1");
  const Index nh = params_.hidden_units;
  W_ = MatrixS::Zero(no_, nh);
  A_ = MatrixS::Zero(no_ + nh,
                     fetrans::history_dims(ns_, no_, params_.input_order, params_.output_order));
  b_ = VectorS::Zero(no_ + nh);
}

template <class Scalar>
template <class DX>
void Iotrbm<Scalar>::check_history(const char* where, const Eigen::MatrixBase<DX>& X) const {
  if (X.cols() != history_dims())
    throw ShapeError(std::string("Iotrbm::") + where + ": X has " + std::to_string(X.cols()) +
                     " columns, expected M·No + N·Ns = " + std::to_string(history_dims()));
}

template <class Scalar>
template <class DO, class DX>
void Iotrbm<Scalar>::check_frames(const char* where, const Eigen::MatrixBase<DO>& O,
                                  const Eigen::MatrixBase<DX>& X) const {
  check_history(where, X);
  if (O.cols() != no_ || O.rows() != X.rows())
    throw ShapeError(std::string("Iotrbm::") + where + ": O is " + std::to_string(O.rows()) +
                     " × " + std::to_string(O.cols()) + ", expected " + std::to_string(X.rows()) +
                     " × " + std::to_string(no_) + " (one output row per history row)");
}

template <class Scalar>
void Iotrbm<Scalar>::check_exact(const char* where) const {
  if (hidden_units() > kMaxExactHidden)
    throw InvalidArgument(std::string("Iotrbm::") + where + ": hidden_units (" +
                          std::to_string(hidden_units()) + ") exceeds " +
                          std::to_string(kMaxExactHidden) +
                          ", the most whose 2^Nh states can be enumerated");
}

template <class Scalar>
template <class DX>
Matrix<Scalar> Iotrbm<Scalar>::dynamic_biases(const Eigen::MatrixBase<DX>& X) const {
  check_history("dynamic_biases", X);
  MatrixS hat(X.rows(), A_.rows());
  hat.noalias() = X * A_.transpose();  // eqs. (8), (9)
  hat.rowwise() += b_.transpose();
  return hat;
}

template <class Scalar>
template <class DO, class DD>
Matrix<Scalar> Iotrbm<Scalar>::hidden_probabilities(const Eigen::MatrixBase<DO>& O,
                                                    const Eigen::MatrixBase<DD>& dhat) const {
  MatrixS p = dhat;
  p.noalias() += O * W_;  // eq. (12)
  detail::sigmoid_in_place(p);
  return p;
}

template <class Scalar>
template <class DH, class DC>
Matrix<Scalar> Iotrbm<Scalar>::output_means(const Eigen::MatrixBase<DH>& H,
                                            const Eigen::MatrixBase<DC>& chat) const {
  MatrixS mean = chat;
  mean.noalias() += H * W_.transpose();  // eq. (13)
  return mean;
}

template <class Scalar>
template <class DO, class DX>
Vector<Scalar> Iotrbm<Scalar>::free_energy(const Eigen::MatrixBase<DO>& O,
                                           const Eigen::MatrixBase<DX>& X) const {
  check_frames("free_energy", O, X);
  const MatrixS hat = dynamic_biases(X);
  MatrixS act = hat.rightCols(hidden_units());
  act.noalias() += O * W_;
  return Scalar(0.5) * (O - hat.leftCols(no_)).rowwise().squaredNorm() -
         detail::softplus(act.array()).matrix().rowwise().sum();
}

template <class Scalar>
template <class DO, class DX>
IotrbmGradient<Scalar> Iotrbm<Scalar>::free_energy_gradient(const Eigen::MatrixBase<DO>& O,
                                                            const Eigen::MatrixBase<DX>& X) const {
  check_frames("free_energy_gradient", O, X);
  // With r = o − ĉ and σ = p(h = 1 | o): ∂F/∂W = −o σᵀ, ∂F/∂[c; d] = −[r; σ],
  // ∂F/∂A = −[r; σ] xᵀ (x the history row).
  MatrixS delta = dynamic_biases(X);
  delta.leftCols(no_) = O - delta.leftCols(no_);
  auto sigma = delta.rightCols(hidden_units());
  sigma.noalias() += O * W_;
  detail::sigmoid_in_place(sigma);
  IotrbmGradient<Scalar> g;
  g.W.noalias() = -(O.transpose() * sigma);
  g.A.noalias() = -(delta.transpose() * X);
  g.b = -delta.colwise().sum().transpose();
  return g;
}

template <class Scalar>
template <class DO, class DX>
VectorXd Iotrbm<Scalar>::log_likelihood(const Eigen::MatrixBase<DO>& O,
                                        const Eigen::MatrixBase<DX>& X) const {
  check_frames("log_likelihood", O, X);
  check_exact("log_likelihood");
  const MatrixXd W = W_.template cast<double>();
  const MatrixXd S = detail::hidden_states(hidden_units());
  const MatrixXd WS = S * W.transpose();  // 2^Nh × No: the mixture's mean offsets W h
  const RowVectorXd half_norm = 0.5 * WS.rowwise().squaredNorm().transpose();
  const double log_2pi = std::log(2.0 * 3.14159265358979323846);
  const Index nh = hidden_units(), rows = O.rows(), block = detail::exact_block_rows(nh);
  VectorXd out(rows);
  for (Index begin = 0; begin < rows; begin += block) {
    const Index count = std::min(block, rows - begin);
    const MatrixXd o = O.middleRows(begin, count).template cast<double>();
    MatrixXd hat = X.middleRows(begin, count).template cast<double>() *
                   A_.template cast<double>().transpose();
    hat.rowwise() += b_.template cast<double>().transpose();
    const auto chat = hat.leftCols(no_);
    const auto dhat = hat.rightCols(nh);
    // log Z − (No/2) log 2π = log Σ_h exp(d̂ᵀh + ĉᵀW h + ½‖W h‖²), per row.
    MatrixXd a = dhat * S.transpose();
    a.noalias() += chat * WS.transpose();
    a.rowwise() += half_norm;
    const VectorXd a_max = a.rowwise().maxCoeff();
    const VectorXd log_z =
        a_max.array() + (a.colwise() - a_max).array().exp().rowwise().sum().log();
    MatrixXd act = dhat;
    act.noalias() += o * W;
    const VectorXd free = 0.5 * (o - chat).rowwise().squaredNorm() -
                          detail::softplus(act.array()).matrix().rowwise().sum();
    out.segment(begin, count) = -free.array() - log_z.array() - 0.5 * no_ * log_2pi;
  }
  return out;
}

template <class Scalar>
template <class DX>
Matrix<Scalar> Iotrbm<Scalar>::sample_exact(const Eigen::MatrixBase<DX>& X,
                                            std::vector<RandomStream>& streams) const {
  check_history("sample_exact", X);
  check_exact("sample_exact");
  if (static_cast<Index>(streams.size()) < X.rows())
    throw InvalidArgument("Iotrbm::sample_exact: " + std::to_string(streams.size()) +
                          " random streams for " + std::to_string(X.rows()) + " rows");
  const MatrixXd W = W_.template cast<double>();
  const MatrixXd S = detail::hidden_states(hidden_units());
  const MatrixXd WS = S * W.transpose();
  const RowVectorXd half_norm = 0.5 * WS.rowwise().squaredNorm().transpose();
  MatrixXd hat = X.template cast<double>() * A_.template cast<double>().transpose();
  hat.rowwise() += b_.template cast<double>().transpose();
  MatrixS out(X.rows(), no_);
  RowVectorXd a(S.rows());
  for (Index i = 0; i < X.rows(); ++i) {
    a.noalias() = hat.row(i).tail(hidden_units()) * S.transpose();
    a.noalias() += hat.row(i).head(no_) * WS.transpose();
    a += half_norm;
    const RowVectorXd weight = (a.array() - a.maxCoeff()).exp().matrix();
    // Inverse-CDF draw of the hidden state k from its marginal weights.
    double u = streams[i].uniform() * weight.sum();
    Index k = 0;
    while (k + 1 < weight.size() && u >= weight(k)) u -= weight(k++);
    for (Index j = 0; j < no_; ++j)
      out(i, j) = static_cast<Scalar>(hat(i, j) + WS(k, j) + streams[i].normal());
  }
  return out;
}

template <class Scalar>
const char* Iotrbm<Scalar>::first_non_finite() const {
  if (!W_.allFinite()) return "W";
  if (!c().allFinite()) return "c";
  if (!d().allFinite()) return "d";
  if (!C().allFinite()) return "C";
  if (!P().allFinite()) return "P";
  if (!D().allFinite()) return "D";
  if (!Q().allFinite()) return "Q";
  return nullptr;
}

template <class Scalar>
nlohmann::ordered_json Iotrbm<Scalar>::to_json() const {
  nlohmann::ordered_json j;
  j["format"] = "fetrans-iotrbm";
  j["version"] = 1;
  j["params"] = params_to_json(params_);
  j["input_dims"] = ns_;
  j["output_dims"] = no_;
  auto put = [&j](const char* name, const auto& m) {
    j[name] = matrix_to_json(m.template cast<double>(), std::string("Iotrbm::to_json: ") + name);
  };
  put("W", W_);
  put("c", c());
  put("d", d());
  put("C", C());
  put("D", D());
  if (ns_ > 0) {
    put("P", P());
    put("Q", Q());
  }
  return j;
}

template <class Scalar>
Iotrbm<Scalar> Iotrbm<Scalar>::from_json(const nlohmann::json& j) {
  const std::string owner = "Iotrbm::from_json";
  if (!j.is_object())
    throw InvalidArgument(owner + ": expected a JSON object, got " + std::string(j.type_name()));
  const auto& format = required_field(j, "format", owner);
  if (format != "fetrans-iotrbm")
    throw InvalidArgument(owner + ": 'format' must be \"fetrans-iotrbm\", got " + format.dump());
  const auto& version = required_field(j, "version", owner);
  if (version != 1)
    throw InvalidArgument(owner + ": weights format version " + version.dump() +
                          " is not supported (this library reads version 1)");
  for (const auto& item : j.items()) {
    static const char* const known[] = {"format", "version", "params", "input_dims",
                                        "output_dims", "W", "c", "d", "C", "D", "P", "Q"};
    if (std::none_of(std::begin(known), std::end(known),
                     [&](const char* k) { return item.key() == k; }))
      throw InvalidArgument(owner + ": unknown field '" + item.key() + "'");
  }
  IotrbmParams params;
  params_from_json(params, required_field(j, "params", owner));
  auto dims = [&](const char* key, Index min) {
    const auto& v = required_field(j, key, owner);
    if (!v.is_number_integer() || v.get<std::int64_t>() < min)
      throw InvalidArgument(owner + ": '" + key + "' must be an integer >= " +
                            std::to_string(min) + ", got " + v.dump());
    return static_cast<Index>(v.get<std::int64_t>());
  };
  const Index ns = dims("input_dims", 0), no = dims("output_dims", 1);
  Iotrbm model(params, ns, no);
  auto get = [&](const char* name, const char* shape, auto&& block) {
    block = matrix_from_json(required_field(j, name, owner),
                             owner + ": '" + name + "' (" + shape + ")", block.rows(),
                             block.cols())
                .template cast<Scalar>();
  };
  get("W", "output_dims × hidden_units", model.W_);
  get("c", "output_dims × 1", model.c());
  get("d", "hidden_units × 1", model.d());
  get("C", "output_dims × output_order·output_dims", model.C());
  get("D", "hidden_units × output_order·output_dims", model.D());
  if (ns > 0) {
    get("P", "output_dims × input_order·input_dims", model.P());
    get("Q", "hidden_units × input_order·input_dims", model.Q());
  } else if (j.contains("P") || j.contains("Q")) {
    throw InvalidArgument(owner + ": 'P' and 'Q' must be absent when input_dims is 0");
  }
  return model;
}

}  // namespace fetrans
