// fetrans train: prepare the corpus's pairs, fit a model, save one model file.
#include <iostream>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/transfer/transfer_model.hpp"
#include "model_options.hpp"

namespace fetrans::cli {

void setup_train(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "Train a transfer model on a corpus's (from, to) pairs");
  struct State {
    CorpusOptions corpus;
    ModelOptions options;
    std::string kind = "iotrbm";
    std::string out;
    bool force = false;
    bool json = false;
  };
  auto state = std::make_shared<State>();
  state->corpus.add_to(cmd);
  cmd->add_option("--model", state->kind, "Model kind: iotrbm, lr, ar, mlp, copy_input, zero_velocity [default: iotrbm]")
      ->check(CLI::IsMember(model_kinds()))
      ->type_name("KIND");
  cmd->add_option("--out", state->out, "Model file to write [default: fetrans-FROM-TO-KIND.json]")
      ->type_name("FILE");
  cmd->add_flag("--force", state->force, "Overwrite --out if it exists");
  cmd->add_flag("--json", state->json, "Print a JSON summary on stdout");
  state->options.add_to(cmd);
  cmd->callback([state] {
    state->options.apply();
    const auto [from, to] = state->corpus.emotions();
    const std::string out = state->out.empty() ? "fetrans-" + from + "-" + to + "-" + state->kind + ".json" : state->out;
    check_output_path(out, state->force, "--out");
    const Corpus corpus = state->corpus.load();
    std::cerr << "fetrans train: preparing the (" << from << ", " << to << ") pairs of " << corpus.root << "\n";
    const PreparedPairs prepared = prepare_pairs(corpus, from, to, state->options.pipeline, state->options.align);
    report_prepared(std::cerr, prepared, "fetrans train");
    std::cerr << "fetrans train: fitting " << state->kind << " on " << prepared.pairs.size() << " pairs\n";
    TransferModel model = TransferModel::train(prepared, state->kind, state->options.models, from, to,
                                               training_progress(std::cerr, "fetrans train"));
    model.metadata()["corpus"] = corpus.root;
    model.metadata()["parameters"] = nlohmann::json::parse(state->options.effective().dump());
    model.save(out);
    nlohmann::ordered_json summary{{"model_file", out}, {"kind", state->kind}, {"from", from}, {"to", to},
                                   {"pairs", model.metadata()["pairs"]},
                                   {"frames", model.metadata()["frames"]},
                                   {"training_seconds", model.metadata()["training_seconds"]}};
    if (state->json) std::cout << summary.dump() << "\n";
    std::cerr << "fetrans train: wrote " << out << " (" << state->kind << ", " << prepared.pairs.size()
              << " pairs, " << model.metadata()["training_seconds"].get<double>() << " s)\n";
  });
}

}  // namespace fetrans::cli
