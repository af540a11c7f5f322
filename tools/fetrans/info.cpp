// fetrans info: what this build is (version, OpenMP, threads), as text or JSON.
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/core/version.hpp"

namespace fetrans::cli {

void setup_info(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Show the version and build options of this fetrans");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print the information as one JSON object");
  cmd->callback([json] {
    nlohmann::ordered_json info;
    info["version"] = version();
    info["openmp"] = has_openmp();
    info["threads"] = available_threads();
    info["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." +
                    std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
    if (*json) {
      print_json(info);
      return;
    }
    std::cout << "fetrans " << version() << "\n"
              << "  OpenMP:  " << (has_openmp() ? "yes" : "no") << "\n"
              << "  threads: " << available_threads() << " available\n"
              << "  Eigen:   " << info["eigen"].get<std::string>() << "\n";
  });
}

}  // namespace fetrans::cli
