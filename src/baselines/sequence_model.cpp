#include "fetrans/baselines/sequence_model.hpp"

#include "fetrans/baselines/linear.hpp"
#include "fetrans/baselines/mlp.hpp"
#include "fetrans/baselines/trivial.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"
#include "fetrans/model/iotrbm_model.hpp"

namespace fetrans {

void SequenceModel::check_predict_arguments(const Eigen::Ref<const MatrixXd>& input,
                                            const Eigen::Ref<const MatrixXd>& initial_output,
                                            Index fitted_input_dims,
                                            Index fitted_output_dims) const {
  const std::string who = kind() + "::predict_sequence: ";
  if (input.cols() != fitted_input_dims)
    throw ShapeError(who + "the input has " + std::to_string(input.cols()) +
                     " dimensions, the model was fitted on " + std::to_string(fitted_input_dims));
  if (initial_output.cols() != fitted_output_dims)
    throw ShapeError(who + "the initial output has " + std::to_string(initial_output.cols()) +
                     " dimensions, the model was fitted on " + std::to_string(fitted_output_dims));
  const Index needed = first_valid_time(input_order(), output_order());
  if (initial_output.rows() < needed)
    throw InvalidArgument(who + "needs the first " + std::to_string(needed) +
                          " output frames, got " + std::to_string(initial_output.rows()));
  if (initial_output.rows() > input.rows())
    throw ShapeError(who + std::to_string(initial_output.rows()) +
                     " initial output frames for an input of " + std::to_string(input.rows()) +
                     " frames");
  if (!input.allFinite() || !initial_output.allFinite())
    throw InvalidArgument(who + "the input or the initial output contains non-finite values");
}

void SequenceModel::require_fitted(bool fitted) const {
  if (!fitted) throw InvalidArgument(kind() + ": the model is not fitted");
}

std::unique_ptr<SequenceModel> sequence_model_from_json(const nlohmann::json& j) {
  const auto& kind = required_field(j, "kind", "model");
  if (!kind.is_string()) throw InvalidArgument("model: 'kind' must be a string");
  const auto name = kind.get<std::string>();
  if (name == "iotrbm") return std::make_unique<IotrbmModel>(IotrbmModel::from_json(j));
  if (name == "lr") return std::make_unique<LrModel>(LrModel::from_json(j));
  if (name == "ar") return std::make_unique<ArModel>(ArModel::from_json(j));
  if (name == "mlp") return std::make_unique<MlpModel>(MlpModel::from_json(j));
  if (name == "copy_input") return std::make_unique<CopyInputModel>(CopyInputModel::from_json(j));
  if (name == "zero_velocity")
    return std::make_unique<ZeroVelocityModel>(ZeroVelocityModel::from_json(j));
  throw InvalidArgument("model: unknown kind '" + name + "'");
}

}  // namespace fetrans
