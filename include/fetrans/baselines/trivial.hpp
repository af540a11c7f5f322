#pragma once
/// @file trivial.hpp
/// The trivial baselines every learned model must beat (MODEL.md section 4):
/// - zero velocity: the last given output frame, held;
/// - copy input: the neutral take as the emotional one. Models work on feature sequences, and
///   the two sides have their own PCA and normalisation, so "the same markers" is the affine
///   map o = s A + b through marker space (decode the input side, encode the output side),
///   which the caller computes from the two pipelines (identity when both sides share one).

#include "fetrans/baselines/sequence_model.hpp"

namespace fetrans {

class ZeroVelocityModel : public SequenceModel {
 public:
  std::string kind() const override { return "zero_velocity"; }
  int input_order() const override { return 1; }
  int output_order() const override { return 1; }
  void fit(const SequenceSet<double>& train) override;
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t seed) const override;
  nlohmann::ordered_json to_json() const override;
  static ZeroVelocityModel from_json(const nlohmann::json& j);

 private:
  Index input_dims_ = -1, output_dims_ = -1;
};

class CopyInputModel : public SequenceModel {
 public:
  /// The identity map (input and output features must have the same dimensions).
  CopyInputModel() = default;
  /// @param linear  Ns × No     @param offset  1 × No:   o = s · linear + offset
  CopyInputModel(MatrixXd linear, RowVectorXd offset);

  std::string kind() const override { return "copy_input"; }
  int input_order() const override { return 1; }
  int output_order() const override { return 0; }
  /// Checks the dimensions against the map (learns nothing).
  void fit(const SequenceSet<double>& train) override;
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t seed) const override;
  nlohmann::ordered_json to_json() const override;
  static CopyInputModel from_json(const nlohmann::json& j);

 private:
  MatrixXd linear_;  // empty until fitted when built as the identity
  RowVectorXd offset_;
};

}  // namespace fetrans
