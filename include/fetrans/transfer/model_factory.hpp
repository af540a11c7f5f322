#pragma once
/// @file model_factory.hpp
/// Every model kind by name, with all their parameters in one place, for the front-ends (CLI,
/// Python) and the evaluator.

#include <memory>
#include <string>
#include <vector>

#include "fetrans/baselines/linear.hpp"
#include "fetrans/baselines/mlp.hpp"
#include "fetrans/eval/protocol.hpp"
#include "fetrans/model/iotrbm_model.hpp"

namespace fetrans {

/// The parameters of every kind. Names shared between structs (input_order, output_order,
/// hidden_units, seed, threads, validation_fraction) mean the same thing; set_shared() makes
/// them agree.
struct ModelChoice {
  IotrbmParams iotrbm;
  CdParams training;
  GeneratorParams generation;
  LrParams lr;
  ArParams ar;
  MlpParams mlp;

  /// Copies the IOTRBM's input_order, output_order and hidden_units, and the training seed and
  /// validation_fraction, to the baselines that have the same parameters (the paper's protocol
  /// gives every model the same history and the MLP as many hidden units as the IOTRBM).
  void set_shared();
};

/// "iotrbm", "lr", "ar", "mlp", "copy_input", "zero_velocity".
const std::vector<std::string>& model_kinds();

/// An unfitted model of `kind`. copy_input needs the two sides' fitted pipelines (`context`);
/// the others ignore it. InvalidArgument for an unknown kind, naming the known ones.
std::unique_ptr<SequenceModel> make_sequence_model(const std::string& kind, const ModelChoice& params,
                                                   const SplitContext* context = nullptr);

/// Evaluator entries for the listed kinds (comma-separated, e.g. "lr,ar,mlp,iotrbm").
std::vector<ModelEntry> model_entries(const std::string& kinds, const ModelChoice& params);

}  // namespace fetrans
