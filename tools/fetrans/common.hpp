#pragma once
// Pieces several subcommands share: the corpus and emotion-pair options, output-file safety,
// training progress lines.

#include <CLI/CLI.hpp>
#include <atomic>
#include <iosfwd>
#include <string>
#include <utility>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/transfer/prepare.hpp"

namespace fetrans::cli {

/// The emotions of `--pair FROM,TO[,TO...]` or `--pair FROM,all` for a corpus.
struct PairTargets {
  std::string from;
  std::vector<std::string> to;  ///< in the order given (for all: the corpus's order of first take)
  bool bank = false;            ///< several targets or `all`: one model per emotion in a bank file
  bool all = false;             ///< given as FROM,all
};

/// `--corpus DIR` and `--pair FROM,TO` (default neutral,happy) of train and evaluate.
struct CorpusOptions {
  std::string corpus;
  std::string pair = "neutral,happy";
  void add_to(CLI::App* cmd);
  /// The corpus folder given, or the embedded default corpus (generated once into the cache,
  /// saying so in one line on stderr).
  Corpus load() const;
  /// FROM and TO; InvalidArgument naming --pair unless it is two comma-separated emotions.
  std::pair<std::string, std::string> emotions() const;
  /// FROM and one or more targets (none yet for `all`: see resolve()). InvalidArgument naming
  /// --pair when it is not FROM,TO[,TO...] or FROM,all, or a target repeats.
  PairTargets targets() const;
  /// For FROM,all: every other emotion of the corpus, in the order of their first take.
  static void resolve(PairTargets& targets, const Corpus& corpus);
};

/// Where progress and information lines go: stderr, or nowhere after set_quiet(true) (--quiet).
/// Errors always go to stderr.
std::ostream& log();
void set_quiet(bool quiet);

/// Prints one JSON document on stdout (the only thing a --json command writes there) and
/// remembers it, so that an error after it adds no second document.
void print_json(const nlohmann::ordered_json& document);
bool json_printed();

/// Thrown when SIGINT or SIGTERM stopped the work: the process exits with 130.
class Interrupted : public Error {
 public:
  using Error::Error;
};

/// While alive, SIGINT and SIGTERM set flag() instead of ending the process (the previous
/// handlers come back on destruction). One at a time.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static const std::atomic<bool>& flag();
  /// The signal that set the flag (0 when none).
  static int signal_number();
};

/// Refuses to write over an existing file unless `force`: InvalidArgument naming the flag and
/// the path. Never lets an output replace one of the inputs, force or not.
void check_output_path(const std::string& path, bool force, const std::string& flag,
                       const std::vector<std::string>& inputs = {});

/// One line on how the pairs were aligned, and one per skipped pair (at most 10, then a count).
void report_prepared(std::ostream& out, const PreparedPairs& prepared, const std::string& label);

/// A progress callback that prints about ten lines per training run on `out`.
ProgressCallback training_progress(std::ostream& out, const std::string& label);

}  // namespace fetrans::cli
