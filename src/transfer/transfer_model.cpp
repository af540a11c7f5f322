#include "fetrans/transfer/transfer_model.hpp"

#include <chrono>
#include <cstdio>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"
#include "fetrans/core/version.hpp"
#include "fetrans/io/atomic_file.hpp"

namespace fetrans {

namespace {

SequenceSet<double> encode_pairs(const PreparedPairs& prepared, const Pipeline& input,
                                 const Pipeline& output) {
  SequenceSet<double> data(input.pca().n_components(), output.pca().n_components());
  for (const auto& pair : prepared.pairs) data.add(input.encode(pair.neutral), output.encode(pair.emotional));
  return data;
}

}  // namespace

std::string content_checksum(const nlohmann::json& document) {
  nlohmann::json content = document;
  if (content.is_object()) content.erase("checksum");
  const std::string text = content.dump();
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a offset basis and prime (64-bit)
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(hash));
  return std::string("fnv1a64:") + digits;
}

void verify_checksum(const nlohmann::json& document, const std::string& source) {
  if (!document.is_object() || !document.contains("checksum")) return;
  const auto& given = document["checksum"];
  const std::string expected = content_checksum(document);
  if (!given.is_string() || given.get<std::string>() != expected)
    throw ParseError(source, "checksum mismatch: edited by hand or corrupt (the file says " + given.dump() +
                                 ", its content hashes to \"" + expected + "\")");
}

void require_checksum(const nlohmann::json& document, const std::string& source) {
  if (!document.is_object() || !document.contains("checksum"))
    throw ParseError(source, "checksum missing: edited by hand or corrupt");
}

void check_document_header(const nlohmann::json& document, const char* format, int max_version,
                          const std::string& what, const std::string& source) {
  if (!document.is_object())
    throw InvalidArgument(source + ": expected a JSON object, got " + std::string(document.type_name()));
  const auto& format_field = required_field(document, "format", source);
  if (format_field != format)
    throw InvalidArgument(source + ": not a fetrans " + what + " file ('format' is " +
                          format_field.dump() + ")");
  const auto& version_field = required_field(document, "version", source);
  if (!version_field.is_number_integer())
    throw InvalidArgument(source + ": 'version' must be an integer");
  if (version_field.get<int>() > max_version)
    throw InvalidArgument(source + ": " + what + " format version " + version_field.dump() +
                          " is newer than this fetrans (" + fetrans::version() + ") reads (" +
                          std::to_string(max_version) + "); upgrade fetrans");
  verify_checksum(document, source);
}

nlohmann::json read_model_document(const std::string& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(path, ParseError::ByteOffset{static_cast<std::int64_t>(e.byte)}, "not a JSON model file");
  }
}

void write_model_document(const std::string& path, nlohmann::ordered_json document) {
  document["checksum"] = content_checksum(nlohmann::json(document));
  write_file_atomically(path, document.dump() + "\n");
}

TransferModel TransferModel::train(const PreparedPairs& prepared, const std::string& kind,
                                   const ModelChoice& params, const std::string& from,
                                   const std::string& to, const ProgressCallback& progress) {
  TransferTrainingHooks hooks;
  hooks.progress = progress;
  return train(prepared, kind, params, from, to, hooks);
}

TransferModel TransferModel::train(const PreparedPairs& prepared, const std::string& kind,
                                   const ModelChoice& params, const std::string& from,
                                   const std::string& to, const TransferTrainingHooks& hooks) {
  if (prepared.pairs.empty()) throw InvalidArgument("TransferModel::train: no training pairs");
  if ((hooks.checkpoint_every > 0 || hooks.resume_from || hooks.cancel) && kind != "iotrbm")
    throw InvalidArgument("TransferModel::train: checkpoints, resuming and cancelling need a model trained by "
                          "epochs (iotrbm), not '" + kind + "'");
  if (const TransferCheckpoint* resume = hooks.resume_from;
      resume && (resume->kind != kind || resume->from != from || resume->to != to))
    throw InvalidArgument("TransferModel::train: the checkpoint is of a " + resume->kind + " model from " + resume->from +
                          " to " + resume->to + ", not of a " + kind + " model from " + from + " to " + to);
  const auto started = std::chrono::steady_clock::now();
  TransferModel out;
  out.from_ = from;
  out.to_ = to;
  out.input_side_ = prepared.input_side;
  out.output_side_ = prepared.output_side;
  std::vector<MotionClip> neutral, emotional;
  Index frames = 0;
  for (const auto& pair : prepared.pairs) {
    neutral.push_back(pair.neutral);
    emotional.push_back(pair.emotional);
    frames += pair.neutral.frames();
  }
  out.input_side_.fit_features(neutral);
  out.output_side_.fit_features(emotional);
  // Fitting is deterministic: a checkpoint of these pairs holds the same pipelines.
  if (const TransferCheckpoint* resume = hooks.resume_from;
      resume && (resume->input_side.to_json() != out.input_side_.to_json() ||
                 resume->output_side.to_json() != out.output_side_.to_json()))
    throw InvalidArgument("TransferModel::train: the checkpoint's pipelines differ from the ones these pairs give "
                          "(another corpus, hold-out or preprocessing parameters?)");
  const SequenceSet<double> data = encode_pairs(prepared, out.input_side_, out.output_side_);

  const SplitContext context{out.input_side_, out.output_side_};
  auto model = make_sequence_model(kind, params, &context);
  if (auto* iotrbm = dynamic_cast<IotrbmModel*>(model.get())) {
    TrainingHooks<double> trainer_hooks;
    trainer_hooks.progress = hooks.progress;
    trainer_hooks.checkpoint_every = hooks.checkpoint_every;
    if (hooks.checkpoint)
      trainer_hooks.checkpoint = [&](const TrainingCheckpoint<double>& state) {
        TransferCheckpoint checkpoint;
        checkpoint.kind = kind;
        checkpoint.from = from;
        checkpoint.to = to;
        checkpoint.input_side = out.input_side_;
        checkpoint.output_side = out.output_side_;
        checkpoint.trainer = state;
        hooks.checkpoint(checkpoint);
      };
    trainer_hooks.resume_from = hooks.resume_from ? &hooks.resume_from->trainer : nullptr;
    trainer_hooks.cancel = hooks.cancel;
    iotrbm->set_training_hooks(std::move(trainer_hooks));
  }
  model->fit(data);
  if (model->output_order() > 0 || model->input_order() > 1) {
    auto seeder = std::make_shared<LrModel>(params.lr);
    seeder->fit(data);
    out.seeder_ = std::move(seeder);
  }
  if (const auto* iotrbm = dynamic_cast<const IotrbmModel*>(model.get())) {
    out.metadata_["epochs_run"] = iotrbm->training_result()->epochs_run;
    out.metadata_["training_stop"] = stop_reason_name(iotrbm->training_result()->stop);
  }
  out.model_ = std::move(model);

  std::size_t by_labels = 0;
  for (const auto& line : prepared.alignment) by_labels += line.find(": labels") != std::string::npos;
  out.metadata_["pairs"] = prepared.pairs.size();
  out.metadata_["frames"] = frames;
  out.metadata_["aligned_by_labels"] = by_labels;
  out.metadata_["aligned_by_dtw"] = prepared.pairs.size() - by_labels;
  out.metadata_["reference_take"] = prepared.reference_take;
  out.metadata_["skipped"] = prepared.skipped;
  out.metadata_["input_variance_kept"] = out.input_side_.pca().retained_variance_fraction();
  out.metadata_["output_variance_kept"] = out.output_side_.pca().retained_variance_fraction();
  out.training_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return out;
}

HeadFixedTransfer TransferModel::transfer_head_fixed(const MotionClip& neutral_take,
                                                     const TransferOptions& options) const {
  if (!model_) throw InvalidArgument("TransferModel::transfer: the model is not trained");
  validate(options);
  PreparedTake prepared = input_side_.prepare(neutral_take);
  const MatrixXd S = input_side_.encode(prepared.stabilised);
  const Index needed = first_valid_time(model_->input_order(), model_->output_order());
  const std::string name = neutral_take.source.empty() ? "the take" : neutral_take.source;
  if (S.rows() <= needed)
    throw InvalidArgument("TransferModel::transfer: " + name + " has " + std::to_string(S.rows()) +
                          " frames; the model needs more than " + std::to_string(needed));
  const auto seed = static_cast<std::uint64_t>(options.seed);
  // Outside evaluation no true emotional frames exist: the LR seeder's prediction of the first
  // frames from the input starts the model's output history.
  MatrixXd initial(needed, output_side_.pca().n_components());
  if (seeder_) initial = seeder_->predict_sequence(S, MatrixXd(0, initial.cols()), seed).topRows(needed);
  const MatrixXd features = model_->predict_sequence(S, initial, seed);
  HeadFixedTransfer out;
  out.output = output_side_.inverse_transform(features, neutral_take.fps);
  // Both sides' stabilisers share the reference frame and the marker order (prepare_pairs), so
  // the change the model makes is a difference of positions in one coordinate frame.
  if (options.intensity != 1.0) {
    if (out.output.marker_names != prepared.stabilised.marker_names || out.output.data.cols() != prepared.stabilised.data.cols())
      throw InvalidArgument("TransferModel::transfer: intensity needs both sides to have the same markers; this model's differ");
    out.output.data = prepared.stabilised.data + options.intensity * (out.output.data - prepared.stabilised.data);
  }
  out.output.source = neutral_take.source;
  out.input = std::move(prepared.stabilised);
  out.pose = std::move(prepared.pose);
  return out;
}

MotionClip TransferModel::transfer(const MotionClip& neutral_take, const TransferOptions& options) const {
  return output_take(transfer_head_fixed(neutral_take, options), neutral_take, options.keep_head_motion);
}

MotionClip TransferModel::output_take(HeadFixedTransfer fixed, const MotionClip& neutral_take, bool keep_head_motion) {
  MotionClip out = keep_head_motion ? apply_head_motion(fixed.output, fixed.pose) : std::move(fixed.output);
  // Keep the take's spelling of each marker name (e.g. with its "Subject:" prefix).
  for (auto& marker : out.marker_names) {
    const Index m = neutral_take.find_marker(marker);
    if (m >= 0) marker = neutral_take.marker_names[static_cast<std::size_t>(m)];
  }
  out.source = neutral_take.source;
  return out;
}

AlignParams TransferModel::align_params() const {
  AlignParams align;
  const auto found = metadata_.find("parameters");
  if (found == metadata_.end() || !found->is_object()) return align;
  for (auto& entry : param_entries(align)) {
    const auto value = found->find(entry.name);
    if (value != found->end()) entry.set_json(*value);
  }
  return align;
}

nlohmann::ordered_json TransferModel::to_json() const {
  if (!model_) throw InvalidArgument("TransferModel::to_json: the model is not trained");
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["version"] = kFormatVersion;
  j["library_version"] = version();
  j["from"] = from_;
  j["to"] = to_;
  j["metadata"] = metadata_;
  j["input_pipeline"] = input_side_.to_json();
  j["output_pipeline"] = output_side_.to_json();
  j["model"] = model_->to_json();
  j["seeder"] = seeder_ ? seeder_->to_json() : nlohmann::ordered_json();
  return j;
}

TransferModel TransferModel::from_json(const nlohmann::json& j, const std::string& source) {
  check_document_header(j, kFormat, kFormatVersion, "model", source);
  TransferModel out;
  try {
    out.from_ = required_field(j, "from", source).get<std::string>();
    out.to_ = required_field(j, "to", source).get<std::string>();
    out.metadata_ = required_field(j, "metadata", source);
    out.input_side_ = Pipeline::from_json(required_field(j, "input_pipeline", source));
    out.output_side_ = Pipeline::from_json(required_field(j, "output_pipeline", source));
    out.model_ = sequence_model_from_json(required_field(j, "model", source));
    const auto& seeder = required_field(j, "seeder", source);
    if (!seeder.is_null()) out.seeder_ = std::make_shared<LrModel>(LrModel::from_json(seeder));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(source + ": malformed model file: " + e.what());
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(source + ": " + e.what());
  }
  return out;
}

void TransferModel::save(const std::string& path) const {
  write_model_document(path, to_json());
}

TransferModel TransferModel::load(const std::string& path) {
  const nlohmann::json j = read_model_document(path);
  TransferModel model = from_json(j, path);
  // Version 1 files predate the checksum; from version 2 a file without one was edited.
  if (j["version"].get<int>() >= 2) require_checksum(j, path);
  return model;
}

}  // namespace fetrans
