#pragma once
// The subcommands of the fetrans tool: each file defines setup_<name>, which adds the
// subcommand, its options and its callback to the application. All logic lives in the library.

#include <CLI/CLI.hpp>

namespace fetrans::cli {

void setup_info(CLI::App& app);
void setup_synth(CLI::App& app);
void setup_train(CLI::App& app);
void setup_transfer(CLI::App& app);
void setup_evaluate(CLI::App& app);
void setup_inspect(CLI::App& app);
void setup_convert(CLI::App& app);
void setup_report(CLI::App& app);

}  // namespace fetrans::cli
