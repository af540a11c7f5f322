// fetrans inspect: what a model file, a take or a corpus holds.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/io/motion_io.hpp"
#include "common.hpp"
#include "fetrans/transfer/model_bank.hpp"

namespace fetrans::cli {

namespace fs = std::filesystem;

namespace {

nlohmann::ordered_json describe_model(const TransferModel& model) {
  const auto full = model.model().to_json();
  nlohmann::ordered_json j;
  j["kind"] = "model";
  j["pair"] = {model.from(), model.to()};
  j["model"] = model.model().kind();
  j["params"] = full.contains("params") ? full["params"] : nlohmann::ordered_json::object();
  j["markers"] = model.input_side().marker_names().size();
  j["dims"] = model.input_side().dims();
  j["input_features"] = model.input_side().pca().n_components();
  j["output_features"] = model.output_side().pca().n_components();
  j["metadata"] = model.metadata();
  return j;
}

nlohmann::ordered_json describe_checkpoint(const nlohmann::json& doc, const std::string& path) {
  const TransferCheckpoint c = TransferCheckpoint::from_json(doc, path);
  nlohmann::ordered_json j;
  j["kind"] = "checkpoint";
  j["pair"] = {c.from, c.to};
  j["model"] = c.kind;
  j["epoch"] = c.trainer.epoch;
  j["best_epoch"] = c.trainer.best_epoch;
  j["epochs"] = c.trainer.params.epochs;
  j["configuration"] = c.configuration;
  return j;
}

// A model file (kind "model"), a model bank (kind "model_bank", with each model described) or a
// training checkpoint (kind "checkpoint").
nlohmann::ordered_json describe_json_file(const std::string& path) {
  const nlohmann::json doc = read_model_document(path);
  nlohmann::ordered_json j;
  if (doc.is_object() && doc.contains("format") && doc["format"] == TransferCheckpoint::kFormat) {
    j = describe_checkpoint(doc, path);
    j["file"] = path;
    j["bytes"] = fs::file_size(path);
    return j;
  }
  const ModelBank bank = ModelBank::from_file_document(doc, path);
  if (bank.read_from_model_file()) {
    j = describe_model(bank.models().front());
  } else {
    j["kind"] = "model_bank";
    j["from"] = bank.from();
    j["emotions"] = bank.emotions();
    j["models"] = nlohmann::ordered_json::array();
    for (const auto& model : bank.models()) j["models"].push_back(describe_model(model));
    j["metadata"] = bank.metadata();
  }
  j["file"] = path;
  j["bytes"] = fs::file_size(path);
  return j;
}

nlohmann::ordered_json describe_take(const std::string& path) {
  const MotionClip clip = read_motion(path);
  nlohmann::ordered_json j;
  j["kind"] = "take";
  j["file"] = path;
  j["markers"] = clip.markers();
  j["dims"] = clip.dims;
  j["frames"] = clip.frames();
  j["fps"] = clip.fps;
  j["seconds"] = static_cast<double>(clip.frames()) / clip.fps;
  j["gap_cells"] = clip.gap_count();
  j["marker_names"] = clip.marker_names;
  return j;
}

nlohmann::ordered_json describe_corpus(const std::string& dir) {
  const Corpus corpus = load_corpus(dir);
  nlohmann::ordered_json j;
  j["kind"] = "corpus";
  j["folder"] = dir;
  j["takes"] = corpus.takes.size();
  j["fps"] = corpus.fps;
  j["dims"] = corpus.dims;
  j["markers"] = corpus.marker_set.names.size();
  nlohmann::ordered_json emotions = nlohmann::ordered_json::object();
  for (const auto& take : corpus.takes) emotions[take.emotion] = emotions.value(take.emotion, 0) + 1;
  j["takes_per_emotion"] = emotions;
  nlohmann::ordered_json with_neutral = nlohmann::ordered_json::object();
  for (const auto& [emotion, count] : emotions.items())
    if (emotion != "neutral") with_neutral[emotion] = pairs(corpus, "neutral", emotion).size();
  j["pairs_with_neutral"] = with_neutral;
  j["metadata"] = corpus.metadata;
  return j;
}

void print_text(const nlohmann::ordered_json& j) {
  for (const auto& [key, value] : j.items()) {
    if (key == "marker_names") continue;
    std::cout << key << ": " << (value.is_string() ? value.get<std::string>() : value.dump()) << "\n";
  }
}

}  // namespace

void setup_inspect(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "inspect", "Describe a model file, a model bank, a training checkpoint, a take (.c3d, .trc, .csv) or a corpus folder");
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("path", *path, "Model, bank or checkpoint file (.json), take or corpus folder")->required()->type_name("PATH");
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([path, json] {
    nlohmann::ordered_json j;
    if (fs::is_directory(*path)) {
      j = describe_corpus(*path);
    } else {
      const std::string ext = fs::path(*path).extension().string();
      j = ext == ".json" ? describe_json_file(*path) : describe_take(*path);
    }
    if (*json) {
      print_json(j);
    } else if (j["kind"] == "model_bank") {
      std::cout << "model bank: " << j["file"].get<std::string>() << " (" << j["bytes"] << " bytes), "
                << j["models"].size() << " models from " << j["from"].get<std::string>() << "\n";
      for (const auto& model : j["models"]) {
        std::cout << "\n[" << model["pair"][1].get<std::string>() << "]\n";
        print_text(model);
      }
    } else {
      print_text(j);
    }
  });
}

}  // namespace fetrans::cli
