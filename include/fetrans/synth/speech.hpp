#pragma once
/// @file speech.hpp
/// Speech articulation: the phones of an utterance with their durations, viseme-class targets
/// and coarticulation by dominance functions (Cohen and Massaro, "Modeling coarticulation in
/// synthetic visual speech", 1993), giving smooth control curves at the capture rate.

#include <cstdint>
#include <string>
#include <vector>

#include "fetrans/core/types.hpp"
#include "fetrans/synth/controls.hpp"
#include "fetrans/synth/face.hpp"
#include "fetrans/synth/phonetics.hpp"

namespace fetrans::synth {

/// One segment of an utterance: a phone (ARPAbet with stress digit) or a silence ("").
struct Segment {
  std::string phone;      ///< "" for silence
  int word = -1;          ///< index of the word in the sentence, -1 for silence
  bool stressed = false;  ///< primary-stressed vowel of a content word
  bool reduced = false;   ///< unstressed vowel, or any vowel of a function word
};

/// The segments of a sentence (leading and trailing silence, short pauses between some words),
/// shared by all takes of the sentence. Pause positions come from (seed, sentence).
std::vector<Segment> utterance_segments(const Sentence& sentence, std::uint64_t seed);

/// Neutral durations (seconds) of the segments for one speaker: the class means, lengthened
/// when stressed, shortened when reduced, log-normal variation per segment, the speaker's rate.
VectorXd neutral_durations(const std::vector<Segment>& segments, const SpeakerStyle& style,
                           std::uint64_t seed, int speaker, int sentence);

/// How widely an utterance is articulated.
struct ArticulationGain {
  double jaw = 1.0;  ///< multiplies the jaw targets
  double lips = 1.0; ///< multiplies rounding, protrusion, spread and the lip raisers
};

/// Articulatory control curves by dominance-weighted blending of viseme targets.
/// @param segments   the utterance
/// @param durations  #segments, seconds
/// @param fps        frame rate; frame f is at time f / fps
/// @param frames     number of frames to produce
/// @return           #frames × kControlCount (only the speech controls are non-zero)
MatrixXd articulation_curves(const std::vector<Segment>& segments, const VectorXd& durations,
                             double fps, Index frames, const ArticulationGain& gain);

/// Segment boundaries (#segments + 1, seconds, from 0) of the given durations.
VectorXd segment_boundaries(const VectorXd& durations);

}  // namespace fetrans::synth
