#include "common.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <sstream>
#include <filesystem>
#include <iostream>

#include "fetrans/core/errors.hpp"
#include "fetrans/synth/corpus_writer.hpp"

namespace fetrans::cli {

namespace fs = std::filesystem;

void CorpusOptions::add_to(CLI::App* cmd) {
  cmd->add_option("--corpus", corpus,
                  "Corpus folder (corpus.json, or takes named speaker_sentence_emotion.c3d); "
                  "default: the embedded synthetic corpus, generated once into the cache")
      ->type_name("DIR");
  cmd->add_option("--pair", pair, "The emotions to map from and to [default: neutral,happy]")
      ->type_name("FROM,TO");
}

Corpus CorpusOptions::load() const {
  return load_corpus(corpus.empty() ? synth::default_corpus_dir(1, &log()) : corpus);
}

std::pair<std::string, std::string> CorpusOptions::emotions() const {
  const auto comma = pair.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == pair.size() ||
      pair.find(',', comma + 1) != std::string::npos)
    throw InvalidArgument("--pair: expected two emotions such as neutral,happy, got '" + pair + "'");
  return {pair.substr(0, comma), pair.substr(comma + 1)};
}

PairTargets CorpusOptions::targets() const {
  PairTargets out;
  std::vector<std::string> parts;
  std::stringstream in(pair);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  const bool malformed = parts.size() < 2 || pair.back() == ',' ||
                         std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); });
  if (malformed)
    throw InvalidArgument("--pair: expected FROM,TO (e.g. neutral,happy), a list neutral,happy,sad or neutral,all, got '" +
                          pair + "'");
  out.from = parts.front();
  if (parts.size() == 2 && parts[1] == "all") {
    out.bank = out.all = true;
    return out;
  }
  out.to.assign(parts.begin() + 1, parts.end());
  out.bank = out.to.size() > 1;
  for (std::size_t i = 0; i < out.to.size(); ++i)
    if (out.to[i] == out.from || std::count(out.to.begin(), out.to.end(), out.to[i]) > 1 || out.to[i] == "all")
      throw InvalidArgument("--pair: '" + out.to[i] + "' " +
                            (out.to[i] == "all" ? std::string("stands alone after FROM (FROM,all)")
                                                : "is listed twice or is FROM") + " in '" + pair + "'");
  return out;
}

void CorpusOptions::resolve(PairTargets& targets, const Corpus& corpus) {
  if (!targets.all) return;
  targets.to.clear();
  for (const auto& take : corpus.takes)
    if (take.emotion != targets.from && std::find(targets.to.begin(), targets.to.end(), take.emotion) == targets.to.end())
      targets.to.push_back(take.emotion);
  if (targets.to.empty())
    throw InvalidArgument("--pair: the corpus in '" + corpus.root + "' has no emotion but " + targets.from);
}

namespace {
bool quiet_mode = false;
bool json_document_printed = false;
std::atomic<bool> interrupted{false};
std::atomic<int> interrupt_signal{0};
using Handler = void (*)(int);
Handler previous_int = SIG_DFL, previous_term = SIG_DFL;

extern "C" void on_interrupt(int signal) {
  interrupt_signal = signal;
  interrupted = true;
}
}  // namespace

std::ostream& log() {
  static std::ostream nowhere(nullptr);  // no buffer: every write is dropped
  return quiet_mode ? nowhere : std::cerr;
}

void set_quiet(bool quiet) { quiet_mode = quiet; }

void print_json(const nlohmann::ordered_json& document) {
  std::cout << document.dump() << "\n" << std::flush;
  json_document_printed = true;
}

bool json_printed() { return json_document_printed; }

InterruptGuard::InterruptGuard() {
  interrupted = false;
  interrupt_signal = 0;
  previous_int = std::signal(SIGINT, on_interrupt);
  previous_term = std::signal(SIGTERM, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
}

const std::atomic<bool>& InterruptGuard::flag() { return interrupted; }
int InterruptGuard::signal_number() { return interrupt_signal; }

void check_output_path(const std::string& path, bool force, const std::string& flag,
                       const std::vector<std::string>& inputs) {
  std::error_code ec;
  for (const auto& input : inputs)
    if (fs::exists(path, ec) && fs::equivalent(path, input, ec))
      throw InvalidArgument(flag + ": '" + path + "' is one of the inputs; refusing to overwrite it");
  if (!force && fs::exists(path, ec))
    throw InvalidArgument(flag + ": '" + path + "' exists; refusing to overwrite it (use --force)");
}

void report_prepared(std::ostream& out, const PreparedPairs& prepared, const std::string& label) {
  std::size_t by_labels = 0;
  for (const auto& line : prepared.alignment) by_labels += line.find(": labels") != std::string::npos;
  out << label << ": " << prepared.pairs.size() << " pairs (" << by_labels << " aligned by their labels, "
      << prepared.pairs.size() - by_labels << " by DTW), " << prepared.skipped.size() << " skipped\n";
  for (std::size_t i = 0; i < prepared.skipped.size() && i < 10; ++i)
    out << label << ": skipped " << prepared.skipped[i] << "\n";
  if (prepared.skipped.size() > 10) out << label << ": ... and " << prepared.skipped.size() - 10 << " more\n";
}

ProgressCallback training_progress(std::ostream& out, const std::string& label) {
  return [&out, label](const TrainingProgress& p) {
    const int every = std::max(1, p.epochs / 10);
    if (p.epoch % every == 0 || p.epoch == p.epochs || p.epoch == 1) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s: epoch %d/%d  reconstruction %.4f  validation RMS %.4f  %.1f s (ETA %.0f s)\n",
                    label.c_str(), p.epoch, p.epochs, p.reconstruction_error, p.validation_rms,
                    p.elapsed_seconds, p.eta_seconds);
      out << line << std::flush;
    }
    return true;
  };
}

}  // namespace fetrans::cli
