#include "fetrans/transfer/model_factory.hpp"

#include <sstream>

#include "fetrans/baselines/trivial.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {

void ModelChoice::set_shared() {
  ar.input_order = mlp.input_order = iotrbm.input_order;
  // AR and the MLP need some output history; a TRBM-style IOTRBM may have none.
  ar.output_order = mlp.output_order = std::max(1, iotrbm.output_order);
  mlp.hidden_units = iotrbm.hidden_units;
  mlp.seed = training.seed;
  mlp.validation_fraction = training.validation_fraction;
}

const std::vector<std::string>& model_kinds() {
  static const std::vector<std::string> kinds{"iotrbm", "lr", "ar", "mlp", "copy_input", "zero_velocity"};
  return kinds;
}

std::unique_ptr<SequenceModel> make_sequence_model(const std::string& kind, const ModelChoice& params,
                                                   const SplitContext* context) {
  if (kind == "iotrbm") return std::make_unique<IotrbmModel>(params.iotrbm, params.training, params.generation);
  if (kind == "lr") return std::make_unique<LrModel>(params.lr);
  if (kind == "ar") return std::make_unique<ArModel>(params.ar);
  if (kind == "mlp") return std::make_unique<MlpModel>(params.mlp);
  if (kind == "zero_velocity") return std::make_unique<ZeroVelocityModel>();
  if (kind == "copy_input") {
    if (!context) return std::make_unique<CopyInputModel>();
    auto [linear, offset] = copy_input_map(context->input, context->output);
    return std::make_unique<CopyInputModel>(std::move(linear), std::move(offset));
  }
  std::string known;
  for (const auto& k : model_kinds()) known += (known.empty() ? "" : ", ") + k;
  throw InvalidArgument("unknown model '" + kind + "' (known: " + known + ")");
}

std::vector<ModelEntry> model_entries(const std::string& kinds, const ModelChoice& params) {
  std::vector<ModelEntry> entries;
  std::stringstream in(kinds);
  std::string kind;
  while (std::getline(in, kind, ',')) {
    if (kind.empty()) continue;
    make_sequence_model(kind, params);  // refuses an unknown kind before any work starts
    entries.push_back({kind, [kind, params](const SplitContext& context) {
                         return make_sequence_model(kind, params, &context);
                       }});
  }
  if (entries.empty()) throw InvalidArgument("no models listed in '" + kinds + "'");
  return entries;
}

}  // namespace fetrans
