// The fetrans command-line tool: parses the command line, runs one subcommand, and turns
// errors into one line on stderr and an exit code (2 bad usage, 3 numerical failure, 130
// interrupted, 1 other). With --json, stdout always holds exactly one JSON document: the
// command's summary, or {"error": {"message": ..., "exit_code": ...}} when it failed first.
#include <cstring>
#include <iostream>

#include "commands.hpp"
#include "common.hpp"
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
  fetrans::cli::setup_report(app);

  bool json = false;
  for (int i = 1; i < argc; ++i) json = json || std::strcmp(argv[i], "--json") == 0;
  const auto fail = [json](const std::string& message, int code) {
    std::cerr << "fetrans: error: " << message << "\n";
    if (json && !fetrans::cli::json_printed())
      fetrans::cli::print_json({{"error", {{"message", message}, {"exit_code", code}}}});
    return code;
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what(), 2);
  } catch (const fetrans::cli::Interrupted& e) {
    return fail(e.what(), 130);
  } catch (const std::exception& e) {
    return fail(e.what(), fetrans::exit_code(e));
  }
  return 0;
}
