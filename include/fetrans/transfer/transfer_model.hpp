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
#include "fetrans/core/params.hpp"
#include "fetrans/transfer/checkpoint.hpp"
#include "fetrans/transfer/model_factory.hpp"
#include "fetrans/transfer/prepare.hpp"

namespace fetrans {

struct TransferOptions {
  bool keep_head_motion;
  std::int64_t seed;
  double intensity;
  FETRANS_PARAMS(TransferOptions)
  template <class V>
  void visit(V&& v) {
    v(param("keep_head_motion", keep_head_motion, false)
          .help("put the input take's head motion back on the output"));
    v(param("seed", seed, std::int64_t{1}).help("seed of a stochastic model's generation"));
    v(param("intensity", intensity, 1.0).min(0.0).max(2.0)
          .help("scale of the emotional change: 0 gives the stabilised input, 1 the model's output"));
  }
};

/// A transfer in head coordinates (the stabilised input's frame), before any head motion is put
/// back: all three clips have the model's markers in its order, the take's frames and fps.
struct HeadFixedTransfer {
  MotionClip input;   ///< the neutral take, gap-filled and stabilised by the input side
  MotionClip output;  ///< input + intensity · (generated − input), frame by frame
  HeadPose pose;      ///< the take's head pose (apply_head_motion puts it back)
};

/// "fnv1a64:" and 16 hex digits: the 64-bit FNV-1a hash of `document` without its "checksum"
/// field, dumped compactly with its keys sorted (so a tool that rewrites the file with the same
/// values, in any key order or spacing, keeps it valid).
std::string content_checksum(const nlohmann::json& document);

/// Throws ParseError "<source>: checksum mismatch: edited by hand or corrupt (...)" unless
/// `document`'s "checksum" field is content_checksum(document).
void verify_checksum(const nlohmann::json& document, const std::string& source);

/// Throws ParseError "<source>: checksum missing: edited by hand or corrupt" when
/// `document` has no "checksum" field (for files whose format version carries one).
void require_checksum(const nlohmann::json& document, const std::string& source);

/// Checks the header of one of fetrans's JSON documents: "format" must be `format` (else
/// "<source>: not a fetrans <what> file ('format' is …)") and "version" an integer no newer
/// than `max_version` ("… version N is newer than this fetrans (…) reads (M); upgrade
/// fetrans"); then verify_checksum().
void check_document_header(const nlohmann::json& document, const char* format, int max_version,
                          const std::string& what, const std::string& source);

/// Reads and parses a model or model bank file: IoError when unreadable, ParseError naming the
/// file and the byte offset for malformed JSON.
nlohmann::json read_model_document(const std::string& path);

/// Writes `document` plus its "checksum" (content_checksum()) to `path` atomically, compactly,
/// one line: the same document always gives the same bytes.
void write_model_document(const std::string& path, nlohmann::ordered_json document);

class TransferModel {
 public:
  static constexpr const char* kFormat = "fetrans-model";
  /// 2: the file carries a "checksum" (content_checksum()); 1 (read, not written): without.
  static constexpr int kFormatVersion = 2;

  TransferModel() = default;

  /// Fits the feature stages of both sides on all prepared pairs, then the model of `kind`, and
  /// (for models that start from output frames) the LR seeder. `from`/`to` name the emotions.
  /// `progress` sees every epoch of an IOTRBM's training (and may cancel it).
  static TransferModel train(const PreparedPairs& prepared, const std::string& kind,
                             const ModelChoice& params, const std::string& from, const std::string& to,
                             const ProgressCallback& progress = {});
  /// The same with checkpoints, resuming and cancellation (checkpoint.hpp; an IOTRBM only). A
  /// run resumed from a checkpoint of the same pairs and parameters gives the same model, to the
  /// byte of its saved file, as the run that was never interrupted; InvalidArgument when the
  /// checkpoint is of another kind, pair, or pipelines than these pairs give.
  static TransferModel train(const PreparedPairs& prepared, const std::string& kind,
                             const ModelChoice& params, const std::string& from, const std::string& to,
                             const TransferTrainingHooks& hooks);

  /// The emotional version of a neutral take: the model's markers, named as in the take, at
  /// its frame rate, in mm; with options.intensity A, the stabilised input plus A times the
  /// change the model makes (per frame, in head coordinates), then the head motion if asked.
  /// Throws InvalidArgument naming the take when its markers do not match the model's or it is
  /// shorter than the model's history, and naming `intensity` when it is outside [0, 2].
  MotionClip transfer(const MotionClip& neutral_take, const TransferOptions& options = {}) const;
  /// The same transfer in head coordinates, with the stabilised input and the head pose
  /// (options.keep_head_motion is ignored): for comparing with a stabilised truth.
  HeadFixedTransfer transfer_head_fixed(const MotionClip& neutral_take, const TransferOptions& options = {}) const;
  /// What transfer() returns, from a transfer_head_fixed() of `neutral_take`: the head motion
  /// put back if asked, the take's spelling of the marker names.
  static MotionClip output_take(HeadFixedTransfer fixed, const MotionClip& neutral_take, bool keep_head_motion);

  /// The model document without a checksum (save() adds it).
  nlohmann::ordered_json to_json() const;
  /// Reads a model document; a "checksum" field, where present, must match (verify_checksum).
  static TransferModel from_json(const nlohmann::json& j, const std::string& source = "model");
  /// Writes to_json() plus its checksum atomically; a save → load → save round trip gives the
  /// same bytes, and so does the same training (same data, parameters and seed) twice.
  void save(const std::string& path) const;
  /// Reads a model file; ParseError for malformed JSON and a missing or wrong checksum (version 2
  /// files), InvalidArgument naming the file for a wrong format, a newer format version or
  /// inconsistent content.
  static TransferModel load(const std::string& path);

  const std::string& from() const { return from_; }
  const std::string& to() const { return to_; }
  const SequenceModel& model() const { return *model_; }
  const Pipeline& input_side() const { return input_side_; }
  const Pipeline& output_side() const { return output_side_; }
  /// Training facts: pairs, frames, alignment, the corpus (keys kept sorted, so that a load →
  /// save round trip gives the same bytes). Nothing that differs between two identical runs.
  nlohmann::json& metadata() { return metadata_; }
  const nlohmann::json& metadata() const { return metadata_; }
  /// The time alignment the model was trained with: metadata's "parameters" (where a front-end
  /// recorded them), the defaults for what is not there.
  AlignParams align_params() const;
  /// Wall-clock seconds of train() (not saved: it would make two identical runs differ; 0 after
  /// a load).
  double training_seconds() const { return training_seconds_; }

 private:
  std::string from_, to_;
  Pipeline input_side_, output_side_;
  std::shared_ptr<const SequenceModel> model_;
  std::shared_ptr<const LrModel> seeder_;  // null when the model needs no output frames
  nlohmann::json metadata_ = nlohmann::json::object();
  double training_seconds_ = 0.0;
};

}  // namespace fetrans
