#pragma once
/// @file cd_checkpoint_impl.hpp
/// TrainingCheckpoint's JSON form (declared in cd_trainer.hpp).

#include <algorithm>
#include <iterator>
#include <string>
#include <type_traits>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"

namespace fetrans {

namespace detail {

template <class Scalar>
constexpr const char* scalar_name() {
  return std::is_same_v<Scalar, float> ? "float" : "double";
}

}  // namespace detail

template <class Scalar>
nlohmann::ordered_json TrainingCheckpoint<Scalar>::to_json() const {
  const std::string owner = "TrainingCheckpoint::to_json: ";
  auto put = [&owner](const auto& m, const char* name) {
    return matrix_to_json(m.template cast<double>(), owner + name);
  };
  nlohmann::ordered_json j;
  j["format"] = "fetrans-training-checkpoint";
  j["version"] = 1;
  j["scalar"] = detail::scalar_name<Scalar>();
  j["training"] = params_to_json(params);
  j["epoch"] = epoch;
  j["best_epoch"] = best_epoch;
  j["growing_epochs"] = growing_epochs;
  j["training_frames"] = training_frames;
  j["validation_frames"] = validation_frames;
  j["elapsed_seconds"] = elapsed_seconds;
  j["reconstruction_error"] = reconstruction_error;
  j["validation_rms"] = validation_rms;
  j["weight_norms"] = matrix_to_json(weight_norms, owner + "weight_norms");
  j["model"] = model.to_json();
  j["best_model"] = best_model.to_json();
  j["velocity"] = {{"W", put(velocity.W, "velocity W")},
                   {"A", put(velocity.A, "velocity A")},
                   {"b", put(velocity.b, "velocity b")}};
  return j;
}

template <class Scalar>
TrainingCheckpoint<Scalar> TrainingCheckpoint<Scalar>::from_json(const nlohmann::json& j) {
  const std::string owner = "TrainingCheckpoint::from_json";
  if (!j.is_object())
    throw InvalidArgument(owner + ": expected a JSON object, got " + std::string(j.type_name()));
  static const char* const known[] = {
      "format", "version", "scalar", "training", "epoch", "best_epoch", "growing_epochs",
      "training_frames", "validation_frames", "elapsed_seconds", "reconstruction_error",
      "validation_rms", "weight_norms", "model", "best_model", "velocity"};
  for (const auto& item : j.items())
    if (std::none_of(std::begin(known), std::end(known),
                     [&](const char* k) { return item.key() == k; }))
      throw InvalidArgument(owner + ": unknown field '" + item.key() + "'");
  const auto& format = required_field(j, "format", owner);
  if (format != "fetrans-training-checkpoint")
    throw InvalidArgument(owner + ": 'format' must be \"fetrans-training-checkpoint\", got " +
                          format.dump());
  const auto& version = required_field(j, "version", owner);
  if (version != 1)
    throw InvalidArgument(owner + ": checkpoint format version " + version.dump() +
                          " is not supported (this library reads version 1)");
  const auto& scalar = required_field(j, "scalar", owner);
  if (scalar != detail::scalar_name<Scalar>())
    throw InvalidArgument(owner + ": the checkpoint holds " + scalar.dump() +
                          " weights, this trainer trains " + detail::scalar_name<Scalar>());
  TrainingCheckpoint c;
  params_from_json(c.params, required_field(j, "training", owner));
  c.epoch = static_cast<int>(count_field(j, "epoch", owner));
  c.best_epoch = static_cast<int>(count_field(j, "best_epoch", owner));
  c.growing_epochs = static_cast<int>(count_field(j, "growing_epochs", owner));
  c.training_frames = count_field(j, "training_frames", owner);
  c.validation_frames = count_field(j, "validation_frames", owner);
  if (c.epoch < 1 || c.best_epoch < 1 || c.best_epoch > c.epoch || c.growing_epochs >= c.epoch)
    throw InvalidArgument(owner + ": expected 1 <= best_epoch <= epoch and growing_epochs < "
                          "epoch, got epoch " + std::to_string(c.epoch) + ", best_epoch " +
                          std::to_string(c.best_epoch) + ", growing_epochs " +
                          std::to_string(c.growing_epochs));
  const auto& elapsed = required_field(j, "elapsed_seconds", owner);
  if (!elapsed.is_number() || !(elapsed.get<double>() >= 0))
    throw InvalidArgument(owner + ": 'elapsed_seconds' must be a number >= 0, got " + elapsed.dump());
  c.elapsed_seconds = elapsed.get<double>();
  auto history = [&](const char* key, bool may_be_empty) {
    const auto& v = required_field(j, key, owner);
    const auto size = static_cast<std::size_t>(c.epoch);
    if (!v.is_array() || !(v.size() == size || (may_be_empty && v.empty())) ||
        !std::all_of(v.begin(), v.end(), [](const nlohmann::json& x) { return x.is_number(); }))
      throw InvalidArgument(owner + ": '" + key + "' must be an array of " + std::to_string(size) +
                            " numbers (one per epoch)" + (may_be_empty ? " or empty" : ""));
    return v.get<std::vector<double>>();
  };
  c.reconstruction_error = history("reconstruction_error", false);
  c.validation_rms = history("validation_rms", true);
  c.weight_norms = matrix_from_json(required_field(j, "weight_norms", owner),
                                    owner + ": 'weight_norms'", c.epoch + 1, 5);
  c.model = Iotrbm<Scalar>::from_json(required_field(j, "model", owner));
  c.best_model = Iotrbm<Scalar>::from_json(required_field(j, "best_model", owner));
  const Index no = c.model.output_dims(), nh = c.model.hidden_units(), dx = c.model.history_dims();
  if (c.best_model.output_dims() != no || c.best_model.input_dims() != c.model.input_dims() ||
      params_to_json(c.best_model.params()) != params_to_json(c.model.params()))
    throw ShapeError(owner + ": 'best_model' does not have the shape of 'model'");
  const auto& velocity = required_field(j, "velocity", owner);
  c.velocity.W = matrix_from_json(required_field(velocity, "W", owner + ": 'velocity'"),
                                  owner + ": 'velocity' 'W'", no, nh)
                     .template cast<Scalar>();
  c.velocity.A = matrix_from_json(required_field(velocity, "A", owner + ": 'velocity'"),
                                  owner + ": 'velocity' 'A'", no + nh, dx)
                     .template cast<Scalar>();
  c.velocity.b = matrix_from_json(required_field(velocity, "b", owner + ": 'velocity'"),
                                  owner + ": 'velocity' 'b'", no + nh, 1)
                     .template cast<Scalar>();
  return c;
}

}  // namespace fetrans
