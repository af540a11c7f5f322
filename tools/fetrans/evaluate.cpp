// fetrans evaluate: the paper's protocol on a corpus (Tables I and II) for any set of models.
#include <iostream>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/eval/tables.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/report/evaluation_report.hpp"
#include "model_options.hpp"

namespace fetrans::cli {

void setup_evaluate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate", "Compare models by the paper's protocol: RMS marker error over random splits (Table I) "
                  "and under test-time noise (Table II)");
  struct State {
    CorpusOptions corpus;
    ModelOptions options;
    SplitParams splits;
    EvalParams eval;
    std::string models = "lr,ar,mlp,iotrbm,copy_input,zero_velocity";
    std::string out_json, out_csv, out_markdown, out_report;
    bool force = false;
    bool json = false;
  };
  auto state = std::make_shared<State>();
  state->corpus.add_to(cmd);
  cmd->add_option("--models", state->models,
                  "Comma-separated models to compare [default: lr,ar,mlp,iotrbm,copy_input,zero_velocity]")
      ->type_name("KINDS");
  cmd->add_option("--out", state->out_json, "Write every result as JSON")->type_name("FILE.json");
  cmd->add_option("--csv", state->out_csv, "Write one row per condition, model and split")->type_name("FILE.csv");
  cmd->add_option("--markdown", state->out_markdown, "Write the tables as Markdown")->type_name("FILE.md");
  cmd->add_option("--report", state->out_report, "Write an HTML report: the tables, a bar chart, the configuration")
      ->type_name("FILE.html");
  cmd->add_flag("--force", state->force, "Overwrite output files that exist");
  cmd->add_flag("--json", state->json, "Print the JSON results on stdout instead of the tables");
  state->options.flags.add(cmd, state->splits, "Splits");
  state->options.flags.add(cmd, state->eval, "Protocol");
  state->options.add_to(cmd);
  cmd->callback([state] {
    state->options.apply();
    const auto [from, to] = state->corpus.emotions();
    for (const auto& [path, flag] : {std::pair{state->out_json, "--out"}, {state->out_csv, "--csv"},
                                     {state->out_markdown, "--markdown"}, {state->out_report, "--report"}})
      if (!path.empty()) check_output_path(path, state->force, flag);
    const auto entries = model_entries(state->models, state->options.models);
    const Corpus corpus = state->corpus.load();
    std::cerr << "fetrans evaluate: preparing the (" << from << ", " << to << ") pairs of " << corpus.root << "\n";
    const PreparedPairs prepared = prepare_pairs(corpus, from, to, state->options.pipeline, state->options.align);
    report_prepared(std::cerr, prepared, "fetrans evaluate");
    const auto progress = [](const std::string& message) { std::cerr << "fetrans evaluate: " << message << "\n"; };
    const EvalResult result = evaluate(prepared.pairs, prepared.input_side, prepared.output_side, entries,
                                       state->splits, state->eval, progress);

    nlohmann::ordered_json j = results_to_json(result);
    j["corpus"] = corpus.root;
    j["pair"] = {from, to};
    j["pairs"] = prepared.pairs.size();
    j["parameters"] = state->options.effective();
    std::size_t by_labels = 0;
    for (const auto& line : prepared.alignment) by_labels += line.find(": labels") != std::string::npos;
    j["aligned_by_labels"] = by_labels;
    j["skipped"] = prepared.skipped;
    std::string markdown = "## Table I: RMS marker error (mm), " + from + " -> " + to + ", " +
                           std::to_string(prepared.pairs.size()) + " pairs\n\n" + table_one_markdown(result);
    const std::string two = table_two_markdown(result);
    if (!two.empty()) markdown += "\n## Table II: RMS marker error (mm) under test-time noise\n\n" + two;
    if (!state->out_json.empty()) write_file_atomically(state->out_json, j.dump(2) + "\n");
    if (!state->out_csv.empty()) write_file_atomically(state->out_csv, results_csv(result));
    if (!state->out_markdown.empty()) write_file_atomically(state->out_markdown, markdown);
    if (!state->out_report.empty())
      write_evaluation_report(state->out_report, result,
                              {{"corpus", corpus.root}, {"pair", {from, to}}, {"pairs", prepared.pairs.size()},
                               {"models", state->models}, {"parameters", j["parameters"]}},
                              "fetrans evaluate: " + from + " -> " + to);
    std::cout << (state->json ? j.dump(2) + "\n" : markdown);
  });
}

}  // namespace fetrans::cli
