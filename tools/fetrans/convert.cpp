// fetrans convert: a take from one motion format to another (by extension).
#include <iostream>

#include "commands.hpp"
#include "common.hpp"
#include "fetrans/io/motion_io.hpp"

namespace fetrans::cli {

void setup_convert(CLI::App& app) {
  auto* cmd = app.add_subcommand("convert", "Convert a take between C3D, TRC and CSV (format by extension)");
  struct State {
    std::string in, out;
    bool force = false;
    bool json = false;
  };
  auto state = std::make_shared<State>();
  cmd->add_option("input", state->in, "Take to read")->required()->type_name("IN");
  cmd->add_option("output", state->out, "Take to write")->required()->type_name("OUT");
  cmd->add_flag("--force", state->force, "Overwrite OUT if it exists");
  cmd->add_flag("--json", state->json, "Print a JSON summary on stdout");
  cmd->callback([state] {
    check_output_path(state->out, state->force, "OUT", {state->in});
    const MotionClip clip = read_motion(state->in);
    write_motion(state->out, clip);
    std::cerr << "fetrans convert: " << state->in << " -> " << state->out << " (" << clip.markers()
              << " markers, " << clip.frames() << " frames)\n";
    if (state->json)
      print_json({{"input", state->in}, {"output", state->out}, {"markers", clip.markers()},
                  {"frames", clip.frames()}, {"fps", clip.fps}, {"gap_cells", clip.gap_count()}});
  });
}

}  // namespace fetrans::cli
