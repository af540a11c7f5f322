#pragma once
/// @file checkpoint.hpp
/// Resumable, interruptible training of a transfer model: what TransferModel::train hands a
/// checkpoint sink every few epochs, and how a killed run continues to the same model.
///
/// Checkpoint file format "fetrans-transfer-checkpoint", version 1 (one JSON object):
///   "format", "version", "library_version"
///   "kind", "from", "to":  the model kind (iotrbm) and the emotions
///   "configuration":        what the front-end needs to rerun the command (an object, free form:
///                           the CLI stores its effective parameters, corpus, pair and hold-out)
///   "input_pipeline", "output_pipeline":  both sides, fitted (Pipeline::to_json)
///   "trainer":              the CdTrainer state (TrainingCheckpoint::to_json, lossless)
///   "checksum":             content_checksum() of the rest (transfer_model.hpp)

#include <atomic>
#include <functional>
#include <string>

#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/preprocess/pipeline.hpp"

namespace fetrans {

struct TransferCheckpoint {
  static constexpr const char* kFormat = "fetrans-transfer-checkpoint";
  static constexpr int kFormatVersion = 1;

  std::string kind, from, to;
  nlohmann::json configuration = nlohmann::json::object();
  Pipeline input_side, output_side;
  TrainingCheckpoint<double> trainer;

  nlohmann::ordered_json to_json() const;
  /// InvalidArgument naming `source` for a wrong format, a newer version or a malformed entry;
  /// ParseError for a missing or wrong checksum.
  static TransferCheckpoint from_json(const nlohmann::json& j, const std::string& source = "checkpoint");
  /// Writes to_json() plus its checksum atomically: a kill during the write leaves the previous
  /// checkpoint intact.
  void save(const std::string& path) const;
  /// Reads a checkpoint file (ParseError for malformed JSON, IoError when unreadable).
  static TransferCheckpoint load(const std::string& path);
};

/// The optional hooks of TransferModel::train. Only an IOTRBM trains by epochs: with any other
/// kind, checkpoint_every, resume_from and cancel are refused (InvalidArgument).
struct TransferTrainingHooks {
  ProgressCallback progress;  ///< after every epoch; returning false cancels
  int checkpoint_every = 0;   ///< call `checkpoint` after every this many epochs; 0: never
  std::function<void(const TransferCheckpoint&)> checkpoint;  ///< the sink (configuration empty)
  /// Continue this run: its kind, emotions and pipelines are used (the pairs must be the same
  /// ones: the trainer checks the numbers of frames and the parameters).
  const TransferCheckpoint* resume_from = nullptr;
  /// Checked after every minibatch: once true the training stops, and the model returned has
  /// metadata "training_stop": "cancelled" (the best model of the finished epochs).
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace fetrans
