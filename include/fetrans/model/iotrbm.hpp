#pragma once
/// @file iotrbm.hpp
/// The Input-Output Temporal Restricted Boltzmann Machine (the paper's section IV-B, after
/// Zeiler et al. 2011) with unit-variance Gaussian outputs and binary hidden units. The
/// TRBM/CRBM of the paper's section IV-A is the same class with no input (input_dims = 0: P and
/// Q are then empty). MODEL.md section 1 is the intended math.
///
/// Every batch function takes one row per target frame: `O` (#frames × No, the outputs o_t) and
/// `X` (#frames × (M·No + N·Ns), the history rows [o_{t-1} … o_{t-M} | s_t … s_{t-N+1}] of
/// sequences.hpp).

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "fetrans/core/params.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/model/sequences.hpp"

namespace fetrans {

/// The model's own hyperparameters (the trainer's are CdParams).
struct IotrbmParams {
  int hidden_units;
  int input_order;
  int output_order;
  FETRANS_PARAMS(IotrbmParams)
  template <class V>
  void visit(V&& v) {
    // Provisional default, between the paper's best (3) and the reference CRBMs (50-600); the
    // corpus sweep of the evaluation issue decides the final value.
    v(param("hidden_units", hidden_units, 10).min(1).max(100000).help("hidden units Nh"));
    v(param("input_order", input_order, 4).min(1).max(1000)
          .help("input window N: s_t … s_{t-N+1} (the current input frame included)"));
    v(param("output_order", output_order, 6).min(0).max(1000)
          .help("output history M: o_{t-1} … o_{t-M}"));
  }
  /// The paper's settings: 3 hidden units, N = 4, M = 6.
  static IotrbmParams paper() {
    IotrbmParams p;
    p.hidden_units = 3;
    return p;
  }
};

/// A gradient (or a velocity) with the model's storage layout: W, A = [C P; D Q], b = [c; d].
template <class Scalar>
struct IotrbmGradient {
  Matrix<Scalar> W;  ///< No × Nh
  Matrix<Scalar> A;  ///< (No + Nh) × (M·No + N·Ns)
  Vector<Scalar> b;  ///< No + Nh
  /// Zero gradient of the given shapes.
  static IotrbmGradient zeros(Index output_dims, Index hidden_units, Index history_dims);
};

template <class Scalar>
class Iotrbm {
 public:
  using MatrixS = Matrix<Scalar>;
  using VectorS = Vector<Scalar>;

  /// The largest hidden layer whose 2^Nh states log_likelihood() and sample_exact() enumerate.
  static constexpr int kMaxExactHidden = 16;

  Iotrbm() : Iotrbm(IotrbmParams(), 0, 1) {}
  /// A model with every weight and bias zero. Validates the parameters.
  /// @param input_dims   Ns (0: the input-free TRBM)
  /// @param output_dims  No (≥ 1)
  Iotrbm(const IotrbmParams& params, Index input_dims, Index output_dims);

  const IotrbmParams& params() const { return params_; }
  Index input_dims() const { return ns_; }
  Index output_dims() const { return no_; }
  Index hidden_units() const { return params_.hidden_units; }
  int input_order() const { return params_.input_order; }
  int output_order() const { return params_.output_order; }
  /// Columns of a history row: M·No + N·Ns.
  Index history_dims() const { return A_.cols(); }

  /// W: No × Nh, the undirected output-hidden weights.
  MatrixS& W() { return W_; }
  const MatrixS& W() const { return W_; }
  /// c: No, the static output biases; d: Nh, the static hidden biases.
  auto c() { return b_.head(no_); }
  auto c() const { return b_.head(no_); }
  auto d() { return b_.tail(hidden_units()); }
  auto d() const { return b_.tail(hidden_units()); }
  /// C: No × M·No (output history → outputs), P: No × N·Ns (input window → outputs).
  auto C() { return A_.topLeftCorner(no_, output_cols()); }
  auto C() const { return A_.topLeftCorner(no_, output_cols()); }
  auto P() { return A_.topRightCorner(no_, input_cols()); }
  auto P() const { return A_.topRightCorner(no_, input_cols()); }
  /// D: Nh × M·No (output history → hidden), Q: Nh × N·Ns (input window → hidden).
  auto D() { return A_.bottomLeftCorner(hidden_units(), output_cols()); }
  auto D() const { return A_.bottomLeftCorner(hidden_units(), output_cols()); }
  auto Q() { return A_.bottomRightCorner(hidden_units(), input_cols()); }
  auto Q() const { return A_.bottomRightCorner(hidden_units(), input_cols()); }
  /// The storage behind C, P, D, Q: A = [C P; D Q], (No + Nh) × (M·No + N·Ns).
  MatrixS& directed() { return A_; }
  const MatrixS& directed() const { return A_; }
  /// The storage behind c, d: b = [c; d], No + Nh.
  VectorS& biases() { return b_; }
  const VectorS& biases() const { return b_; }

  /// Dynamic biases [ĉ | d̂] = [c + C x_o + P x_s | d + D x_o + Q x_s] (eqs. 8, 9), in one GEMM.
  /// @param X  #frames × history_dims()   @return #frames × (No + Nh)
  template <class DX>
  MatrixS dynamic_biases(const Eigen::MatrixBase<DX>& X) const;

  /// p(h_j = 1 | o) = sigmoid(d̂_j + Σ_i W_ij o_i) (eq. 12).
  /// @param O  #frames × No   @param dhat  #frames × Nh   @return #frames × Nh
  template <class DO, class DD>
  MatrixS hidden_probabilities(const Eigen::MatrixBase<DO>& O,
                               const Eigen::MatrixBase<DD>& dhat) const;

  /// The mean of p(o | h) = Normal(ĉ + W h, I) (eq. 13).
  /// @param H  #frames × Nh (states or probabilities)   @param chat  #frames × No
  /// @return #frames × No
  template <class DH, class DC>
  MatrixS output_means(const Eigen::MatrixBase<DH>& H, const Eigen::MatrixBase<DC>& chat) const;

  /// Free energy F(o) = ½‖o − ĉ‖² − Σ_j softplus(d̂_j + (Wᵀo)_j), per frame.
  /// @param O  #frames × No   @param X  #frames × history_dims()   @return #frames
  template <class DO, class DX>
  VectorS free_energy(const Eigen::MatrixBase<DO>& O, const Eigen::MatrixBase<DX>& X) const;

  /// ∂F/∂θ summed over the frames, for every parameter θ (the CD statistics are its difference
  /// between the model's and the data's frames).
  template <class DO, class DX>
  IotrbmGradient<Scalar> free_energy_gradient(const Eigen::MatrixBase<DO>& O,
                                              const Eigen::MatrixBase<DX>& X) const;

  /// The exact conditional log-density log p(o_t | history) (eq. 10), per frame, in double
  /// precision: p is a mixture of 2^Nh unit-variance Gaussians with means ĉ + W h and weights
  /// ∝ exp(d̂ᵀh + ĉᵀW h + ½‖W h‖²), summed by log-sum-exp. Needs Nh ≤ kMaxExactHidden.
  /// @param O  #frames × No   @param X  #frames × history_dims()   @return #frames
  template <class DO, class DX>
  VectorXd log_likelihood(const Eigen::MatrixBase<DO>& O, const Eigen::MatrixBase<DX>& X) const;

  /// Draws o_t ~ p(o_t | history) exactly (Nh ≤ kMaxExactHidden): h from its marginal, then
  /// o ~ Normal(ĉ + W h, I). Row i draws from streams[i].
  /// @param X  #frames × history_dims()   @return #frames × No
  template <class DX>
  MatrixS sample_exact(const Eigen::MatrixBase<DX>& X, std::vector<RandomStream>& streams) const;

  /// The name of the first parameter ("W", "c", "d", "C", "P", "D", "Q") holding a non-finite
  /// value, or nullptr when all are finite.
  const char* first_non_finite() const;

  /// The parameters and weights as JSON, matrices in core/json.hpp's form (doubles that read
  /// back exactly, so save → load → save gives the same bytes). P and Q are left out when there
  /// is no input. Throws NumericalError if a weight is not finite.
  nlohmann::ordered_json to_json() const;
  /// Reads what to_json() wrote; wrong keys, types or shapes throw InvalidArgument / ShapeError
  /// naming the entry and what was expected.
  static Iotrbm from_json(const nlohmann::json& j);

 private:
  Index output_cols() const { return output_order() * no_; }
  Index input_cols() const { return input_order() * ns_; }
  template <class DO, class DX>
  void check_frames(const char* where, const Eigen::MatrixBase<DO>& O,
                    const Eigen::MatrixBase<DX>& X) const;
  template <class DX>
  void check_history(const char* where, const Eigen::MatrixBase<DX>& X) const;
  void check_exact(const char* where) const;

  IotrbmParams params_;
  Index ns_ = 0;
  Index no_ = 1;
  MatrixS W_;
  MatrixS A_;
  VectorS b_;
};

}  // namespace fetrans

#include "fetrans/model/iotrbm_impl.hpp"
