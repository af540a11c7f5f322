#include <gtest/gtest.h>

#include <cmath>

#include "fetrans/core/errors.hpp"
#include "fetrans/synth/emotion.hpp"
#include "fetrans/synth/speech.hpp"

namespace fetrans::synth {
namespace {

constexpr int C(Control c) { return static_cast<int>(c); }

// "pa pee poo" with fixed durations: bilabials between an open, a spread and a rounded vowel.
std::vector<Segment> pa_pee_poo(VectorXd& durations) {
  std::vector<Segment> s = {{"", -1, false, false}, {"P", 0, false, false}, {"AA1", 0, true, false},
                            {"P", 1, false, false}, {"IY1", 1, true, false}, {"P", 2, false, false},
                            {"UW1", 2, true, false}, {"", -1, false, false}};
  durations.resize(8);
  durations << 0.3, 0.08, 0.15, 0.08, 0.15, 0.08, 0.15, 0.3;
  return s;
}

double at(const MatrixXd& curves, double t, Control c) {
  return curves(static_cast<Index>(std::lround(t * 100.0)), C(c));
}

TEST(SynthSpeech, VisemeTargetsShowThroughCoarticulation) {
  VectorXd d;
  const auto segs = pa_pee_poo(d);
  const VectorXd b = segment_boundaries(d);
  const Index frames = static_cast<Index>(std::ceil(b[8] * 100.0));
  const MatrixXd a = articulation_curves(segs, d, 100.0, frames, {});
  auto mid = [&](int i) { return 0.5 * (b[i] + b[i + 1]); };
  // Bilabials close enough for full contact (which the rig reaches at 0.65).
  for (int i : {1, 3, 5}) EXPECT_GT(at(a, mid(i), Control::LipClose), 0.65) << i;
  // Open vowel: widest jaw; IY spread; UW rounded.
  EXPECT_GT(at(a, mid(2), Control::JawOpen), at(a, mid(4), Control::JawOpen) + 0.2);
  EXPECT_GT(at(a, mid(4), Control::LipSpread), 0.4);
  EXPECT_GT(at(a, mid(6), Control::LipRound), 0.6);
  // Anticipatory rounding: the P before UW is more rounded than the P before IY.
  EXPECT_GT(at(a, mid(5), Control::LipRound), at(a, mid(3), Control::LipRound) + 0.1);
  // Smooth curves: no control jumps by more than 0.15 between frames (10 ms).
  const MatrixXd step = a.bottomRows(frames - 1) - a.topRows(frames - 1);
  EXPECT_LT(step.cwiseAbs().maxCoeff(), 0.15);
}

TEST(SynthSpeech, GainScalesJawButNotContactGestures) {
  VectorXd d;
  const auto segs = pa_pee_poo(d);
  const Index frames = 120;
  const MatrixXd a = articulation_curves(segs, d, 100.0, frames, {1.0, 1.0});
  const MatrixXd big = articulation_curves(segs, d, 100.0, frames, {1.3, 1.0});
  EXPECT_NEAR(big.col(C(Control::JawOpen)).maxCoeff(), 1.3 * a.col(C(Control::JawOpen)).maxCoeff(), 1e-9);
  EXPECT_EQ(big.col(C(Control::LipClose)), a.col(C(Control::LipClose)));
  EXPECT_THROW(articulation_curves(segs, VectorXd::Ones(3), 100.0, frames, {}), ShapeError);
}

TEST(SynthEmotion, ParsesNamesAndLists) {
  EXPECT_EQ(parse_emotion("fear"), Emotion::Fear);
  EXPECT_EQ(parse_emotion_list("neutral, happy,sad"),
            (std::vector<Emotion>{Emotion::Neutral, Emotion::Happy, Emotion::Sad}));
  try {
    parse_emotion_list("neutral,joyful");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'joyful'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_emotion_list("happy,happy"), InvalidArgument);
}

TEST(SynthEmotion, TimingChangeIsANonUniformWarp) {
  const Sentence s = sentence_from_text(0, "the happy children walk to the old garden");
  const auto segs = utterance_segments(s, 11);
  const VectorXd neutral = neutral_durations(segs, {}, 11, 0, 0);
  EXPECT_EQ(emotional_durations(segs, neutral, Emotion::Neutral, 1.0, 11, 0, 0), neutral);
  const VectorXd sad = emotional_durations(segs, neutral, Emotion::Sad, 1.0, 11, 0, 0);
  const Eigen::ArrayXd log_ratio = (sad.array() / neutral.array()).log();
  const double mean = log_ratio.mean();
  const double sd = std::sqrt((log_ratio - mean).square().mean());
  EXPECT_GT(mean, 0.1);  // sad speech is slower
  EXPECT_GT(sd, 0.05);   // and not by one global factor
  // Half the intensity, half the (log) global change, roughly.
  const VectorXd half = emotional_durations(segs, neutral, Emotion::Sad, 0.5, 11, 0, 0);
  EXPECT_LT(half.sum(), sad.sum());
  EXPECT_GT(half.sum(), neutral.sum());
}

TEST(SynthEmotion, CombinationSaturatesAndRoundingFightsSpread) {
  MatrixXd art = MatrixXd::Zero(3, kControlCount), expr = MatrixXd::Zero(3, kControlCount);
  expr.col(C(Control::CornerPull)).setConstant(0.7);   // a smile
  expr.col(C(Control::LipSpread)).setConstant(0.3);
  art(1, C(Control::LipRound)) = 0.9;                   // an OO during the smile
  art(2, C(Control::LipSpread)) = 0.7;                  // an EE during the smile
  expr(2, C(Control::CornerPull)) = 2.0;                // pulled beyond what tissue allows
  const MatrixXd out = combine_controls(art, expr);
  EXPECT_LT(out(1, C(Control::CornerPull)), 0.6 * out(0, C(Control::CornerPull)));
  EXPECT_LT(out(1, C(Control::LipSpread)), 0.1);
  EXPECT_LT(out(2, C(Control::LipSpread)), 1.0);        // 0.3 + 0.7 saturates below 1
  EXPECT_LT(out(2, C(Control::CornerPull)), 1.0);
  EXPECT_GT(out(2, C(Control::CornerPull)), out(0, C(Control::CornerPull)));
  EXPECT_THROW(combine_controls(art, MatrixXd::Zero(2, kControlCount)), ShapeError);
}

TEST(SynthEmotion, ArousalScalesJawAmplitude) {
  const SpeakerStyle style;
  EXPECT_GT(emotional_gain(Emotion::Angry, 1.0, style).jaw, 1.2);
  EXPECT_LT(emotional_gain(Emotion::Sad, 1.0, style).jaw, 0.9);
  EXPECT_DOUBLE_EQ(emotional_gain(Emotion::Neutral, 1.0, style).jaw, 1.0);
}

}  // namespace
}  // namespace fetrans::synth
