// fetrans train: prepare the corpus's pairs, fit a model (or one per target emotion, saved as a
// model bank), save one file. Checkpoints, --resume and Ctrl-C for an IOTRBM.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/transfer/model_bank.hpp"
#include "fetrans/transfer/transfer_model.hpp"
#include "model_options.hpp"

namespace fetrans::cli {

namespace fs = std::filesystem;

namespace {

struct TrainState {
  CorpusOptions corpus;
  ModelOptions options;
  std::string kind = "iotrbm";
  std::string out;
  std::vector<std::string> hold_out;
  int checkpoint_every = 0;
  std::string resume;
  int stop_after_epoch = 0;
  bool force = false;
  bool json = false;
};

// Where the checkpoints of a run writing `out` go: beside it, FILE.json -> FILE.checkpoint.json.
std::string checkpoint_path(const std::string& out) {
  return fs::path(out).replace_extension(".checkpoint.json").string();
}

// What a resumed run needs to repeat the command: everything but the output flags.
nlohmann::json configuration(const TrainState& s) {
  return {{"corpus", s.corpus.corpus}, {"pair", s.corpus.pair}, {"model", s.kind}, {"hold_out", s.hold_out},
          {"checkpoint_every", s.checkpoint_every},
          {"parameters", nlohmann::json::parse(s.options.effective().dump())}};
}

// The command line's settings from a checkpoint's configuration; refuses the flags it sets.
void restore(TrainState& s, const CLI::App& cmd, const TransferCheckpoint& checkpoint) {
  for (const char* flag : {"--corpus", "--pair", "--model", "--hold-out", "--config"})
    if (cmd.count(flag) > 0)
      throw InvalidArgument(std::string(flag) + ": --resume takes it from the checkpoint; leave it out");
  const auto& c = checkpoint.configuration;
  try {
    s.corpus.corpus = c.at("corpus").get<std::string>();
    s.corpus.pair = c.at("pair").get<std::string>();
    s.kind = c.at("model").get<std::string>();
    s.hold_out = c.at("hold_out").get<std::vector<std::string>>();
    if (cmd.count("--checkpoint-every") == 0) s.checkpoint_every = c.at("checkpoint_every").get<int>();
    s.options.flags.set_base(c.at("parameters"), s.resume);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(s.resume + ": the checkpoint's configuration is not fetrans train's: " + e.what());
  }
}

struct Trained {
  TransferModel model;
  std::string checkpoint;  // the last checkpoint written (empty if none)
  int checkpoint_epoch = 0;
};

Trained train_one(const TrainState& s, const Corpus& corpus, const std::string& from, const std::string& to,
                  const std::string& out, const TransferCheckpoint* resume_from) {
  const std::string label = "fetrans train";
  log() << label << ": preparing the (" << from << ", " << to << ") pairs of " << corpus.root << "\n";
  const PreparedPairs prepared = prepare_pairs(corpus, from, to, s.options.pipeline, s.options.align);
  report_prepared(log(), prepared, label);
  log() << label << ": fitting " << s.kind << " on " << prepared.pairs.size() << " pairs (" << from << " -> " << to
            << ")\n";
  Trained trained;
  TransferTrainingHooks hooks;
  const ProgressCallback print = training_progress(log(), label);
  hooks.progress = [&](const TrainingProgress& p) {
    print(p);
    return s.stop_after_epoch == 0 || p.epoch < s.stop_after_epoch;
  };
  std::optional<InterruptGuard> guard;
  if (s.kind == "iotrbm") {
    guard.emplace();
    hooks.cancel = &InterruptGuard::flag();
    hooks.resume_from = resume_from;
    hooks.checkpoint_every = s.checkpoint_every;
    hooks.checkpoint = [&trained, config = configuration(s), path = checkpoint_path(out)](const TransferCheckpoint& state) {
      TransferCheckpoint with_config = state;
      with_config.configuration = config;
      with_config.save(path);
      trained.checkpoint = path;
      trained.checkpoint_epoch = state.trainer.epoch;
    };
  }
  trained.model = TransferModel::train(prepared, s.kind, s.options.models, from, to, hooks);
  if (trained.model.metadata().value("training_stop", "") == "cancelled") {
    const int signal = InterruptGuard::signal_number();
    std::string why = signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT (Ctrl-C)"
                                                                       : "--stop-after-epoch " + std::to_string(s.stop_after_epoch);
    throw Interrupted("training stopped by " + why + "; " + out + " was not written; " +
                      (trained.checkpoint.empty()
                           ? std::string("no checkpoint was written (use --checkpoint-every N)")
                           : "the last checkpoint (epoch " + std::to_string(trained.checkpoint_epoch) + ") is " +
                                 trained.checkpoint + ": continue with fetrans train --resume " + trained.checkpoint));
  }
  trained.model.metadata()["corpus"] = corpus.root;
  trained.model.metadata()["held_out"] = s.hold_out;
  trained.model.metadata()["parameters"] = nlohmann::json::parse(s.options.effective().dump());
  return trained;
}

nlohmann::ordered_json model_summary(const TransferModel& model) {
  nlohmann::ordered_json j{{"to", model.to()}, {"pairs", model.metadata()["pairs"]},
                           {"frames", model.metadata()["frames"]}, {"training_seconds", model.training_seconds()}};
  if (model.metadata().contains("epochs_run")) j["epochs_run"] = model.metadata()["epochs_run"];
  if (model.metadata().contains("training_stop")) j["training_stop"] = model.metadata()["training_stop"];
  return j;
}

}  // namespace

void setup_train(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "Train a transfer model on a corpus's (from, to) pairs, or a bank of them");
  auto state = std::make_shared<TrainState>();
  state->corpus.add_to(cmd);
  cmd->get_option("--pair")->description(
      "The emotions to map from and to [default: neutral,happy]; several targets (neutral,happy,sad) or "
      "neutral,all train one model each and save them as one model bank");
  cmd->add_option("--model", state->kind, "Model kind: iotrbm, lr, ar, mlp, copy_input, zero_velocity [default: iotrbm]")
      ->check(CLI::IsMember(model_kinds()))
      ->type_name("KIND");
  cmd->add_option("--out", state->out, "Model file to write [default: fetrans-FROM-TO-KIND.json]")
      ->type_name("FILE");
  cmd->add_option("--hold-out", state->hold_out,
                  "Sentences left out of training, to test on: pair ids (spk0_sen000) or take ids, comma-separated; "
                  "every emotion's take of each is left out, and the list is kept in the model's metadata")
      ->delimiter(',')
      ->type_name("ID,...");
  cmd->add_option("--checkpoint-every", state->checkpoint_every,
                  "Write a checkpoint every N epochs beside --out (FILE.checkpoint.json; iotrbm only; removed when "
                  "the model is written) [default: 0, none]")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  cmd->add_option("--resume", state->resume,
                  "Continue a stopped training from its checkpoint (corpus, pair, model, hold-out and parameters "
                  "come from it); gives the same model file as an uninterrupted run")
      ->type_name("CHECKPOINT");
  cmd->add_option("--stop-after-epoch", state->stop_after_epoch,
                  "Test hook: stop after epoch N as Ctrl-C would (exit 130, the last checkpoint kept)")
      ->check(CLI::NonNegativeNumber)
      ->group("");  // hidden from --help
  cmd->add_flag("--force", state->force, "Overwrite --out if it exists");
  cmd->add_flag_callback("--quiet", [] { set_quiet(true); }, "No progress or information lines on stderr (errors still)");
  cmd->add_flag("--json", state->json, "Print a JSON summary on stdout");
  state->options.add_to(cmd);
  cmd->callback([state, cmd] {
    TrainState& s = *state;
    std::optional<TransferCheckpoint> resume_from;
    if (!s.resume.empty()) {
      resume_from = TransferCheckpoint::load(s.resume);
      restore(s, *cmd, *resume_from);
    }
    s.options.apply();
    if (s.checkpoint_every > 0 && s.kind != "iotrbm")
      throw InvalidArgument("--checkpoint-every: only an iotrbm trains by epochs, not --model " + s.kind);
    PairTargets targets = s.corpus.targets();
    if (targets.bank && (s.checkpoint_every > 0 || resume_from))
      throw InvalidArgument("--checkpoint-every, --resume: one (from, to) pair at a time, not a bank");
    std::string target_name = targets.all ? "all" : targets.to.front();
    for (std::size_t i = 1; !targets.all && i < targets.to.size(); ++i) target_name += "+" + targets.to[i];
    const std::string out = s.out.empty() ? "fetrans-" + targets.from + "-" + target_name + "-" + s.kind + ".json" : s.out;
    check_output_path(out, s.force, "--out");
    const Corpus corpus = hold_out(s.corpus.load(), s.hold_out);
    CorpusOptions::resolve(targets, corpus);
    if (resume_from)
      log() << "fetrans train: resuming " << s.resume << " after epoch " << resume_from->trainer.epoch << "\n";

    nlohmann::ordered_json summary{{"model_file", out}, {"kind", s.kind}, {"from", targets.from}};
    if (!targets.bank) {
      Trained trained = train_one(s, corpus, targets.from, targets.to.front(), out, resume_from ? &*resume_from : nullptr);
      trained.model.save(out);
      if (!trained.checkpoint.empty()) fs::remove(trained.checkpoint);
      const auto one = model_summary(trained.model);
      for (const auto& [key, value] : one.items()) summary[key] = value;
      log() << "fetrans train: wrote " << out << " (" << s.kind << ", " << one["pairs"] << " pairs, "
                << trained.model.training_seconds() << " s)\n";
    } else {
      ModelBank bank;
      nlohmann::ordered_json models = nlohmann::ordered_json::array();
      nlohmann::json not_trained = nlohmann::json::object();
      for (const auto& to : targets.to) {
        try {
          bank.add(train_one(s, corpus, targets.from, to, out, nullptr).model);
          models.push_back(model_summary(bank.models().back()));
        } catch (const InvalidArgument& e) {
          // prepare_pairs found no usable pair for this emotion: the others still train.
          if (std::string(e.what()).find("prepare_pairs:") == std::string::npos) throw;
          not_trained[to] = e.what();
          log() << "fetrans train: no model for " << to << ": " << e.what() << "\n";
        }
      }
      if (bank.empty())
        throw InvalidArgument("--pair " + s.corpus.pair + ": no emotion had usable (" + targets.from +
                              ", emotion) pairs; nothing was written");
      if (!not_trained.empty()) bank.metadata()["not_trained"] = not_trained;
      bank.save(out);
      summary["emotions"] = bank.emotions();
      summary["models"] = models;
      summary["not_trained"] = not_trained;
      log() << "fetrans train: wrote the model bank " << out << " (" << s.kind << " models to "
                << nlohmann::json(bank.emotions()).dump() << ")";
      if (!not_trained.empty()) log() << "; not trained (no usable pairs): " << not_trained.size() << " emotions";
      log() << "\n";
    }
    summary["held_out"] = s.hold_out;
    if (s.json) print_json(summary);
  });
}

}  // namespace fetrans::cli
