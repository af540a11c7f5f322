#include "fetrans/synth/emotion.hpp"

#include <algorithm>
#include <cmath>

#include "fetrans/core/errors.hpp"
#include "streams.hpp"

namespace fetrans::synth {

namespace {

constexpr int C(Control c) { return static_cast<int>(c); }

EmotionProfile make(std::initializer_list<std::pair<Control, double>> tonic, double arousal,
                    double rate, double stress, double final, double jitter, double flash,
                    double nod, double blink, double head,
                    std::initializer_list<std::pair<Control, double>> flash_controls) {
  EmotionProfile p;
  for (const auto& [c, v] : tonic) p.tonic[C(c)] = v;
  p.arousal = arousal;
  p.rate = rate;
  p.stress_lengthening = stress;
  p.final_lengthening = final;
  p.timing_jitter = jitter;
  p.brow_flash_rate = flash;
  p.nod_rate = nod;
  p.blink_rate = blink;
  p.head_motion = head;
  for (const auto& [c, v] : flash_controls) p.flash[C(c)] = v;
  return p;
}

const EmotionProfile* profiles() {
  using K = Control;
  const std::initializer_list<std::pair<Control, double>> raise = {{K::InnerBrowRaise, 1.0},
                                                                   {K::OuterBrowRaise, 0.8}};
  static const EmotionProfile table[kEmotionCount] = {
      make({}, 0.0, 1.0, 0.0, 0.0, 0.0, 0.15, 0.2, 0.28, 1.0, raise),
      make({{K::CornerPull, 0.7}, {K::CheekRaise, 0.55}, {K::Squint, 0.2}, {K::LipSpread, 0.2},
            {K::JawOpen, 0.03}, {K::LowerLipDepress, 0.1}},
           0.5, 0.95, 0.25, 0.1, 0.12, 0.35, 0.35, 0.3, 1.3, raise),
      make({{K::CornerDepress, 0.6}, {K::InnerBrowRaise, 0.7}, {K::BrowLower, 0.25},
            {K::LowerLipDepress, 0.1}, {K::Squint, 0.15}},
           -0.4, 1.2, 0.1, 0.3, 0.10, 0.08, 0.1, 0.22, 0.6, raise),
      make({{K::BrowLower, 0.8}, {K::LipPress, 0.5}, {K::Squint, 0.4}, {K::UpperLipRaise, 0.2},
            {K::NoseWrinkle, 0.15}},
           0.8, 0.95, 0.35, 0.0, 0.14, 0.3, 0.5, 0.25, 1.4, {{K::BrowLower, 0.8}}),
      make({{K::InnerBrowRaise, 0.7}, {K::OuterBrowRaise, 0.45}, {K::BrowLower, 0.25},
            {K::LipSpread, 0.5}, {K::JawOpen, 0.08}, {K::Squint, -0.3}},
           0.6, 0.9, 0.1, 0.05, 0.15, 0.3, 0.15, 0.4, 1.1, raise),
      make({{K::InnerBrowRaise, 0.8}, {K::OuterBrowRaise, 0.8}, {K::JawOpen, 0.22}, {K::Squint, -0.4}},
           0.7, 1.05, 0.3, 0.2, 0.13, 0.55, 0.25, 0.2, 1.2, raise),
      make({{K::NoseWrinkle, 0.8}, {K::UpperLipRaise, 0.65}, {K::BrowLower, 0.4}, {K::CheekRaise, 0.3},
            {K::LowerLipDepress, 0.2}, {K::CornerDepress, 0.25}},
           0.2, 1.1, 0.2, 0.15, 0.12, 0.25, 0.3, 0.25, 0.9, {{K::NoseWrinkle, 0.7}, {K::BrowLower, 0.4}}),
  };
  return table;
}

// Soft saturation: linear for small activations, never beyond `cap`.
double saturate(double x, double cap) { return cap * std::tanh(x / cap); }

}  // namespace

const char* emotion_name(Emotion e) {
  static const char* const names[kEmotionCount] = {"neutral", "happy",     "sad",      "angry",
                                                   "fear",    "surprised", "disgusted"};
  return names[static_cast<int>(e)];
}

Emotion parse_emotion(const std::string& name) {
  for (int i = 0; i < kEmotionCount; ++i)
    if (name == emotion_name(static_cast<Emotion>(i))) return static_cast<Emotion>(i);
  throw InvalidArgument("synth: unknown emotion '" + name +
                        "' (known: neutral, happy, sad, angry, fear, surprised, disgusted)");
}

std::vector<Emotion> parse_emotion_list(const std::string& list) {
  std::vector<Emotion> out;
  std::string item;
  auto flush = [&] {
    if (item.empty()) return;
    const Emotion e = parse_emotion(item);
    if (std::find(out.begin(), out.end(), e) != out.end())
      throw InvalidArgument("synth: emotion '" + item + "' is listed twice in '" + list + "'");
    out.push_back(e);
    item.clear();
  };
  for (char c : list) {
    if (c == ',') flush();
    else if (c != ' ') item += c;
  }
  flush();
  return out;
}

const EmotionProfile& emotion_profile(Emotion e) { return profiles()[static_cast<int>(e)]; }

VectorXd emotional_durations(const std::vector<Segment>& segments, const VectorXd& neutral,
                             Emotion e, double intensity, std::uint64_t seed, int speaker,
                             int sentence) {
  if (e == Emotion::Neutral) return neutral;
  const EmotionProfile& p = emotion_profile(e);
  auto rng = detail::stream(seed, detail::Purpose::Timing, static_cast<std::uint64_t>(speaker),
                            static_cast<std::uint64_t>(sentence), static_cast<std::uint64_t>(e));
  const Index n = neutral.size();
  // The last word: from its first phone to the trailing silence.
  Index last_word_start = n - 1;
  const int last_word = n >= 2 ? segments[static_cast<std::size_t>(n - 2)].word : -1;
  while (last_word_start > 0 && segments[static_cast<std::size_t>(last_word_start - 1)].word == last_word &&
         last_word >= 0)
    --last_word_start;
  VectorXd d(n);
  const double global = std::pow(p.rate, intensity);
  for (Index i = 0; i < n; ++i) {
    const Segment& s = segments[static_cast<std::size_t>(i)];
    double factor = global * std::exp(p.timing_jitter * intensity * rng.normal());
    if (s.stressed) factor *= 1.0 + p.stress_lengthening * intensity;
    if (i >= last_word_start && i < n - 1) factor *= 1.0 + p.final_lengthening * intensity;
    d[i] = std::max(0.03, neutral[i] * factor);
  }
  return d;
}

ArticulationGain emotional_gain(Emotion e, double intensity, const SpeakerStyle& style) {
  const double arousal = emotion_profile(e).arousal * intensity;
  return {style.jaw_gain * (1.0 + 0.35 * arousal), style.lip_gain * (1.0 + 0.15 * arousal)};
}

MatrixXd combine_controls(const MatrixXd& articulation, const MatrixXd& expression) {
  if (articulation.rows() != expression.rows() || articulation.cols() != kControlCount ||
      expression.cols() != kControlCount)
    throw ShapeError("combine_controls: articulation is " + std::to_string(articulation.rows()) + "x" +
                     std::to_string(articulation.cols()) + ", expression " +
                     std::to_string(expression.rows()) + "x" + std::to_string(expression.cols()) +
                     " (expected the same #frames x " + std::to_string(kControlCount) + ")");
  using K = Control;
  MatrixXd out = articulation + expression;
  for (Index t = 0; t < out.rows(); ++t) {
    auto a = out.row(t);
    const double round = std::max(0.0, a[C(K::LipRound)]);
    const double spread = std::max(0.0, a[C(K::LipSpread)]);
    // Rounding and spread pull the corners in opposite directions: rounding mostly wins.
    a[C(K::LipRound)] = round * (1.0 - 0.3 * std::min(spread, 1.0));
    a[C(K::LipSpread)] = saturate(spread * (1.0 - 0.85 * std::min(round, 1.0)), 1.0);
    a[C(K::CornerPull)] = saturate(std::max(0.0, a[C(K::CornerPull)]), 1.0) *
                          (1.0 - 0.6 * std::min(round, 1.0));
    for (K k : {K::CornerDepress, K::CheekRaise, K::InnerBrowRaise, K::OuterBrowRaise,
                K::BrowLower, K::NoseWrinkle, K::UpperLipRaise, K::LowerLipDepress})
      a[C(k)] = saturate(std::max(0.0, a[C(k)]), 1.0);
    a[C(K::JawOpen)] = saturate(a[C(K::JawOpen)], 1.1);
    // Pressed lips open less.
    const double press = std::clamp(a[C(K::LipPress)], 0.0, 1.0);
    a[C(K::LipPress)] = press;
    a[C(K::LowerLipDepress)] *= 1.0 - 0.4 * press;
    a[C(K::UpperLipRaise)] *= 1.0 - 0.4 * press;
    a[C(K::Squint)] = std::clamp(a[C(K::Squint)], -0.6, 1.0);
    a[C(K::Blink)] = std::clamp(a[C(K::Blink)], 0.0, 1.0);
  }
  return out;
}

}  // namespace fetrans::synth
