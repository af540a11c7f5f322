#pragma once
/// @file emotion.hpp
/// The seven emotions and how each changes a performance: a tonic expression, articulation
/// amplitude with arousal, a non-additive interaction of expression and articulation, a
/// per-phone change of timing, and the rates of prosodic and spontaneous gestures.

#include <cstdint>
#include <string>
#include <vector>

#include "fetrans/core/types.hpp"
#include "fetrans/synth/controls.hpp"
#include "fetrans/synth/speech.hpp"

namespace fetrans::synth {

enum class Emotion { Neutral, Happy, Sad, Angry, Fear, Surprised, Disgusted };

inline constexpr int kEmotionCount = 7;

/// "neutral", "happy", "sad", "angry", "fear", "surprised", "disgusted".
const char* emotion_name(Emotion e);

/// The emotion called `name`; InvalidArgument listing the known names otherwise.
Emotion parse_emotion(const std::string& name);

/// A comma-separated list of emotion names ("neutral,happy"), without repeats.
std::vector<Emotion> parse_emotion_list(const std::string& list);

/// How an emotion at full intensity changes a performance.
struct EmotionProfile {
  ControlVector tonic = ControlVector::Zero();  ///< held expression
  double arousal = 0.0;           ///< -1 (low) .. 1 (high): articulation amplitude, head motion
  double rate = 1.0;              ///< global duration factor (> 1: slower)
  double stress_lengthening = 0.0;  ///< extra lengthening of stressed vowels
  double final_lengthening = 0.0;   ///< extra lengthening of the last word
  double timing_jitter = 0.0;     ///< sd of the per-phone log duration change
  double brow_flash_rate = 0.0;   ///< probability of a brow gesture on a stressed syllable
  double nod_rate = 0.0;          ///< probability of a nod on a stressed syllable
  double blink_rate = 0.25;       ///< spontaneous blinks per second
  double head_motion = 1.0;       ///< scale of the head motion
  ControlVector flash = ControlVector::Zero();  ///< the controls a prosodic brow gesture moves
};

const EmotionProfile& emotion_profile(Emotion e);

/// Segment durations of an emotional take from the neutral ones: a global rate, lengthening
/// of stressed vowels and of the last word, and a random per-phone change, all scaled by
/// intensity (a non-uniform warp). Neutral returns the neutral durations unchanged.
VectorXd emotional_durations(const std::vector<Segment>& segments, const VectorXd& neutral,
                             Emotion e, double intensity, std::uint64_t seed, int speaker,
                             int sentence);

/// The articulation gain of an emotion (jaw amplitude grows with arousal, lips less so).
ArticulationGain emotional_gain(Emotion e, double intensity, const SpeakerStyle& style);

/// Combines articulation, expression and gestures into the activations the face receives,
/// frame by frame, non-additively: tissue saturates (a pulled corner cannot pull further),
/// rounding fights spread and the smile, pressing stiffens the lips' opening.
/// @param articulation  #frames × kControlCount
/// @param expression    #frames × kControlCount (tonic expression and gestures)
/// @return              #frames × kControlCount
MatrixXd combine_controls(const MatrixXd& articulation, const MatrixXd& expression);

}  // namespace fetrans::synth
