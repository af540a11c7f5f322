// fetrans transfer: apply a trained model to new neutral takes.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/transfer/transfer_model.hpp"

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

}  // namespace

void setup_transfer(CLI::App& app) {
  auto* cmd = app.add_subcommand("transfer", "Turn neutral takes into emotional ones with a trained model");
  struct State {
    std::string model;
    std::vector<std::string> inputs;
    std::string out, out_dir;
    bool keep_head_motion = false;
    std::int64_t seed = 1;
    bool force = false;
  };
  auto state = std::make_shared<State>();
  cmd->add_option("--model", state->model, "Model file from fetrans train")->required()->type_name("FILE");
  cmd->add_option("--input", state->inputs, "Neutral takes (.c3d, .trc, .csv) or folders of them")
      ->required()
      ->type_name("TAKE");
  auto* out = cmd->add_option("--out", state->out, "Output take for a single input; format by extension")
                  ->type_name("FILE");
  cmd->add_option("--out-dir", state->out_dir,
                  "Folder for the outputs of several inputs, named <input stem>_<emotion><ext>")
      ->type_name("DIR")
      ->excludes(out);
  cmd->add_flag("--keep-head-motion", state->keep_head_motion,
                "Put each input's head motion back on its output (default: head-fixed output)");
  cmd->add_option("--seed", state->seed, "Seed of a stochastic model's generation [default: 1]")->type_name("INT");
  cmd->add_flag("--force", state->force, "Overwrite outputs that exist (never the inputs)");
  cmd->callback([state] {
    const auto inputs = expand_inputs(state->inputs);
    if (state->out_dir.empty() && state->out.empty()) throw InvalidArgument("--out or --out-dir: one is needed");
    if (state->out_dir.empty() && inputs.size() > 1)
      throw InvalidArgument("--out: names one output but " + std::to_string(inputs.size()) +
                            " inputs were given; use --out-dir");
    const TransferModel model = TransferModel::load(state->model);
    std::vector<std::string> outputs;
    for (const auto& input : inputs) {
      const fs::path in(input);
      outputs.push_back(state->out_dir.empty()
                            ? state->out
                            : (fs::path(state->out_dir) / (in.stem().string() + "_" + model.to() + in.extension().string())).string());
      check_output_path(outputs.back(), state->force, state->out_dir.empty() ? "--out" : "--out-dir", inputs);
      if (std::count(outputs.begin(), outputs.end(), outputs.back()) > 1)
        throw InvalidArgument("--out-dir: two inputs would both be written to '" + outputs.back() +
                              "' (same file name in different folders)");
    }
    if (!state->out_dir.empty()) fs::create_directories(state->out_dir);
    TransferOptions options;
    options.keep_head_motion = state->keep_head_motion;
    options.seed = static_cast<std::uint64_t>(state->seed);
    int failures = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      try {
        const MotionClip take = read_motion(inputs[i]);
        write_motion(outputs[i], model.transfer(take, options));
        std::cerr << "fetrans transfer: " << inputs[i] << " -> " << outputs[i] << " (" << take.frames()
                  << " frames, " << model.from() << " -> " << model.to() << ")\n";
      } catch (const Error& e) {
        // One bad take in a batch is reported and the others still go through.
        if (inputs.size() == 1) throw;
        std::cerr << "fetrans transfer: error: " << e.what() << "\n";
        ++failures;
      }
    }
    if (failures > 0)
      throw Error(std::to_string(failures) + " of " + std::to_string(inputs.size()) + " takes failed");
  });
}

}  // namespace fetrans::cli
