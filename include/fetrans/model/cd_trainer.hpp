#pragma once
/// @file cd_trainer.hpp
/// Training the IOTRBM by contrastive divergence (CD-k), MODEL.md section 2, parallel over the
/// minibatch with OpenMP. For a given seed the trained model does not depend on the number of
/// threads: every random number comes from a RandomStream keyed by (seed, epoch, minibatch,
/// row), each minibatch is split into chunks that depend on the batch size only, and the chunks'
/// gradient sums are added in chunk order.
///
/// Cost of one CD-k step per frame (multiply-adds counted as 2 FLOPs), with Dx = M·No + N·Ns:
///   dynamic biases X Aᵀ                    2·Dx·(No + Nh)
///   positive phase O W                     2·No·Nh
///   each of the k steps (Hs Wᵀ, O⁻ W)      4·No·Nh
///   statistics Δᵀ X and OᵀH⁺ − O⁻ᵀH⁻       2·Dx·(No + Nh) + 4·No·Nh
///   total                                  4·Dx·(No + Nh) + (6 + 4k)·No·Nh
/// Paper shapes (No = Ns = 30, N = 4, M = 6, so Dx = 300), k = 1, Nh = 100: 156,000 + 30,000
/// = 186,000 FLOPs per frame; Nh = 3: 39,600 + 900 = 40,500. The element-wise work (sigmoids,
/// Bernoulli draws, M·No Gaussian history-noise draws per frame, gathering the history rows) is
/// O(Nh + Dx) per frame and weighs most at small Nh.

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "fetrans/baselines/ridge.hpp"
#include "fetrans/core/params.hpp"
#include "fetrans/model/iotrbm.hpp"
#include "fetrans/model/sequences.hpp"

namespace fetrans {

/// The trainer's hyperparameters (the model's own are IotrbmParams).
struct CdParams {
  int cd_steps;
  double learning_rate;
  double learning_rate_autoregressive;
  double weight_decay;
  double momentum;
  int momentum_warmup_epochs;
  int batch_size;
  int epochs;
  double history_noise;
  double init_scale;
  double hidden_bias_init;
  bool ar_init;
  double ar_ridge;
  double validation_fraction;
  int patience;
  int validation_steps;
  int divergence_epochs;
  std::int64_t seed;
  int threads;
  FETRANS_PARAMS(CdParams)
  template <class V>
  void visit(V&& v) {
    v(param("cd_steps", cd_steps, 1).min(1).max(1000)
          .help("Gibbs steps k of CD-k (not the output order M)"));
    v(param("learning_rate", learning_rate, 1e-3).above(0.0)
          .help("step size of W, c, d, D and Q"));
    v(param("learning_rate_autoregressive", learning_rate_autoregressive, 1e-5).above(0.0)
          .help("step size of the autoregressive weights C and P (paper: 1e-6 on unnormalised "
                "data; ~1e-5..1e-4 on z-scored data)"));
    v(param("weight_decay", weight_decay, 0.025).min(0.0)
          .help("L2 decay of the weight matrices W, C, P, D, Q (never the biases)"));
    v(param("momentum", momentum, 0.7).min(0.0).max(0.999).help("momentum after the warm-up"));
    v(param("momentum_warmup_epochs", momentum_warmup_epochs, 5).min(0)
          .help("first epochs trained without momentum"));
    v(param("batch_size", batch_size, 100).min(1).max(1000000).help("frames per minibatch"));
    v(param("epochs", epochs, 100).min(1).max(1000000).help("passes over the training frames"));
    v(param("history_noise", history_noise, 0.1).min(0.0)
          .help("std of the Gaussian noise added to the output history (normalised units)"));
    v(param("init_scale", init_scale, 0.01).min(0.0)
          .help("std of the initial weights (W, C, P, D, Q)"));
    v(param("hidden_bias_init", hidden_bias_init, -0.5).max(0.0)
          .help("initial hidden biases d (slightly negative: sparse hidden activity)"));
    v(param("ar_init", ar_init, true)
          .help("initialise C, P and c from the AR ridge solution on the training frames"));
    v(param("ar_ridge", ar_ridge, 1.0).min(0.0).help("ridge penalty of the AR initialiser"));
    v(param("validation_fraction", validation_fraction, 0.1).min(0.0).max(0.9)
          .help("fraction of the sequences held out for validation and early stopping (0: none)"));
    v(param("patience", patience, 10).min(0)
          .help("stop after this many epochs without a better validation RMS (0: never)"));
    v(param("validation_steps", validation_steps, 10).min(1).max(1000)
          .help("mean-field steps of the one-step validation prediction"));
    v(param("divergence_epochs", divergence_epochs, 5).min(1)
          .help("consecutive epochs of growing reconstruction error (above twice its minimum) "
                "that count as divergence"));
    v(param("seed", seed, std::int64_t{1}).help("seed of every random draw"));
    v(param("threads", threads, 0).min(0).help("OpenMP threads (0: all available)"));
  }
  /// The paper's settings: ε = 1e-6 for C and P, 1e-3 for the rest, λ = 0.025, μ = 0.7.
  static CdParams paper() {
    CdParams p;
    p.learning_rate_autoregressive = 1e-6;
    return p;
  }
};

/// What the progress callback sees after each epoch.
struct TrainingProgress {
  int epoch = 0;                       ///< 1-based, just finished
  int epochs = 0;                      ///< the planned total
  double reconstruction_error = 0.0;   ///< RMS of O − O⁻ over the epoch's frames
  double validation_rms = 0.0;         ///< one-step RMS on the validation frames; NaN if none
  double elapsed_seconds = 0.0;
  double eta_seconds = 0.0;            ///< at the mean epoch time so far
};

/// Called after each epoch; returning false cancels the training.
using ProgressCallback = std::function<bool(const TrainingProgress&)>;

enum class StopReason { Completed, EarlyStopped, Cancelled };

template <class Scalar>
struct TrainingResult {
  Iotrbm<Scalar> model;  ///< the best validation epoch's model, or the last one without validation
  int epochs_run = 0;
  int best_epoch = 0;    ///< 1-based epoch of `model`
  std::vector<double> reconstruction_error;  ///< per epoch
  std::vector<double> validation_rms;        ///< per epoch (empty without validation)
  StopReason stop = StopReason::Completed;
};

/// Everything needed to continue a training run exactly where it stopped, taken after an epoch.
/// A run resumed from a checkpoint (TrainingHooks::resume_from) gives the same model and
/// histories, bit for bit, as the run that was never interrupted: every random draw is keyed by
/// (seed, epoch, minibatch, row), so no generator state needs saving.
template <class Scalar>
struct TrainingCheckpoint {
  int epoch = 0;                   ///< 1-based, the epoch just finished
  Iotrbm<Scalar> model;            ///< the model after `epoch`
  IotrbmGradient<Scalar> velocity; ///< the momentum velocities after `epoch`
  Iotrbm<Scalar> best_model;       ///< the best validation epoch's model (the last without validation)
  int best_epoch = 0;              ///< 1-based epoch of best_model
  std::vector<double> reconstruction_error;  ///< per epoch, `epoch` values
  std::vector<double> validation_rms;        ///< per epoch, `epoch` values (empty without validation)
  int growing_epochs = 0;          ///< divergence counter: epochs in a row of growing error
  /// The weight norms of W, C, P, D, Q (squared Frobenius) before each epoch and after the last:
  /// (epoch + 1) × 5, for naming the parameter that diverged.
  MatrixXd weight_norms;
  double elapsed_seconds = 0.0;    ///< training time so far, summed over resumed runs
  CdParams params;                 ///< the trainer's parameters (a resume must match, but for
                                   ///< epochs and threads)
  Index training_frames = 0;       ///< valid training frames (a resume must see the same data)
  Index validation_frames = 0;     ///< valid validation frames

  int epochs_since_best() const { return epoch - best_epoch; }

  /// As JSON ("format": "fetrans-training-checkpoint"), matrices in core/json.hpp's form, so
  /// every number reads back exactly.
  nlohmann::ordered_json to_json() const;
  /// Reads what to_json() wrote; wrong keys, types or shapes throw InvalidArgument / ShapeError
  /// naming the entry.
  static TrainingCheckpoint from_json(const nlohmann::json& j);
};

/// Optional hooks of CdTrainer::train: progress, periodic checkpoints, resuming, cancellation.
template <class Scalar>
struct TrainingHooks {
  ProgressCallback progress;   ///< after each epoch; returning false cancels
  int checkpoint_every = 0;    ///< hand `checkpoint` a checkpoint after every this many epochs
                               ///< (epoch % checkpoint_every == 0); 0: never
  std::function<void(const TrainingCheckpoint<Scalar>&)> checkpoint;  ///< the checkpoint sink
  const TrainingCheckpoint<Scalar>* resume_from = nullptr;  ///< continue after this checkpoint
  /// Checked after every minibatch: once true, training stops after the current minibatch with
  /// StopReason::Cancelled and returns the best model of the finished epochs (the model of the
  /// interrupted epoch is dropped; the last checkpoint stays what the sink last got). Cancelled
  /// before the first epoch ends, it returns the initial model with best_epoch 0.
  const std::atomic<bool>* cancel = nullptr;
};

template <class Scalar>
class CdTrainer {
 public:
  /// Validates both parameter sets.
  CdTrainer(const IotrbmParams& model_params, const CdParams& params);

  /// Trains a model of data's dimensions on its valid frames (sequences.hpp), holding out
  /// whole sequences for validation. Throws InvalidArgument when there is nothing to train on,
  /// NumericalError (with the epoch and the parameter) when training diverges: a parameter
  /// turns non-finite, or the reconstruction error grows for divergence_epochs epochs in a row
  /// to more than twice its minimum. Nothing non-finite is ever returned.
  TrainingResult<Scalar> train(const SequenceSet<Scalar>& data,
                               const ProgressCallback& progress = {}) const;
  /// The same with hooks. Resuming checks that the checkpoint matches this trainer (model shape,
  /// every CdParams but epochs and threads, the numbers of training and validation frames) and
  /// throws InvalidArgument naming the first mismatch. A checkpoint taken at or after the run's
  /// end (epochs reached, or patience exhausted) returns its best model at once.
  TrainingResult<Scalar> train(const SequenceSet<Scalar>& data,
                               const TrainingHooks<Scalar>& hooks) const;

  const IotrbmParams& model_params() const { return model_params_; }
  const CdParams& params() const { return params_; }

 private:
  IotrbmParams model_params_;
  CdParams params_;
};

/// The AR ridge regression o_t ≈ B [x_o | x_s] + b on the given frames (the history layout of
/// sequences.hpp): the AR baseline and the initialiser of C, P and c.
template <class Scalar>
RidgeFit fit_autoregressive(const SequenceSet<Scalar>& data, const std::vector<FrameIndex>& frames,
                            int input_order, int output_order, double lambda);

/// Sets C, P (from the coefficients, transposed) and c (from the intercept) of `model`.
template <class Scalar>
void set_autoregressive(Iotrbm<Scalar>& model, const RidgeFit& fit);

}  // namespace fetrans

#include "fetrans/model/cd_checkpoint_impl.hpp"
#include "fetrans/model/cd_trainer_impl.hpp"
