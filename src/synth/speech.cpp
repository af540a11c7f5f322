#include "fetrans/synth/speech.hpp"

#include <algorithm>
#include <cmath>

#include "fetrans/core/errors.hpp"
#include "streams.hpp"

namespace fetrans::synth {

namespace {

// The speech controls, in the order of the target tables below.
constexpr Control kSpeech[] = {Control::JawOpen,    Control::LipRound,    Control::LipProtrude,
                               Control::LipSpread,  Control::LipClose,    Control::LabioDental,
                               Control::UpperLipRaise, Control::LowerLipDepress};
constexpr int kSpeechCount = 8;
using Targets = std::array<double, kSpeechCount>;

// Which speech controls the gains scale (jaw: 0; lips: 1; contact gestures: -1, never scaled,
// so that closure still closes).
constexpr int kGainKind[kSpeechCount] = {0, 1, 1, 1, -1, -1, 1, 1};

struct VisemeTargets {
  Targets first;        // target of the (first) gesture
  Targets second;       // diphthongs: target of the second gesture
  Targets dominance;    // strength of each control's target against its neighbours
  bool two_gestures;
};

//                                 jaw  round protr spread close  labdent ulraise lldep
constexpr Targets kVowelDominance{0.9, 0.6, 0.6, 0.6, 0.6, 0.5, 0.3, 0.4};
constexpr Targets kWeakConsonant{0.3, 0.05, 0.05, 0.05, 0.6, 0.4, 0.05, 0.05};

VisemeTargets targets_of(Viseme v) {
  auto one = [](Targets t, Targets d) { return VisemeTargets{t, t, d, false}; };
  auto vowel = [](Targets t) { return VisemeTargets{t, t, kVowelDominance, false}; };
  auto diph = [](Targets a, Targets b) { return VisemeTargets{a, b, kVowelDominance, true}; };
  switch (v) {
    case Viseme::Rest: return one({0, 0, 0, 0, 0.8, 0, 0, 0}, {0.4, 0.3, 0.3, 0.3, 0.4, 0.3, 0.3, 0.3});
    case Viseme::Bilabial: return one({0.05, 0, 0, 0, 1, 0, 0, 0}, {0.7, 0.1, 0.1, 0.1, 1.0, 0.8, 0.2, 0.2});
    case Viseme::Labiodental: return one({0.08, 0, 0, 0, 0, 1, 0.1, 0}, {0.6, 0.1, 0.1, 0.1, 0.8, 1.0, 0.3, 0.3});
    case Viseme::Dental: return one({0.15, 0, 0, 0.1, 0, 0, 0, 0.1}, {0.5, 0.1, 0.1, 0.2, 0.7, 0.5, 0.1, 0.2});
    case Viseme::Alveolar: return one({0.12, 0, 0, 0.1, 0, 0, 0, 0}, {0.5, 0.08, 0.08, 0.15, 0.7, 0.5, 0.1, 0.1});
    case Viseme::Sibilant: return one({0.08, 0, 0, 0.25, 0, 0, 0, 0}, {0.8, 0.1, 0.1, 0.3, 0.7, 0.5, 0.1, 0.1});
    case Viseme::Postalveolar: return one({0.1, 0.35, 0.8, 0, 0, 0, 0.2, 0.1}, {0.7, 0.5, 0.9, 0.5, 0.7, 0.5, 0.3, 0.3});
    case Viseme::Velar: return one({0.2, 0, 0, 0, 0, 0, 0, 0}, kWeakConsonant);
    case Viseme::Glottal: return one({0.3, 0, 0, 0, 0, 0, 0, 0}, {0.05, 0.02, 0.02, 0.02, 0.4, 0.3, 0.02, 0.02});
    case Viseme::Rhotic: return one({0.15, 0.45, 0.4, 0, 0, 0, 0, 0}, {0.4, 0.6, 0.6, 0.4, 0.6, 0.4, 0.1, 0.1});
    case Viseme::LabialGlide: return one({0.08, 0.95, 0.6, 0, 0, 0, 0, 0}, {0.5, 1.0, 0.8, 0.8, 0.6, 0.4, 0.1, 0.1});
    case Viseme::PalatalGlide: return one({0.08, 0, 0, 0.45, 0, 0, 0, 0}, {0.5, 0.4, 0.3, 0.6, 0.6, 0.4, 0.1, 0.1});
    case Viseme::Lateral: return one({0.2, 0, 0, 0.1, 0, 0, 0, 0}, {0.4, 0.08, 0.08, 0.15, 0.6, 0.4, 0.1, 0.1});
    case Viseme::CloseFront: return vowel({0.12, 0, 0, 0.7, 0, 0, 0.1, 0});
    case Viseme::NearFront: return vowel({0.22, 0, 0, 0.45, 0, 0, 0, 0});
    case Viseme::MidFront: return vowel({0.38, 0, 0, 0.35, 0, 0, 0, 0.1});
    case Viseme::OpenFront: return vowel({0.55, 0, 0, 0.4, 0, 0, 0.1, 0.2});
    case Viseme::Open: return vowel({0.7, 0, 0, 0, 0, 0, 0, 0.25});
    case Viseme::Mid: return vowel({0.45, 0, 0, 0.1, 0, 0, 0, 0.1});
    case Viseme::OpenRounded: return vowel({0.55, 0.45, 0.3, 0, 0, 0, 0, 0.1});
    case Viseme::NearRounded: return vowel({0.2, 0.55, 0.4, 0, 0, 0, 0, 0});
    case Viseme::CloseRounded: {
      VisemeTargets t = vowel({0.12, 0.9, 0.7, 0, 0, 0, 0, 0});
      t.dominance[1] = t.dominance[2] = 0.9;
      return t;
    }
    case Viseme::Rhotacised: return vowel({0.2, 0.35, 0.35, 0, 0, 0, 0, 0});
    case Viseme::DiphthongAY: return diph({0.65, 0, 0, 0.05, 0, 0, 0, 0.2}, {0.2, 0, 0, 0.5, 0, 0, 0, 0});
    case Viseme::DiphthongAW: return diph({0.6, 0, 0, 0.1, 0, 0, 0, 0.15}, {0.2, 0.7, 0.5, 0, 0, 0, 0, 0});
    case Viseme::DiphthongOY: return diph({0.45, 0.6, 0.4, 0, 0, 0, 0, 0}, {0.2, 0, 0, 0.45, 0, 0, 0, 0});
    case Viseme::DiphthongEY: return diph({0.35, 0, 0, 0.35, 0, 0, 0, 0}, {0.15, 0, 0, 0.6, 0, 0, 0, 0});
    case Viseme::DiphthongOW: return diph({0.4, 0.5, 0.3, 0, 0, 0, 0, 0}, {0.2, 0.8, 0.6, 0, 0, 0, 0, 0});
  }
  throw InvalidArgument("synth: unknown viseme");
}

// Schwa: where reduced vowels drift.
constexpr Targets kSchwa{0.3, 0, 0, 0.05, 0, 0, 0, 0};

struct Gesture {
  double centre;   // s
  double tau_before, tau_after;  // s: anticipatory and carry-over time constants
  Targets target, dominance;
};

}  // namespace

std::vector<Segment> utterance_segments(const Sentence& sentence, std::uint64_t seed) {
  auto rng = detail::stream(seed, detail::Purpose::Durations, 0x5E9, static_cast<std::uint64_t>(sentence.id));
  std::vector<Segment> out;
  out.push_back({"", -1, false, false});
  for (std::size_t w = 0; w < sentence.words.size(); ++w) {
    const Word& word = sentence.words[w];
    for (const auto& ph : word.phones) {
      const int stress = phone_stress(ph);
      Segment s{ph, static_cast<int>(w), false, false};
      if (stress >= 0) {
        s.stressed = stress == 1 && !word.function_word;
        s.reduced = stress == 0 || word.function_word;
      }
      out.push_back(s);
    }
    // A short pause after some content words (not the last): phrase breaks.
    if (w + 1 < sentence.words.size() && !word.function_word && rng.bernoulli(0.12))
      out.push_back({"", -1, false, false});
  }
  out.push_back({"", -1, false, false});
  return out;
}

VectorXd neutral_durations(const std::vector<Segment>& segments, const SpeakerStyle& style,
                           std::uint64_t seed, int speaker, int sentence) {
  auto rng = detail::stream(seed, detail::Purpose::Durations, static_cast<std::uint64_t>(speaker),
                            static_cast<std::uint64_t>(sentence));
  const Index n = static_cast<Index>(segments.size());
  VectorXd d(n);
  for (Index i = 0; i < n; ++i) {
    const Segment& s = segments[static_cast<std::size_t>(i)];
    double mean;
    if (s.phone.empty()) {
      // leading / trailing silence, or a pause
      mean = (i == 0 || i == n - 1) ? 0.35 : 0.18;
    } else {
      mean = phone_info(s.phone).duration_s;
      if (s.stressed) mean *= 1.3;
      if (s.reduced) mean *= 0.7;
    }
    // Final lengthening on the last word's phones.
    if (i >= n - 4 && i < n - 1) mean *= 1.2;
    d[i] = std::max(0.03, mean * style.rate * std::exp(0.22 * rng.normal()));
  }
  return d;
}

VectorXd segment_boundaries(const VectorXd& durations) {
  VectorXd b(durations.size() + 1);
  b[0] = 0.0;
  for (Index i = 0; i < durations.size(); ++i) b[i + 1] = b[i] + durations[i];
  return b;
}

MatrixXd articulation_curves(const std::vector<Segment>& segments, const VectorXd& durations,
                             double fps, Index frames, const ArticulationGain& gain) {
  if (static_cast<Index>(segments.size()) != durations.size())
    throw ShapeError("articulation_curves: " + std::to_string(segments.size()) + " segments but " +
                     std::to_string(durations.size()) + " durations");
  const VectorXd bounds = segment_boundaries(durations);
  std::vector<Gesture> gestures;
  gestures.reserve(segments.size() * 2);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    const double start = bounds[static_cast<Index>(i)], dur = durations[static_cast<Index>(i)];
    VisemeTargets vt = targets_of(s.phone.empty() ? Viseme::Rest : phone_info(s.phone).viseme);
    for (int g = 0; g < (vt.two_gestures ? 2 : 1); ++g) {
      Gesture ge;
      ge.centre = start + dur * (vt.two_gestures ? (g == 0 ? 0.3 : 0.8) : 0.5);
      ge.tau_before = 1.2 * (0.04 + 0.35 * dur);
      ge.tau_after = 0.04 + 0.35 * dur;
      ge.target = g == 0 ? vt.first : vt.second;
      ge.dominance = vt.dominance;
      for (int k = 0; k < kSpeechCount; ++k) {
        if (s.reduced) {  // unstressed vowels drift towards schwa and yield to neighbours
          ge.target[k] = 0.6 * ge.target[k] + 0.4 * kSchwa[k];
          ge.dominance[k] *= 0.6;
        }
        if (s.stressed && k == 0) ge.target[k] *= 1.15;
        if (kGainKind[k] == 0) ge.target[k] *= gain.jaw;
        if (kGainKind[k] == 1) ge.target[k] *= gain.lips;
      }
      gestures.push_back(ge);
    }
  }

  MatrixXd out = MatrixXd::Zero(frames, kControlCount);
  std::size_t first = 0;  // first gesture that can still reach the current frame
  for (Index f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / fps;
    while (first < gestures.size() && gestures[first].centre + 6.0 * gestures[first].tau_after < t) ++first;
    Targets num{}, den{};
    for (std::size_t g = first; g < gestures.size(); ++g) {
      const Gesture& ge = gestures[g];
      const double dt = t - ge.centre;
      if (dt < -6.0 * ge.tau_before) break;
      // dominance: alpha * exp(-(|dt| / tau)^c), c = 1.5 (smooth at the centre)
      const double x = std::abs(dt) / (dt < 0 ? ge.tau_before : ge.tau_after);
      const double shape = std::exp(-std::pow(x, 1.5));
      for (int k = 0; k < kSpeechCount; ++k) {
        const double d = ge.dominance[k] * shape;
        num[k] += d * ge.target[k];
        den[k] += d;
      }
    }
    for (int k = 0; k < kSpeechCount; ++k)
      out(f, static_cast<int>(kSpeech[k])) = den[k] > 1e-12 ? num[k] / den[k] : 0.0;
  }
  return out;
}

}  // namespace fetrans::synth
