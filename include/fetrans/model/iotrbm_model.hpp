#pragma once
/// @file iotrbm_model.hpp
/// The IOTRBM behind the SequenceModel contract: CdTrainer to fit, Generator to predict, so the
/// evaluator, the CLI and Python treat it like every baseline. Double precision.

#include "fetrans/baselines/sequence_model.hpp"
#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/model/generator.hpp"

namespace fetrans {

/// "completed", "early_stopped" or "cancelled": how a training run ended, as files spell it.
const char* stop_reason_name(StopReason stop);

class IotrbmModel : public SequenceModel {
 public:
  IotrbmModel(IotrbmParams model_params = IotrbmParams(), CdParams training = CdParams(),
              GeneratorParams generation = GeneratorParams());

  std::string kind() const override { return "iotrbm"; }
  int input_order() const override { return model_params_.input_order; }
  int output_order() const override { return model_params_.output_order; }
  bool stochastic() const override { return !generation_.deterministic; }

  /// Trains by CD-k with the hooks set (progress, checkpoints, resume, cancellation).
  void fit(const SequenceSet<double>& train) override;
  /// Online generation (MODEL.md section 3) with generation.seed replaced by `seed`. When more
  /// than max(M, N − 1) initial frames are given, generation starts after all of them.
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t seed) const override;
  nlohmann::ordered_json to_json() const override;
  static IotrbmModel from_json(const nlohmann::json& j);

  void set_progress(ProgressCallback progress) { hooks_.progress = std::move(progress); }
  /// Checkpoints, resuming and cancellation for the next fit (cd_trainer.hpp); replaces the
  /// progress callback too. The resume_from and cancel pointees must outlive fit().
  void set_training_hooks(TrainingHooks<double> hooks) { hooks_ = std::move(hooks); }
  const IotrbmParams& model_params() const { return model_params_; }
  const CdParams& training_params() const { return training_; }
  const GeneratorParams& generation_params() const { return generation_; }
  /// The trained network (throws unless fitted).
  const Iotrbm<double>& network() const;
  /// Epochs run, best epoch and the per-epoch errors of the last fit.
  const TrainingResult<double>* training_result() const { return result_ ? &*result_ : nullptr; }

 private:
  IotrbmParams model_params_;
  CdParams training_;
  GeneratorParams generation_;
  TrainingHooks<double> hooks_;
  std::optional<TrainingResult<double>> result_;
};

}  // namespace fetrans
