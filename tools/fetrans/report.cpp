// fetrans report: the HTML preview of one transfer (player, error curve, phones).
#include <iostream>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/report/transfer_report.hpp"
#include "param_flags.hpp"

namespace fetrans::cli {

void setup_report(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report", "Write a self-contained HTML preview of a transfer: the neutral input, the generated output "
                "and the true emotional take moving side by side, with the error over time");
  struct State {
    std::string model, input, labels, truth, truth_labels, out;
    TransferOptions options;
    ParamFlags flags;
    bool force = false;
    bool json = false;
  };
  auto state = std::make_shared<State>();
  cmd->add_option("--model", state->model, "Model file from fetrans train")->required()->type_name("FILE");
  cmd->add_option("--input", state->input, "The neutral take (.c3d, .trc, .csv)")->required()->type_name("TAKE");
  cmd->add_option("--labels", state->labels, "The input's phone labels (.TextGrid, .lab), shown under the curve")
      ->type_name("FILE");
  cmd->add_option("--truth", state->truth,
                  "The true emotional take of the same sentence; aligned to the input as training aligns "
                  "pairs (phone labels when both label files are given, else DTW)")
      ->type_name("TAKE");
  cmd->add_option("--truth-labels", state->truth_labels, "The truth's phone labels, for the alignment")
      ->type_name("FILE");
  cmd->add_option("--out", state->out, "The HTML file to write")->required()->type_name("FILE.html");
  cmd->add_flag("--force", state->force, "Overwrite the output if it exists (never an input)");
  cmd->add_flag("--json", state->json, "Print a JSON summary on stdout (and the error against --truth)");
  state->flags.add(cmd, state->options, "Transfer");
  cmd->callback([state] {
    state->flags.apply();
    if (state->options.keep_head_motion)
      throw InvalidArgument("--keep-head-motion: the report shows the clips head-fixed, so that they can be compared");
    if (!state->truth_labels.empty() && state->truth.empty())
      throw InvalidArgument("--truth-labels: given without --truth");
    std::vector<std::string> inputs{state->model, state->input};
    for (const auto* path : {&state->labels, &state->truth, &state->truth_labels})
      if (!path->empty()) inputs.push_back(*path);
    check_output_path(state->out, state->force, "--out", inputs);
    const TransferModel model = TransferModel::load(state->model);
    const MotionClip take = read_motion(state->input);
    std::optional<PhonemeTrack> labels, truth_labels;
    std::optional<MotionClip> truth;
    if (!state->labels.empty()) labels = read_phones(state->labels);
    if (!state->truth.empty()) truth = read_motion(state->truth);
    if (!state->truth_labels.empty()) truth_labels = read_phones(state->truth_labels);
    TransferReportData data = prepare_transfer_report(model, take, labels, truth, truth_labels, state->options);
    data.details["model file"] = state->model;
    write_transfer_report(state->out, data);
    std::cerr << "fetrans report: wrote " << state->out << " (" << data.input.frames() << " frames, "
              << model.from() << " -> " << model.to();
    nlohmann::ordered_json summary{{"report", state->out}, {"model_file", state->model}, {"input", state->input},
                                   {"frames", data.input.frames()}, {"from", model.from()}, {"to", model.to()},
                                   {"intensity", state->options.intensity}, {"seed", state->options.seed}};
    if (data.truth) {
      summary["truth"] = state->truth;
      summary["truth_alignment"] = data.details["truth alignment"];
      summary["rms_error_mm"] = data.overall_error();
      std::cerr << ", truth aligned by " << data.details["truth alignment"].get<std::string>() << ", RMS error "
                << data.overall_error() << " mm";
    }
    std::cerr << ")\n";
    if (state->json) print_json(summary);
  });
}

}  // namespace fetrans::cli
