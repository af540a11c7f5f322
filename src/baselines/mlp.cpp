#include "fetrans/baselines/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"
#include "fetrans/core/random.hpp"

namespace fetrans {

namespace {

// Views of the blocks of θ = [W1 | b1 | W2 | b2].
struct ConstWeights {
  Eigen::Map<const MatrixXd> W1;
  Eigen::Map<const RowVectorXd> b1;
  Eigen::Map<const MatrixXd> W2;
  Eigen::Map<const RowVectorXd> b2;
};

ConstWeights view(const double* p, Index D, Index H, Index No) {
  return {Eigen::Map<const MatrixXd>(p, D, H), Eigen::Map<const RowVectorXd>(p + D * H, H),
          Eigen::Map<const MatrixXd>(p + D * H + H, H, No),
          Eigen::Map<const RowVectorXd>(p + D * H + H + H * No, No)};
}

// Hidden activations act(X W1 + b1), in place.
void activate(MatrixXd& A, MlpActivation activation) {
  if (activation == MlpActivation::Tanh) {
    A = A.array().tanh().matrix();
  } else {
    // sigmoid(a) = ½ (1 + tanh(a/2)): stable for any |a|.
    A = (0.5 * (1.0 + (0.5 * A.array()).tanh())).matrix();
  }
}

}  // namespace

MlpNetwork::MlpNetwork(Index inputs, Index hidden, Index outputs, MlpActivation activation)
    : inputs_(inputs), hidden_(hidden), outputs_(outputs), activation_(activation) {}

MatrixXd MlpNetwork::predict(const Eigen::Ref<const VectorXd>& theta,
                             const Eigen::Ref<const MatrixXd>& X) const {
  const auto w = view(theta.data(), inputs_, hidden_, outputs_);
  MatrixXd A = (X * w.W1).rowwise() + w.b1;
  activate(A, activation_);
  return (A * w.W2).rowwise() + w.b2;
}

double MlpNetwork::objective(const Eigen::Ref<const VectorXd>& theta,
                             const Eigen::Ref<const MatrixXd>& X,
                             const Eigen::Ref<const MatrixXd>& Y, double weight_decay,
                             VectorXd* gradient) const {
  const auto w = view(theta.data(), inputs_, hidden_, outputs_);
  const double n = static_cast<double>(X.rows());
  MatrixXd Hh = (X * w.W1).rowwise() + w.b1;
  activate(Hh, activation_);
  const MatrixXd R = ((Hh * w.W2).rowwise() + w.b2) - Y;
  const double f = 0.5 * R.squaredNorm() / n +
                   0.5 * weight_decay * (w.W1.squaredNorm() + w.W2.squaredNorm());
  if (!gradient) return f;
  gradient->resize(parameter_count());
  double* g = gradient->data();
  const Index D = inputs_, H = hidden_, No = outputs_;
  const MatrixXd dY = R / n;
  Eigen::Map<MatrixXd>(g + D * H + H, H, No) = Hh.transpose() * dY + weight_decay * w.W2;
  Eigen::Map<RowVectorXd>(g + D * H + H + H * No, No) = dY.colwise().sum();
  MatrixXd dA = dY * w.W2.transpose();
  if (activation_ == MlpActivation::Tanh)
    dA.array() *= 1.0 - Hh.array().square();
  else
    dA.array() *= Hh.array() * (1.0 - Hh.array());
  Eigen::Map<MatrixXd>(g, D, H) = X.transpose() * dA + weight_decay * w.W1;
  Eigen::Map<RowVectorXd>(g + D * H, H) = dA.colwise().sum();
  return f;
}

// ------------------------------------------------------------------- conjugate gradient

namespace {

struct LinePoint {
  double alpha = 0.0;
  double value = 0.0;
  double slope = 0.0;  // φ'(α) = ∇f(θ + α d) · d
  VectorXd gradient;
};

// A minimiser of the cubic through (a, φa, φ'a) and (b, φb, φ'b), kept inside the middle 80%
// of [a, b]; bisection when the cubic has no usable minimum.
double safeguarded_cubic(const LinePoint& a, const LinePoint& b) {
  const double lo = std::min(a.alpha, b.alpha), hi = std::max(a.alpha, b.alpha);
  const double d1 = a.slope + b.slope - 3.0 * (a.value - b.value) / (a.alpha - b.alpha);
  const double disc = d1 * d1 - a.slope * b.slope;
  double t = 0.5 * (lo + hi);
  if (disc >= 0.0) {
    const double d2 = std::copysign(std::sqrt(disc), b.alpha - a.alpha);
    const double candidate =
        b.alpha - (b.alpha - a.alpha) * (b.slope + d2 - d1) / (b.slope - a.slope + 2.0 * d2);
    if (std::isfinite(candidate)) t = candidate;
  }
  const double margin = 0.1 * (hi - lo);
  return std::clamp(t, lo + margin, hi - margin);
}

// Strong-Wolfe line search (Nocedal & Wright, algorithms 3.5 and 3.6). Returns false when no
// step with sufficient decrease was found.
bool strong_wolfe(const std::function<double(const VectorXd&, VectorXd*)>& f, const VectorXd& x,
                  const VectorXd& d, const LinePoint& start, double alpha, LinePoint& out) {
  constexpr double c1 = 1e-4, c2 = 0.1;
  auto evaluate = [&](double a) {
    LinePoint p;
    p.alpha = a;
    p.value = f(x + a * d, &p.gradient);
    p.slope = p.gradient.dot(d);
    return p;
  };
  auto sufficient = [&](const LinePoint& p) {
    return std::isfinite(p.value) && p.value <= start.value + c1 * p.alpha * start.slope;
  };
  auto zoom = [&](LinePoint lo, LinePoint hi) {
    for (int j = 0; j < 30; ++j) {
      LinePoint p = evaluate(safeguarded_cubic(lo, hi));
      if (!sufficient(p) || p.value >= lo.value) {
        hi = std::move(p);
      } else {
        if (std::abs(p.slope) <= -c2 * start.slope) {
          out = std::move(p);
          return true;
        }
        if (p.slope * (hi.alpha - lo.alpha) >= 0.0) hi = lo;
        lo = std::move(p);
      }
    }
    if (lo.alpha > 0.0) {  // Wolfe's curvature condition not met, but a decrease was found
      out = std::move(lo);
      return true;
    }
    return false;
  };
  LinePoint previous = start;
  for (int i = 0; i < 20; ++i) {
    LinePoint p = evaluate(alpha);
    if (!sufficient(p) || (i > 0 && p.value >= previous.value)) return zoom(previous, p);
    if (std::abs(p.slope) <= -c2 * start.slope) {
      out = std::move(p);
      return true;
    }
    if (p.slope >= 0.0) return zoom(p, previous);
    previous = std::move(p);
    alpha *= 2.0;
  }
  out = std::move(previous);
  return out.alpha > 0.0;
}

}  // namespace

VectorXd minimise_conjugate_gradient(
    const std::function<double(const VectorXd&, VectorXd*)>& f, VectorXd theta, int max_iterations,
    const std::function<bool(int, const VectorXd&, double)>& on_iterate) {
  LinePoint here;
  here.value = f(theta, &here.gradient);
  if (!std::isfinite(here.value))
    throw NumericalError("minimise_conjugate_gradient: the objective is not finite at the start");
  VectorXd d = -here.gradient;
  double previous_slope = 0.0, previous_alpha = 0.0;
  for (int it = 1; it <= max_iterations; ++it) {
    here.slope = here.gradient.dot(d);
    if (here.slope >= 0.0) {  // not a descent direction: restart along the steepest descent
      d = -here.gradient;
      here.slope = -here.gradient.squaredNorm();
    }
    if (here.gradient.norm() <= 1e-12 * std::max(1.0, std::abs(here.value))) break;
    // First step: unit length; later: the previous step's predicted decrease (N&W 3.60).
    const double alpha = it == 1 ? 1.0 / std::max(1.0, d.norm())
                                 : previous_alpha * previous_slope / here.slope;
    LinePoint next;
    if (!strong_wolfe(f, theta, d, here, alpha, next)) break;
    theta += next.alpha * d;
    const double beta =
        std::max(0.0, next.gradient.dot(next.gradient - here.gradient) / here.gradient.squaredNorm());
    d = -next.gradient + beta * d;
    previous_alpha = next.alpha;
    previous_slope = here.slope;
    here.value = next.value;
    here.gradient = std::move(next.gradient);
    if (!on_iterate(it, theta, here.value)) break;
  }
  return theta;
}

// ------------------------------------------------------------------------------ the model

void MlpModel::fit(const SequenceSet<double>& train) {
  const std::string owner = "MlpModel::fit";
  const int N = params_.input_order, M = params_.output_order;
  // Validation sequences for early stopping: a seeded random choice of whole sequences.
  std::vector<Index> order(static_cast<std::size_t>(train.size()));
  std::iota(order.begin(), order.end(), Index{0});
  RandomStream split_rng(static_cast<std::uint64_t>(params_.seed), {0x3117, 1});
  for (Index i = train.size() - 1; i > 0; --i)
    std::swap(order[i], order[split_rng.below(static_cast<std::uint64_t>(i) + 1)]);
  auto n_val = static_cast<Index>(std::llround(params_.validation_fraction * static_cast<double>(train.size())));
  n_val = std::min(n_val, train.size() - 1);
  std::vector<Index> val_seq(order.begin(), order.begin() + n_val);
  std::vector<Index> fit_seq(order.begin() + n_val, order.end());
  std::sort(val_seq.begin(), val_seq.end());
  std::sort(fit_seq.begin(), fit_seq.end());

  auto design = [&](const std::vector<Index>& seqs, MatrixXd& X, MatrixXd& Y) {
    const auto frames = valid_frames(train, N, M, seqs);
    gather_frames(train, frames.data(), static_cast<Index>(frames.size()), N, M, Y, X);
  };
  MatrixXd X, Y, Xv, Yv;
  design(fit_seq, X, Y);
  if (X.rows() == 0)
    throw InvalidArgument(owner + ": no training frame has a whole history of " +
                          std::to_string(first_valid_time(N, M)) + " frames");
  design(val_seq, Xv, Yv);

  input_dims_ = train.input_dims();
  network_ = MlpNetwork(X.cols(), params_.hidden_units, train.output_dims(), params_.activation);
  VectorXd theta = VectorXd::Zero(network_.parameter_count());
  RandomStream init_rng(static_cast<std::uint64_t>(params_.seed), {0x3117, 2});
  const Index D = X.cols(), H = params_.hidden_units;
  for (Index i = 0; i < D * H; ++i) theta(i) = init_rng.normal() / std::sqrt(static_cast<double>(D));
  for (Index i = 0; i < H * train.output_dims(); ++i)
    theta(D * H + H + i) = init_rng.normal() / std::sqrt(static_cast<double>(H));

  objective_history_.clear();
  validation_history_.clear();
  VectorXd best = theta;
  double best_validation = std::numeric_limits<double>::infinity();
  int since_best = 0;
  const double decay = params_.mlp_weight_decay;
  auto objective = [&](const VectorXd& t, VectorXd* g) { return network_.objective(t, X, Y, decay, g); };
  auto on_iterate = [&](int, const VectorXd& t, double value) {
    objective_history_.push_back(value);
    if (Xv.rows() == 0) return true;
    const double validation = (network_.predict(t, Xv) - Yv).squaredNorm() / static_cast<double>(Yv.size());
    validation_history_.push_back(validation);
    if (validation < best_validation) {
      best_validation = validation;
      best = t;
      since_best = 0;
    } else if (++since_best >= params_.mlp_patience) {
      return false;
    }
    return true;
  };
  theta = minimise_conjugate_gradient(objective, theta, params_.mlp_iterations, on_iterate);
  theta_ = Xv.rows() == 0 ? theta : best;
  if (!theta_.allFinite()) throw NumericalError(owner + ": the weights became non-finite");
}

MatrixXd MlpModel::predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                    const Eigen::Ref<const MatrixXd>& initial_output,
                                    std::uint64_t) const {
  require_fitted(theta_.size() > 0);
  check_predict_arguments(input, initial_output, input_dims_, network_.outputs());
  return autoregressive_rollout(input, initial_output, params_.input_order, params_.output_order,
                                [&](const RowVectorXd& row) -> RowVectorXd {
                                  return network_.predict(theta_, row);
                                });
}

nlohmann::ordered_json MlpModel::to_json() const {
  require_fitted(theta_.size() > 0);
  nlohmann::ordered_json j;
  j["kind"] = kind();
  j["params"] = params_to_json(params_);
  j["input_dims"] = input_dims_;
  j["output_dims"] = network_.outputs();
  j["weights"] = matrix_to_json(theta_, "MlpModel weights");
  return j;
}

MlpModel MlpModel::from_json(const nlohmann::json& j) {
  const std::string owner = "MlpModel::from_json";
  MlpParams params;
  params_from_json(params, required_field(j, "params", owner));
  MlpModel model(params);
  model.input_dims_ = count_field(j, "input_dims", owner);
  const Index no = count_field(j, "output_dims", owner);
  const Index D = history_dims(model.input_dims_, no, params.input_order, params.output_order);
  model.network_ = MlpNetwork(D, params.hidden_units, no, params.activation);
  model.theta_ = matrix_from_json(required_field(j, "weights", owner), owner + " weights",
                                  model.network_.parameter_count(), 1);
  return model;
}

}  // namespace fetrans
