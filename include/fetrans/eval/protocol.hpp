#pragma once
/// @file protocol.hpp
/// The paper's evaluation protocol (MODEL.md section 5, Tables I and II). For each random split
/// by sequence: the feature stages of both sides (PCA, normalisation) are fitted on the
/// training pairs only; every model is fitted on the training features; each test sequence is
/// generated online from its input and its first `given_frames` true output frames; the
/// prediction is decoded to markers and compared with the true stabilised, aligned markers
/// from frame `given_frames` on (the paper: from the 7th frame). Robustness (Table II): white
/// Gaussian noise of σ (normalised feature units) on the input, on the given output frames, or
/// both, at test time only; every model sees the same noisy data.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fetrans/baselines/sequence_model.hpp"
#include "fetrans/core/params.hpp"
#include "fetrans/eval/splits.hpp"
#include "fetrans/preprocess/pipeline.hpp"
#include "fetrans/transfer/aligned_pair.hpp"

namespace fetrans {

struct EvalParams {
  int given_frames;
  int repeats;
  std::string noise_levels;
  std::string noise_targets;
  std::int64_t seed;
  int threads;
  FETRANS_PARAMS(EvalParams)
  template <class V>
  void visit(V&& v) {
    v(param("given_frames", given_frames, 6).min(1).max(1000)
          .help("true output frames each model starts from; the error is measured after them"));
    v(param("repeats", repeats, 3).min(1).max(1000)
          .help("test runs of each stochastic model, each with its own seed (mean and std over them)"));
    v(param("noise_levels", noise_levels, "0.01,0.1,1")
          .help("comma-separated noise sigmas of the robustness table (empty: no table)"));
    v(param("noise_targets", noise_targets, "input,history,both")
          .help("where the noise goes: any of input, history, both (comma-separated)"));
    v(param("seed", seed, std::int64_t{1}).min(0).help("seed of the test noise and the stochastic runs"));
    v(param("threads", threads, 0).min(0).help("threads over test sequences (0: all available)"));
  }
};

enum class NoiseTarget { None, Input, History, Both };

/// One test condition: clean (Table I) or noise of sigma on a target (Table II).
struct NoiseCondition {
  NoiseTarget target = NoiseTarget::None;
  double sigma = 0.0;
  /// "clean", "input σ=0.1", "history σ=1", "both σ=0.01".
  std::string label() const;
};

/// The clean condition followed by every (target, σ) pair of `params`. Throws InvalidArgument
/// naming the parameter and the item that cannot be read.
std::vector<NoiseCondition> noise_conditions(const EvalParams& params);

/// What a model factory may use: the two sides' pipelines, fitted on this split's training pairs.
struct SplitContext {
  const Pipeline& input;
  const Pipeline& output;
};

/// A model to evaluate: its row name in the tables and how to make an unfitted instance.
struct ModelEntry {
  std::string name;
  std::function<std::unique_ptr<SequenceModel>(const SplitContext&)> make;
};

/// RMS marker error (mm) of one model on one split under one condition, over the runs.
struct EvalCell {
  double mean = 0.0;
  double std = 0.0;  ///< over runs (0 for deterministic models)
  int runs = 0;
};

struct EvalResult {
  std::vector<std::string> models;
  std::vector<NoiseCondition> conditions;  ///< conditions[0] is the clean one (Table I)
  std::vector<Split> splits;
  /// rms[condition][model][split]
  std::vector<std::vector<std::vector<EvalCell>>> rms;
  /// Seconds spent fitting each model, summed over splits.
  std::vector<double> fit_seconds;
  /// Mean and sample std over splits of rms[condition][model][·].mean.
  EvalCell over_splits(std::size_t condition, std::size_t model) const;
};

/// Progress messages ("split 2/6: fitting iotrbm"), for a log or a progress bar.
using EvalProgress = std::function<void(const std::string& message)>;

/// Runs the protocol on aligned, stabilised pairs. `input_side` and `output_side` give each
/// side's marker set and feature parameters (their feature stages are refitted on every split).
EvalResult evaluate(const std::vector<AlignedPair>& pairs, const Pipeline& input_side,
                    const Pipeline& output_side, const std::vector<ModelEntry>& models,
                    const SplitParams& split_params, const EvalParams& params,
                    const EvalProgress& progress = {});

/// The affine map o = s · linear + offset from input features to output features that keeps
/// the markers: decode through the input side, encode through the output side (the copy-input
/// baseline).
std::pair<MatrixXd, RowVectorXd> copy_input_map(const Pipeline& input_side, const Pipeline& output_side);

}  // namespace fetrans
