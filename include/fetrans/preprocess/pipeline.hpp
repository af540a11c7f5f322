#pragma once
/// @file pipeline.hpp
/// The preprocessing of one side (the neutral input or the emotional output) as one ordered,
/// serialisable chain: gap fill → stabilise → PCA → normalise. `train` fits it; `transfer`
/// replays it on a new take and inverts it on the generated output.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/preprocess/gaps.hpp"
#include "fetrans/preprocess/normalise.hpp"
#include "fetrans/preprocess/pca.hpp"
#include "fetrans/preprocess/stabilise.hpp"

namespace fetrans {

/// The parameters of every stage, in chain order.
struct PipelineParams {
  GapParams gaps;
  StabiliseParams stabilise;
  PcaParams pca;
  NormaliseParams normalise;
};

/// A take after gap filling and stabilisation, with what is needed to undo the stabilisation.
struct PreparedTake {
  MotionClip stabilised;  ///< markers in head coordinates, in the pipeline's marker order
  HeadPose pose;
  GapReport gaps;
  std::vector<FrameRange> interpolated_poses;
};

class Pipeline {
 public:
  /// The version of the JSON layout written by to_json().
  static constexpr int kFormatVersion = 1;

  Pipeline() = default;
  explicit Pipeline(MarkerRoles roles, PipelineParams params = PipelineParams());

  /// Fits every stage: the stabiliser's reference on `reference` (a neutral take; its marker
  /// set becomes the pipeline's), then PCA and the normaliser on all `takes`, prepared and
  /// stacked frame by frame.
  void fit(const std::vector<MotionClip>& takes, const MotionClip& reference);

  /// The stages one at a time, for training, where the emotional takes are aligned to the
  /// neutral ones between stabilisation and PCA: fit_stabiliser, prepare each take, align, then
  /// fit_features on the stabilised (aligned) takes.
  void fit_stabiliser(const MotionClip& reference);
  /// Gap fill and stabilise. Throws InvalidArgument naming the take when its marker set differs
  /// from the pipeline's (a take with the same markers in another order is reordered), or when
  /// a gap is left after filling in a marker that is not stable (naming the marker and the
  /// frames). A stable marker still missing is put at its reference position once stabilised.
  PreparedTake prepare(const MotionClip& take) const;
  void fit_features(const std::vector<MotionClip>& stabilised);

  /// PCA coefficients, normalised: #frames × n_components. `stabilised` from prepare().
  MatrixXd encode(const MotionClip& stabilised) const;
  /// Stabilised markers from features: #frames × (#markers · dims).
  MatrixXd decode(const Eigen::Ref<const MatrixXd>& features) const;

  /// prepare + encode.
  MatrixXd transform(const MotionClip& take) const;
  /// decode, as a clip at `fps`; with a head pose (from prepare() of the input take), the head
  /// motion is put back.
  MotionClip inverse_transform(const Eigen::Ref<const MatrixXd>& features, double fps,
                               const HeadPose* pose = nullptr) const;

  bool fitted() const { return pca_.fitted() && normaliser_.fitted(); }
  const PipelineParams& params() const { return params_; }
  const std::vector<std::string>& marker_names() const { return marker_names_; }
  int dims() const { return dims_; }
  const Stabiliser& stabiliser() const { return stabiliser_; }
  const Pca& pca() const { return pca_; }
  const Normaliser& normaliser() const { return normaliser_; }

  /// {"format": "fetrans-pipeline", "version": 1, "markers": [...], "dims": d,
  ///  "stages": [gap_fill, stabilise, pca, normalise]}, each stage with its params and state.
  /// A to_json → from_json → to_json round trip gives the same document (and bytes).
  nlohmann::ordered_json to_json() const;
  static Pipeline from_json(const nlohmann::json& j);

 private:
  void check_stage(const char* who, bool ready, const char* what) const;
  void find_stable();  // stable_ from the stabiliser's roles and the marker set

  PipelineParams params_;
  std::vector<std::string> marker_names_;
  std::vector<Index> stable_;  ///< column-block indices of the stable markers
  int dims_ = 3;
  Stabiliser stabiliser_;
  Pca pca_;
  Normaliser normaliser_;
};

}  // namespace fetrans
