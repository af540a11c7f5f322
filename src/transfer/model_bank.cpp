#include "fetrans/transfer/model_bank.hpp"

#include <algorithm>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"
#include "fetrans/core/version.hpp"

namespace fetrans {

namespace {

std::string listed(const std::vector<std::string>& emotions) {
  std::string text;
  for (const auto& e : emotions) text += (text.empty() ? "" : ", ") + e;
  return text.empty() ? "none" : text;
}

}  // namespace

void ModelBank::add(TransferModel model) {
  if (!models_.empty() && model.from() != from())
    throw InvalidArgument("ModelBank::add: the bank maps from '" + from() + "'; this model maps from '" +
                          model.from() + "'");
  if (contains(model.to()))
    throw InvalidArgument("ModelBank::add: the bank already has a model to '" + model.to() + "'");
  models_.push_back(std::move(model));
}

const std::string& ModelBank::from() const {
  static const std::string none;
  return models_.empty() ? none : models_.front().from();
}

std::vector<std::string> ModelBank::emotions() const {
  std::vector<std::string> out;
  out.reserve(models_.size());
  for (const auto& m : models_) out.push_back(m.to());
  return out;
}

bool ModelBank::contains(const std::string& emotion) const {
  return std::any_of(models_.begin(), models_.end(), [&](const TransferModel& m) { return m.to() == emotion; });
}

const TransferModel& ModelBank::select(const std::string& emotion) const {
  if (emotion.empty()) {
    if (models_.size() == 1) return models_.front();
    throw InvalidArgument("the model bank has " + std::to_string(models_.size()) +
                          " models; name one with --emotion (it has: " + listed(emotions()) + ")");
  }
  for (const auto& m : models_)
    if (m.to() == emotion) return m;
  throw InvalidArgument("the model bank has no model to '" + emotion + "' (it has: " + listed(emotions()) + ")");
}

nlohmann::ordered_json ModelBank::to_json() const {
  if (models_.empty()) throw InvalidArgument("ModelBank::to_json: the bank is empty");
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kFormatVersion;
  j["library_version"] = version();
  j["from"] = from();
  j["emotions"] = emotions();
  j["models"] = nlohmann::ordered_json::array();
  for (const auto& m : models_) j["models"].push_back(m.to_json());
  j["metadata"] = metadata_;
  return j;
}

ModelBank ModelBank::from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InvalidArgument(source + ": expected a JSON object, got " + std::string(j.type_name()));
  const auto& format = required_field(j, "format", source);
  ModelBank bank;
  if (format == TransferModel::kFormat) {
    bank.add(TransferModel::from_json(j, source));
    bank.from_model_file_ = true;
    return bank;
  }
  // Named "model or model bank" when the format is neither (a model was handled above).
  check_document_header(j, kFormat, kFormatVersion, format == kFormat ? "model bank" : "model or model bank",
                        source);
  const auto& models = required_field(j, "models", source);
  const auto& emotions = required_field(j, "emotions", source);
  if (!models.is_array() || models.empty()) throw InvalidArgument(source + ": 'models' must be a non-empty array");
  for (std::size_t i = 0; i < models.size(); ++i)
    bank.add(TransferModel::from_json(models[i], source + ": models[" + std::to_string(i) + "]"));
  if (emotions != nlohmann::json(bank.emotions()))
    throw InvalidArgument(source + ": 'emotions' " + emotions.dump() + " does not list the models' emotions " +
                          nlohmann::json(bank.emotions()).dump());
  const auto& from = required_field(j, "from", source);
  if (from != bank.from())
    throw InvalidArgument(source + ": 'from' is " + from.dump() + " but the models map from '" + bank.from() + "'");
  bank.metadata_ = required_field(j, "metadata", source);
  if (!bank.metadata_.is_object()) throw InvalidArgument(source + ": 'metadata' must be an object");
  return bank;
}

void ModelBank::save(const std::string& path) const {
  write_model_document(path, to_json());
}

ModelBank ModelBank::load(const std::string& path) { return from_file_document(read_model_document(path), path); }

ModelBank ModelBank::from_file_document(const nlohmann::json& j, const std::string& path) {
  if (j.is_object() && j.contains("format") && j["format"] == TransferModel::kFormat) {
    ModelBank bank = from_json(j, path);
    if (j["version"].get<int>() >= 2) require_checksum(j, path);  // as TransferModel::load
    return bank;
  }
  ModelBank bank = from_json(j, path);
  require_checksum(j, path);
  return bank;
}

}  // namespace fetrans
