#include "fetrans/model/iotrbm_model.hpp"

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"

namespace fetrans {

const char* stop_reason_name(StopReason stop) {
  switch (stop) {
    case StopReason::Completed: return "completed";
    case StopReason::EarlyStopped: return "early_stopped";
    case StopReason::Cancelled: return "cancelled";
  }
  return "completed";
}

IotrbmModel::IotrbmModel(IotrbmParams model_params, CdParams training, GeneratorParams generation)
    : model_params_(model_params), training_(training), generation_(generation) {
  validate(model_params_);
  validate(training_);
  validate(generation_);
}

void IotrbmModel::fit(const SequenceSet<double>& train) {
  result_ = CdTrainer<double>(model_params_, training_).train(train, hooks_);
}

const Iotrbm<double>& IotrbmModel::network() const {
  require_fitted(result_.has_value());
  return result_->model;
}

MatrixXd IotrbmModel::predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                       const Eigen::Ref<const MatrixXd>& initial_output,
                                       std::uint64_t seed) const {
  const Iotrbm<double>& net = network();
  check_predict_arguments(input, initial_output, net.input_dims(), net.output_dims());
  GeneratorParams params = generation_;
  params.seed = static_cast<std::int64_t>(seed);
  const Generator<double> generator(net, params);
  // Start after all the given frames: the generator's history is their last seed_frames() rows.
  const Index k = initial_output.rows(), sf = generator.seed_frames(), skip = k - sf;
  const MatrixXd tail_input = input.bottomRows(input.rows() - skip);
  const MatrixXd history = initial_output.bottomRows(sf);
  const MatrixXd generated = generator.generate({tail_input}, {history}).front();
  MatrixXd output(input.rows(), net.output_dims());
  output.topRows(k) = initial_output;
  output.bottomRows(input.rows() - k) = generated.bottomRows(input.rows() - k);
  return output;
}

nlohmann::ordered_json IotrbmModel::to_json() const {
  const Iotrbm<double>& net = network();
  nlohmann::ordered_json j;
  j["kind"] = kind();
  j["params"] = {{"model", params_to_json(model_params_)},
                 {"training", params_to_json(training_)},
                 {"generation", params_to_json(generation_)}};
  j["network"] = net.to_json();
  j["training"] = {{"epochs_run", result_->epochs_run},
                   {"best_epoch", result_->best_epoch},
                   {"stop", stop_reason_name(result_->stop)},
                   {"reconstruction_error", result_->reconstruction_error},
                   {"validation_rms", result_->validation_rms}};
  return j;
}

IotrbmModel IotrbmModel::from_json(const nlohmann::json& j) {
  const std::string owner = "IotrbmModel::from_json";
  const auto& params = required_field(j, "params", owner);
  IotrbmParams model_params;
  CdParams training;
  GeneratorParams generation;
  params_from_json(model_params, required_field(params, "model", owner));
  params_from_json(training, required_field(params, "training", owner));
  params_from_json(generation, required_field(params, "generation", owner));
  IotrbmModel model(model_params, training, generation);
  TrainingResult<double> result;
  result.model = Iotrbm<double>::from_json(required_field(j, "network", owner));
  if (result.model.input_order() != model_params.input_order ||
      result.model.output_order() != model_params.output_order ||
      result.model.hidden_units() != model_params.hidden_units)
    throw InvalidArgument(owner + ": the network's shape does not match params.model");
  const auto& training_json = required_field(j, "training", owner);
  result.epochs_run = required_field(training_json, "epochs_run", owner).get<int>();
  result.best_epoch = required_field(training_json, "best_epoch", owner).get<int>();
  const auto stop = required_field(training_json, "stop", owner).get<std::string>();
  result.stop = stop == "early_stopped" ? StopReason::EarlyStopped
              : stop == "cancelled"     ? StopReason::Cancelled
                                        : StopReason::Completed;
  result.reconstruction_error =
      required_field(training_json, "reconstruction_error", owner).get<std::vector<double>>();
  result.validation_rms = required_field(training_json, "validation_rms", owner).get<std::vector<double>>();
  model.result_ = std::move(result);
  return model;
}

}  // namespace fetrans
