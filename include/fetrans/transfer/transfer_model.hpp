#pragma once
/// @file transfer_model.hpp
/// A trained transfer: both sides' pipelines, the sequence model, the seeder of its first
/// frames and the training metadata, saved as one versioned JSON file. `transfer` replays the
/// input pipeline on a new neutral take, generates the emotional features online, and inverts
/// the output pipeline (optionally putting the take's head motion back).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "fetrans/baselines/linear.hpp"
#include "fetrans/transfer/model_factory.hpp"
#include "fetrans/transfer/prepare.hpp"

namespace fetrans {

struct TransferOptions {
  bool keep_head_motion = false;  ///< put the input take's head motion back on the output
  std::uint64_t seed = 1;         ///< seed of a stochastic model's generation
};

class TransferModel {
 public:
  static constexpr const char* kFormat = "fetrans-model";
  static constexpr int kFormatVersion = 1;

  TransferModel() = default;

  /// Fits the feature stages of both sides on all prepared pairs, then the model of `kind`, and
  /// (for models that start from output frames) the LR seeder. `from`/`to` name the emotions.
  /// `progress` sees every epoch of an IOTRBM's training (and may cancel it).
  static TransferModel train(const PreparedPairs& prepared, const std::string& kind,
                             const ModelChoice& params, const std::string& from, const std::string& to,
                             const ProgressCallback& progress = {});

  /// The emotional version of a neutral take: the model's markers, named as in the take, at
  /// its frame rate, in mm. Throws InvalidArgument naming the take when its markers do not
  /// match the model's or it is shorter than the model's history.
  MotionClip transfer(const MotionClip& neutral_take, const TransferOptions& options = {}) const;

  nlohmann::ordered_json to_json() const;
  static TransferModel from_json(const nlohmann::json& j, const std::string& source = "model");
  /// Writes atomically; a save → load → save round trip gives the same bytes.
  void save(const std::string& path) const;
  /// Reads a model file; ParseError for malformed JSON, InvalidArgument naming the file for a
  /// wrong format, a newer format version or inconsistent content.
  static TransferModel load(const std::string& path);

  const std::string& from() const { return from_; }
  const std::string& to() const { return to_; }
  const SequenceModel& model() const { return *model_; }
  const Pipeline& input_side() const { return input_side_; }
  const Pipeline& output_side() const { return output_side_; }
  /// Training facts: pairs, frames, alignment, seconds, the corpus (keys kept sorted, so that a
  /// load → save round trip gives the same bytes).
  nlohmann::json& metadata() { return metadata_; }
  const nlohmann::json& metadata() const { return metadata_; }

 private:
  std::string from_, to_;
  Pipeline input_side_, output_side_;
  std::shared_ptr<const SequenceModel> model_;
  std::shared_ptr<const LrModel> seeder_;  // null when the model needs no output frames
  nlohmann::json metadata_ = nlohmann::json::object();
};

}  // namespace fetrans
