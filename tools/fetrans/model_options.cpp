#include "model_options.hpp"

namespace fetrans::cli {

void ModelOptions::add_to(CLI::App* cmd) {
  flags.add(cmd, models.iotrbm, "IOTRBM");
  flags.add(cmd, models.training, "IOTRBM training (CD-k)");
  flags.add(cmd, models.generation, "IOTRBM generation");
  flags.add(cmd, models.lr, "Linear baselines (LR, AR)");
  flags.add(cmd, models.ar, "Linear baselines (LR, AR)");
  flags.add(cmd, models.mlp, "MLP baseline");
  flags.add(cmd, pipeline.gaps, "Gap filling");
  flags.add(cmd, pipeline.stabilise, "Stabilisation");
  flags.add(cmd, pipeline.pca, "PCA");
  flags.add(cmd, pipeline.normalise, "Normalisation");
  flags.add(cmd, align, "Time alignment");
  flags.add_config_option(cmd);
}

void ModelOptions::apply() {
  flags.apply();
  models.set_shared();
}

}  // namespace fetrans::cli
