// The fetrans command-line tool: parses the command line, runs one subcommand, and turns
// errors into one line on stderr and an exit code (2 bad usage, 3 numerical failure, 1 other).
#include <iostream>

#include "commands.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fetrans: emotional facial expression transfer for marker motion capture"};
  app.set_version_flag("--version", std::string("fetrans ") + fetrans::version());
  app.require_subcommand(1);
  fetrans::cli::setup_info(app);
  fetrans::cli::setup_synth(app);
  fetrans::cli::setup_train(app);
  fetrans::cli::setup_transfer(app);
  fetrans::cli::setup_evaluate(app);
  fetrans::cli::setup_inspect(app);
  fetrans::cli::setup_convert(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fetrans: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fetrans: error: " << e.what() << "\n";
    return fetrans::exit_code(e);
  }
  return 0;
}
