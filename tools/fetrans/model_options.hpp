#pragma once
// The parameter flags of commands that prepare pairs and fit models (train, evaluate): every
// model kind's parameters, the pipeline's and the alignment's, from their visit() declarations.

#include "fetrans/transfer/model_factory.hpp"
#include "fetrans/transfer/prepare.hpp"
#include "param_flags.hpp"

namespace fetrans::cli {

struct ModelOptions {
  ModelChoice models;
  PipelineParams pipeline;
  AlignParams align;
  ParamFlags flags;

  /// Adds the flags (grouped by what they tune) and --config.
  void add_to(CLI::App* cmd);
  /// After parsing: the config file, then the flags; shared names made to agree.
  void apply();
  /// Every parameter's effective value, for the model file's metadata and --json.
  nlohmann::ordered_json effective() const { return flags.effective(); }
};

}  // namespace fetrans::cli
