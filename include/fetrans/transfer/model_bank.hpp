#pragma once
/// @file model_bank.hpp
/// Several transfer models from one emotion (usually neutral) to others, one per target emotion,
/// kept and shipped as one file, so that `fetrans transfer --emotion sad` picks one.
///
/// File format "fetrans-model-bank", version 1 (one JSON object, written compactly):
///   "format":          "fetrans-model-bank"
///   "version":         1
///   "library_version": the fetrans that wrote it
///   "from":            the emotion every model maps from
///   "emotions":        the target emotions, in the order of "models"
///   "models":          one model document each (TransferModel::to_json(), "format":
///                      "fetrans-model", with its own "version"; no checksum of its own)
///   "metadata":        what the bank's training said about itself (e.g. "not_trained": the
///                      emotions left out, each with the reason), an object
///   "checksum":        content_checksum() of the whole document (transfer_model.hpp)
/// A bank of one model is a valid bank. ModelBank::load also reads a plain model file, as a bank
/// of one, so that every front-end can open either.

#include <string>
#include <vector>

#include "fetrans/transfer/transfer_model.hpp"

namespace fetrans {

class ModelBank {
 public:
  static constexpr const char* kFormat = "fetrans-model-bank";
  static constexpr int kFormatVersion = 1;

  ModelBank() = default;

  /// Adds a model; InvalidArgument when it maps from another emotion than the bank's models or
  /// to an emotion the bank already has.
  void add(TransferModel model);

  std::size_t size() const { return models_.size(); }
  bool empty() const { return models_.empty(); }
  const std::vector<TransferModel>& models() const { return models_; }
  /// The emotion every model maps from (empty for an empty bank).
  const std::string& from() const;
  /// The target emotions, in the order the models were added.
  std::vector<std::string> emotions() const;
  bool contains(const std::string& emotion) const;

  /// The model to `emotion`. An empty `emotion` picks the only model of a bank of one. Throws
  /// InvalidArgument naming the bank's emotions when there is no such model, or when `emotion`
  /// is empty and the bank has several (or none).
  const TransferModel& select(const std::string& emotion) const;

  /// Whether the bank was read from a plain model file (from_json / load of a "fetrans-model").
  bool read_from_model_file() const { return from_model_file_; }

  /// Facts about the bank as a whole (saved with it); keys kept sorted.
  nlohmann::json& metadata() { return metadata_; }
  const nlohmann::json& metadata() const { return metadata_; }

  /// The bank document without its checksum (save() adds it). InvalidArgument for an empty bank.
  nlohmann::ordered_json to_json() const;
  /// A bank document, or a single model document (a bank of one). `source` names the file in
  /// errors; the checksum, where present, must match.
  static ModelBank from_json(const nlohmann::json& j, const std::string& source = "model bank");
  /// Writes to_json() plus its checksum atomically (same bytes for the same bank).
  void save(const std::string& path) const;
  /// Reads a bank file or a plain model file (TransferModel::load's errors for the latter);
  /// ParseError for malformed JSON or a missing or wrong checksum, InvalidArgument naming the
  /// file for a wrong format, a newer version or inconsistent models.
  static ModelBank load(const std::string& path);
  /// load() of a document already read from `path` (read_model_document).
  static ModelBank from_file_document(const nlohmann::json& j, const std::string& path);

 private:
  std::vector<TransferModel> models_;
  nlohmann::json metadata_ = nlohmann::json::object();
  bool from_model_file_ = false;
};

}  // namespace fetrans
