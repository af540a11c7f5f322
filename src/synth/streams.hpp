#pragma once
// The purposes of the generator's random streams. Every draw comes from
// RandomStream(seed, {purpose, ...ids}), so that a take's numbers depend only on the seed and
// on what the take is, never on thread count or generation order.

#include <cstdint>

#include "fetrans/core/random.hpp"

namespace fetrans::synth::detail {

enum class Purpose : std::uint64_t {
  SpeakerFace = 1,
  SpeakerStyle,
  Sentence,
  Durations,       // neutral phone durations: (speaker, sentence)
  Timing,          // emotional timing changes: (speaker, sentence, emotion)
  Tonic,           // slow fluctuation of the tonic expression: take
  Prosody,         // brow flashes and nods on stressed syllables: take
  Spontaneous,     // blinks and spontaneous gestures: take
  HeadMotion,      // take
  SkinSlide,       // take
  Noise,           // take
  Gaps,            // take
  Swaps,           // take
  Aligner,         // label boundary errors: take
};

inline RandomStream stream(std::uint64_t seed, Purpose purpose, std::uint64_t a = 0,
                           std::uint64_t b = 0, std::uint64_t c = 0) {
  return RandomStream(seed, {static_cast<std::uint64_t>(purpose), a, b, c});
}

}  // namespace fetrans::synth::detail
