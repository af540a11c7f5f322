#pragma once
/// @file prepare.hpp
/// From a corpus to aligned training pairs: read each (neutral, emotional) take pair, fill gaps
/// and stabilise both to one reference neutral frame, then time-align the emotional take to its
/// neutral twin (phoneme warp through the label files, or DTW where labels are missing or do
/// not match) and resample it on the neutral frames.

#include <functional>
#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/preprocess/dtw.hpp"
#include "fetrans/preprocess/phoneme_warp.hpp"
#include "fetrans/preprocess/pipeline.hpp"
#include "fetrans/transfer/aligned_pair.hpp"

namespace fetrans {

enum class AlignMethod {
  Auto,    ///< phoneme warp when both takes have matching labels, else DTW
  Labels,  ///< phoneme warp only; a pair without usable labels is an error
  Dtw      ///< DTW of the stabilised markers only
};

struct AlignParams {
  AlignMethod method;
  PhonemeWarpParams warp;
  DtwParams dtw;
  FETRANS_PARAMS(AlignParams)
  template <class V>
  void visit(V&& v) {
    v(param("align", method, AlignMethod::Auto)
          .choices({{"auto", AlignMethod::Auto}, {"labels", AlignMethod::Labels}, {"dtw", AlignMethod::Dtw}})
          .help("time alignment of each emotional take to its neutral twin"));
    warp.visit(v);
    dtw.visit(v);
  }
};

/// Pairs ready for training or evaluation, and the two sides' pipelines with their stabilisers
/// fitted on the reference neutral take (their feature stages are fitted later).
struct PreparedPairs {
  Pipeline input_side;
  Pipeline output_side;
  std::vector<AlignedPair> pairs;
  /// One line per pair saying how it was aligned ("s01_003: labels", "s01_004: dtw (no label
  /// file for s01_004_happy)").
  std::vector<std::string> alignment;
  /// Per pair, for each neutral frame the (fractional) emotional frame aligned to it.
  std::vector<VectorXd> time_maps;
  /// Pairs left out, one line each with the reason (a gap longer than max_gap, labels that do
  /// not fit the motion, ...): a corpus with a few damaged takes still trains.
  std::vector<std::string> skipped;
  std::string reference_take;  ///< id of the neutral take the stabilisers use
};

/// (done, total) after each pair.
using PrepareProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Prepares every (from, to) pair of the corpus (io/corpus.hpp's pairs()). The reference is the
/// first `from` take. A pair whose takes cannot be used (the readers' and stages' errors, which
/// name the take) is skipped and listed in `skipped`; InvalidArgument when the corpus has no
/// such pair or none could be used (with the first reason), and the reference take's errors.
PreparedPairs prepare_pairs(const Corpus& corpus, const std::string& from, const std::string& to,
                            const PipelineParams& pipeline_params, const AlignParams& align_params,
                            const PrepareProgress& progress = {});

/// The corpus without the held-out sentences, for training that leaves takes to test on. Each id
/// is a take id ("spk0_sen000_neutral"), the start of take ids before an underscore
/// ("spk0_sen000", as file names begin) or a pair id (speaker_sentence as in PreparedPairs);
/// each removes every take (every emotion) of the speaker and sentence of the takes it matches.
/// InvalidArgument naming the id when it matches no take.
Corpus hold_out(const Corpus& corpus, const std::vector<std::string>& ids);

/// For each frame of `neutral`, the (fractional) frame of `emotional` aligned to it, exactly as
/// prepare_pairs() aligns a pair: the phoneme warp when both tracks are given and the method is
/// not dtw, else DTW of each clip minus its mean pose. Both clips stabilised (the same
/// reference). `how` receives "labels", "dtw" or "dtw (<why the labels were not used>)".
/// With method labels, InvalidArgument when the tracks are missing or do not fit.
/// @return  #neutral frames
VectorXd align_time_map(const MotionClip& neutral, const MotionClip& emotional, const PhonemeTrack* neutral_phones,
                        const PhonemeTrack* emotional_phones, const AlignParams& params, std::string& how);

/// The stabilisation roles of a corpus's marker set: its stabilisation markers.
MarkerRoles marker_roles(const MarkerSet& marker_set);

}  // namespace fetrans
