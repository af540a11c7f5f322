// fetrans transfer: apply a trained model (or one of a model bank) to new neutral takes, and
// measure the output against the true emotional take when one is given.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/transfer/model_bank.hpp"
#include "fetrans/transfer/truth.hpp"
#include "param_flags.hpp"

namespace fetrans::cli {

namespace fs = std::filesystem;

namespace {

// Inputs given as files or folders: the motion files in each folder, in name order.
std::vector<std::string> expand_inputs(const std::vector<std::string>& given) {
  std::vector<std::string> files;
  for (const auto& path : given) {
    if (!fs::is_directory(path)) {
      files.push_back(path);
      continue;
    }
    std::vector<std::string> in_folder;
    for (const auto& entry : fs::directory_iterator(path)) {
      std::string ext = entry.path().extension().string();
      for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (entry.is_regular_file() && (ext == ".c3d" || ext == ".trc" || ext == ".csv"))
        in_folder.push_back(entry.path().string());
    }
    if (in_folder.empty()) throw InvalidArgument("--input: folder '" + path + "' has no .c3d, .trc or .csv takes");
    std::sort(in_folder.begin(), in_folder.end());
    files.insert(files.end(), in_folder.begin(), in_folder.end());
  }
  return files;
}

std::optional<PhonemeTrack> read_optional_phones(const std::string& path) {
  if (path.empty()) return std::nullopt;
  return read_phones(path);
}

}  // namespace

void setup_transfer(CLI::App& app) {
  auto* cmd = app.add_subcommand("transfer", "Turn neutral takes into emotional ones with a trained model");
  struct State {
    std::string model, emotion;
    std::vector<std::string> inputs;
    std::string out, out_dir;
    std::string truth, labels, truth_labels;
    TransferOptions options;
    ParamFlags flags;
    bool force = false;
    bool json = false;
  };
  auto state = std::make_shared<State>();
  cmd->add_option("--model", state->model, "Model or model bank file from fetrans train")->required()->type_name("FILE");
  cmd->add_option("--emotion", state->emotion,
                  "The bank's model to use (the target emotion); may be left out for a single model")
      ->type_name("NAME");
  cmd->add_option("--input", state->inputs, "Neutral takes (.c3d, .trc, .csv) or folders of them")
      ->required()
      ->type_name("TAKE");
  auto* out = cmd->add_option("--out", state->out, "Output take for a single input; format by extension")
                  ->type_name("FILE");
  cmd->add_option("--out-dir", state->out_dir,
                  "Folder for the outputs of several inputs, named <input stem>_<emotion><ext>")
      ->type_name("DIR")
      ->excludes(out);
  cmd->add_option("--truth", state->truth,
                  "The true emotional take of the input's sentence (one input): prints the RMS marker error (mm) "
                  "of the output against it, both head-fixed, the truth time-aligned as training pairs are")
      ->type_name("TAKE");
  cmd->add_option("--labels", state->labels, "The input's phone labels (.TextGrid, .lab), to align --truth by")
      ->type_name("FILE");
  cmd->add_option("--truth-labels", state->truth_labels, "The --truth take's phone labels")->type_name("FILE");
  state->flags.add(cmd, state->options, "Transfer");
  cmd->add_flag("--force", state->force, "Overwrite outputs that exist (never the inputs)");
  cmd->add_flag_callback("--quiet", [] { set_quiet(true); }, "No progress or information lines on stderr (errors still)");
  cmd->add_flag("--json", state->json, "Print a JSON summary on stdout (each take, and the error against --truth)");
  cmd->callback([state] {
    State& s = *state;
    s.flags.apply();
    const auto inputs = expand_inputs(s.inputs);
    if (s.out_dir.empty() && s.out.empty()) throw InvalidArgument("--out or --out-dir: one is needed");
    if (s.out_dir.empty() && inputs.size() > 1)
      throw InvalidArgument("--out: names one output but " + std::to_string(inputs.size()) +
                            " inputs were given; use --out-dir");
    if (!s.truth.empty() && inputs.size() != 1)
      throw InvalidArgument("--truth: compares one input with its truth, but " + std::to_string(inputs.size()) +
                            " inputs were given");
    if ((!s.labels.empty() || !s.truth_labels.empty()) && s.truth.empty())
      throw InvalidArgument(std::string(s.labels.empty() ? "--truth-labels" : "--labels") +
                            ": only used to align --truth, which is not given");
    const ModelBank bank = ModelBank::load(s.model);
    const TransferModel& model = [&]() -> const TransferModel& {
      try {
        return bank.select(s.emotion);
      } catch (const InvalidArgument& e) {
        throw InvalidArgument("--emotion: " + s.model + ": " + e.what());
      }
    }();
    std::vector<std::string> outputs;
    std::vector<std::string> protected_paths = inputs;
    for (const auto& path : {s.truth, s.labels, s.truth_labels, s.model})
      if (!path.empty()) protected_paths.push_back(path);
    for (const auto& input : inputs) {
      const fs::path in(input);
      outputs.push_back(s.out_dir.empty()
                            ? s.out
                            : (fs::path(s.out_dir) / (in.stem().string() + "_" + model.to() + in.extension().string())).string());
      check_output_path(outputs.back(), s.force, s.out_dir.empty() ? "--out" : "--out-dir", protected_paths);
      if (std::count(outputs.begin(), outputs.end(), outputs.back()) > 1)
        throw InvalidArgument("--out-dir: two inputs would both be written to '" + outputs.back() +
                              "' (same file name in different folders)");
    }
    // Read everything the comparison needs before writing anything.
    std::optional<MotionClip> truth;
    if (!s.truth.empty()) truth = read_motion(s.truth);
    const auto labels = read_optional_phones(s.labels);
    const auto truth_labels = read_optional_phones(s.truth_labels);
    if (!s.out_dir.empty()) fs::create_directories(s.out_dir);

    nlohmann::ordered_json summary{{"model_file", s.model}, {"from", model.from()}, {"to", model.to()},
                                   {"intensity", s.options.intensity}, {"seed", s.options.seed},
                                   {"keep_head_motion", s.options.keep_head_motion}};
    nlohmann::ordered_json takes = nlohmann::ordered_json::array();
    int failures = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      nlohmann::ordered_json take_summary{{"input", inputs[i]}, {"output", outputs[i]}};
      try {
        const MotionClip take = read_motion(inputs[i]);
        HeadFixedTransfer fixed = model.transfer_head_fixed(take, s.options);
        std::optional<TruthComparison> comparison, unchanged;
        if (truth) {
          const PhonemeTrack* input_phones = labels ? &*labels : nullptr;
          const PhonemeTrack* truth_phones = truth_labels ? &*truth_labels : nullptr;
          comparison = compare_with_truth(model, fixed, *truth, input_phones, truth_phones);
          // For scale: how far the (stabilised) neutral input itself is from the truth.
          HeadFixedTransfer input_as_output{fixed.input, fixed.input, {}};
          unchanged = compare_with_truth(model, input_as_output, *truth, input_phones, truth_phones);
        }
        write_motion(outputs[i], TransferModel::output_take(std::move(fixed), take, s.options.keep_head_motion));
        take_summary["frames"] = take.frames();
        log() << "fetrans transfer: " << inputs[i] << " -> " << outputs[i] << " (" << take.frames()
                  << " frames, " << model.from() << " -> " << model.to() << ")\n";
        if (comparison) {
          take_summary["truth"] = s.truth;
          take_summary["rms_error_mm"] = comparison->rms_mm;
          take_summary["input_rms_error_mm"] = unchanged->rms_mm;
          take_summary["truth_alignment"] = comparison->alignment;
          char line[160];
          std::snprintf(line, sizeof line, "%.3f mm over %lld frames (the neutral input: %.3f mm)", comparison->rms_mm,
                        static_cast<long long>(take.frames()), unchanged->rms_mm);
          if (!s.json)
            std::cout << "RMS marker error against the truth " << s.truth << ": " << line
                      << " (both head-fixed; truth aligned by " << comparison->alignment << "; intensity "
                      << s.options.intensity << ")\n";
        }
      } catch (const Error& e) {
        // One bad take in a batch is reported and the others still go through.
        if (inputs.size() == 1) throw;
        std::cerr << "fetrans transfer: error: " << e.what() << "\n";
        take_summary["error"] = e.what();
        ++failures;
      }
      takes.push_back(std::move(take_summary));
    }
    summary["takes"] = takes;
    summary["failed"] = failures;
    if (s.json) print_json(summary);
    if (failures > 0)
      throw Error(std::to_string(failures) + " of " + std::to_string(inputs.size()) + " takes failed");
  });
}

}  // namespace fetrans::cli
