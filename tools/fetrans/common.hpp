#pragma once
// Pieces several subcommands share: the corpus and emotion-pair options, output-file safety,
// training progress lines.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>
#include <utility>

#include "fetrans/io/corpus.hpp"
#include "fetrans/model/cd_trainer.hpp"
#include "fetrans/transfer/prepare.hpp"

namespace fetrans::cli {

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
