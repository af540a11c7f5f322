// fetrans synth: generate a synthetic talking-face corpus folder (docs/CORPUS.md).
#include <chrono>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/synth/corpus_writer.hpp"
#include "param_flags.hpp"

namespace fetrans::cli {

void setup_synth(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "synth", "Generate a synthetic corpus of neutral and emotional talking-face takes with "
               "their labels and ground truth");
  struct State {
    synth::SynthParams params;
    ParamFlags flags;
    std::string out;
    std::string preset = "default";
    bool json = false;
  };
  auto state = std::make_shared<State>();
  cmd->add_option("--out", state->out, "Folder to write the corpus into (new, empty, or a corpus)")
      ->required()
      ->type_name("DIR");
  cmd->add_option("--preset", state->preset,
                  "Sizes to start from: tiny, default (200 neutral/happy pairs and the other "
                  "emotions for 30 sentences) or paper (539 sentences x 7 emotions); the flags "
                  "below override it")
      ->check(CLI::IsMember(synth::synth_preset_names()))
      ->type_name("NAME");
  cmd->add_flag("--json", state->json, "Print a JSON summary on stdout");
  state->flags.add(cmd, state->params, "Corpus");
  state->flags.add_config_option(cmd);
  cmd->callback([state] {
    // The flags are bound to state->params: assign the preset in place, then apply them.
    state->params = synth::synth_preset(state->preset);
    state->flags.apply();
    const auto start = std::chrono::steady_clock::now();
    Index next_report = 0;
    auto progress = [&](Index done, Index total) {
      // About ten lines for a large corpus, none for a handful of takes.
      if (total < 50 || (done < next_report && done < total)) return;
      next_report = done + total / 10;
      std::cerr << "fetrans synth: " << done << "/" << total << " takes\n";
    };
    const Corpus corpus = synth::write_synth_corpus(state->out, state->params, progress);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "fetrans synth: wrote " << corpus.takes.size() << " takes to " << state->out
              << " in " << seconds << " s; noise floor "
              << corpus.metadata["noise_floor_mm"].get<double>() << " mm RMS\n";
    if (state->json)
      print_json({{"folder", state->out}, {"takes", corpus.takes.size()}, {"seconds", seconds},
                  {"noise_floor_mm", corpus.metadata["noise_floor_mm"]}, {"params", corpus.metadata["params"]}});
  });
}

}  // namespace fetrans::cli
