#include "fetrans/transfer/checkpoint.hpp"

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"
#include "fetrans/core/version.hpp"
#include "fetrans/transfer/transfer_model.hpp"

namespace fetrans {

nlohmann::ordered_json TransferCheckpoint::to_json() const {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kFormatVersion;
  j["library_version"] = version();
  j["kind"] = kind;
  j["from"] = from;
  j["to"] = to;
  j["configuration"] = configuration;
  j["input_pipeline"] = input_side.to_json();
  j["output_pipeline"] = output_side.to_json();
  j["trainer"] = trainer.to_json();
  return j;
}

TransferCheckpoint TransferCheckpoint::from_json(const nlohmann::json& j, const std::string& source) {
  check_document_header(j, kFormat, kFormatVersion, "training checkpoint", source);
  require_checksum(j, source);
  TransferCheckpoint out;
  try {
    out.kind = required_field(j, "kind", source).get<std::string>();
    out.from = required_field(j, "from", source).get<std::string>();
    out.to = required_field(j, "to", source).get<std::string>();
    out.configuration = required_field(j, "configuration", source);
    out.input_side = Pipeline::from_json(required_field(j, "input_pipeline", source));
    out.output_side = Pipeline::from_json(required_field(j, "output_pipeline", source));
    out.trainer = TrainingCheckpoint<double>::from_json(required_field(j, "trainer", source));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(source + ": malformed checkpoint: " + e.what());
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(source + ": " + e.what());
  }
  return out;
}

void TransferCheckpoint::save(const std::string& path) const {
  write_model_document(path, to_json());
}

TransferCheckpoint TransferCheckpoint::load(const std::string& path) {
  return from_json(read_model_document(path), path);
}

}  // namespace fetrans
