#pragma once
/// @file corpus_writer.hpp
/// Writing a generated corpus folder (docs/CORPUS.md): corpus.json and markerset.json, one
/// motion file per take (C3D, TRC or CSV), one TextGrid per take (words and phones, as a forced
/// aligner writes them) and one ground-truth JSON per take under truth/. Also the main job's
/// embedded default corpus, generated once into a cache folder and reused.

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "fetrans/io/corpus.hpp"
#include "fetrans/synth/generator.hpp"

namespace fetrans::synth {

/// Called as takes are written: (takes written so far, total). May be called from any thread,
/// one call at a time.
using SynthProgress = std::function<void(Index done, Index total)>;

/// The marker set of generated corpora: names in file order, the groups (stable first) and the
/// stable markers as the stabilisation set.
MarkerSet synth_marker_set();

/// The ground truth of a take as written to truth/<id>.json: format and version, the neutral
/// twin, the head pose per frame (world = R · head + T, R from the unit quaternion w, x, y, z;
/// T in mm), the true phone and word times, the time map to the twin (knots and per frame),
/// and the take's noise floor.
nlohmann::ordered_json truth_to_json(const SynthTake& take);

/// Generates the corpus of `params` into `dir`, in parallel over takes, and returns its
/// manifest (root set to dir). `dir` must be absent, empty, or hold a corpus (a corpus.json,
/// which is replaced as a whole); anything else is refused with IoError before anything is
/// written, so no user data is overwritten. The corpus is written into a temporary folder
/// beside `dir` and renamed into place at the end, so an interrupted run leaves no half
/// corpus. InvalidArgument for dims 2 with a C3D or TRC format (2D takes go to CSV).
Corpus write_synth_corpus(const std::string& dir, const SynthParams& params,
                          const SynthProgress& progress = {});

/// The folder of the embedded default corpus: $XDG_CACHE_HOME/fetrans/corpus-v<generator
/// version>-<seed> (~/.cache/... without XDG_CACHE_HOME). Generated with the default preset
/// and this seed when missing (see write_synth_corpus: never half a corpus), reused otherwise;
/// one line on `log` says which.
std::string default_corpus_dir(std::int64_t seed = 1, std::ostream* log = nullptr);

}  // namespace fetrans::synth
