#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/synth/generator.hpp"
#include "test_support.hpp"

namespace fetrans::synth {
namespace {

SynthParams small(int sentences = 2, const char* emotions = "neutral,happy") {
  SynthParams p = synth_preset("tiny");
  p.sentences = sentences;
  p.emotions = emotions;
  p.extra_sentences = 0;
  p.seed = static_cast<std::int64_t>(fetrans::testing::test_seed());
  return p;
}

Index marker(const char* name) {
  const auto names = marker_names();
  return static_cast<Index>(std::find(names.begin(), names.end(), name) - names.begin());
}

// Identical bit for bit, NaN gaps included.
bool same_bits(const MatrixXd& a, const MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(SynthGenerator, PresetsHaveThePaperSizes) {
  const SynthGenerator paper_plan(synth_preset("paper"));
  EXPECT_EQ(paper_plan.takes().size(), 539u * 7u);
  const SynthGenerator default_plan(synth_preset("default"));
  int pairs = 0;
  for (const auto& t : default_plan.takes()) pairs += t.emotion == Emotion::Happy;
  EXPECT_GE(pairs, 200);  // the paper's protocol: 200 neutral/happy pairs
  EXPECT_THROW(synth_preset("huge"), InvalidArgument);
  SynthParams bad = small();
  bad.emotions = "neutral,glad";
  EXPECT_THROW(SynthGenerator{bad}, InvalidArgument);
}

TEST(SynthGenerator, GroundTruthPoseMapsTheCleanMotionOntoTheHeadFixedFace) {
  SynthGenerator g(small(1));
  const SynthTake take = g.generate(g.takes()[1]);
  const SynthTruth& truth = take.truth;
  ASSERT_EQ(truth.head_pose.frames(), take.motion.frames());
  // Exact up to rounding (positions are ~100 mm; 1e-9 mm is far below any noise).
  EXPECT_EIGEN_NEAR(remove_pose(truth.clean, truth.head_pose), truth.head_fixed, 1e-9);
  // The head really moves: a forehead marker travels more than a millimetre in the world.
  const Index fh = marker("FH_C");
  const MatrixXd world = truth.clean.middleCols(fh * 3, 3);
  EXPECT_GT((world.rowwise() - world.colwise().mean()).rowwise().norm().maxCoeff(), 1.0);
  // The rotations are unit quaternions, a few degrees from the take's mean pose at most.
  EXPECT_LT((truth.head_pose.rotation.rowwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
}

TEST(SynthGenerator, MotionIsTheCleanMotionPlusNoiseAndGaps) {
  SynthParams p = small(1);
  p.gap_rate = 0.5;
  SynthGenerator g(p);
  const SynthTake take = g.generate(g.takes()[0]);
  const MatrixXd& data = take.motion.data;
  ASSERT_EQ(data.cols(), 309);
  double sum = 0.0;
  Index cells = 0;
  for (Index c = 0; c < data.cols(); ++c)
    for (Index f = 0; f < data.rows(); ++f)
      if (!std::isnan(data(f, c))) {
        const double e = data(f, c) - take.truth.clean(f, c);
        sum += e * e;
        ++cells;
      }
  // Noise sd 0.2 mm; with ~80k cells the estimate is within a few per cent.
  EXPECT_NEAR(std::sqrt(sum / static_cast<double>(cells)), p.noise_mm, 0.1 * p.noise_mm);
  EXPECT_GT(take.motion.gap_count(), 0);
  // Dropouts happen more often on the inner lips than on the forehead.
  auto gaps_in = [&](const char* group) {
    Index n = 0, markers = 0;
    for (Index m = 0; m < kMarkerCount; ++m)
      if (marker_set()[static_cast<std::size_t>(m)].group == group) {
        ++markers;
        for (Index f = 0; f < data.rows(); ++f) n += take.motion.is_gap(f, m);
      }
    return static_cast<double>(n) / static_cast<double>(markers);
  };
  EXPECT_GT(gaps_in("inner_lips"), 2.0 * gaps_in("forehead"));
}

TEST(SynthGenerator, EmotionalTakeDiffersFromItsTwinByANonUniformWarp) {
  SynthGenerator g(small(1, "neutral,sad"));
  const SynthTake neutral = g.generate(g.takes()[0]);
  const SynthTake sad = g.generate(g.takes()[1]);
  ASSERT_EQ(sad.truth.neutral_twin, neutral.id);
  // Same phones in both.
  ASSERT_EQ(sad.truth.phones.size(), neutral.truth.phones.size());
  for (std::size_t i = 0; i < sad.truth.phones.size(); ++i)
    EXPECT_EQ(sad.truth.phones[i].label, neutral.truth.phones[i].label);
  // The knots pair each boundary with the twin's, and the twin's knots are its phone times.
  const MatrixXd& knots = sad.truth.time_knots;
  for (Index i = 0; i + 1 < knots.rows(); ++i) {
    EXPECT_DOUBLE_EQ(knots(i, 0), sad.truth.phones[static_cast<std::size_t>(i)].start);
    EXPECT_DOUBLE_EQ(knots(i, 1), neutral.truth.phones[static_cast<std::size_t>(i)].start);
  }
  // Slopes of the warp differ from phone to phone: not a global stretch.
  Eigen::ArrayXd slope(knots.rows() - 1);
  for (Index i = 0; i + 1 < knots.rows(); ++i)
    slope[i] = (knots(i + 1, 1) - knots(i, 1)) / (knots(i + 1, 0) - knots(i, 0));
  const Eigen::ArrayXd log_slope = slope.log();
  EXPECT_GT(std::sqrt((log_slope - log_slope.mean()).square().mean()), 0.05);
  // The per-frame map is monotone and spans the twin.
  const VectorXd& map = sad.truth.time_map;
  ASSERT_EQ(map.size(), sad.motion.frames());
  for (Index f = 1; f < map.size(); ++f) EXPECT_GE(map[f], map[f - 1]);
  EXPECT_DOUBLE_EQ(map[0], 0.0);
  EXPECT_NEAR(map[map.size() - 1], static_cast<double>(neutral.motion.frames()) / 100.0, 0.5);
  // The neutral take's map is the identity.
  for (Index f = 0; f < neutral.truth.time_map.size(); ++f)
    EXPECT_DOUBLE_EQ(neutral.truth.time_map[f], static_cast<double>(f) / 100.0);
}

TEST(SynthGenerator, EmotionsShowInTonicExpressionAndArticulationAmplitude) {
  SynthGenerator g(small(2, "neutral,happy,sad,angry"));
  double corner_happy = 0, corner_neutral = 0, corner_sad = 0;
  double jaw_neutral = 0, jaw_angry = 0, jaw_sad = 0;
  for (const TakeSpec& spec : g.takes()) {
    const SynthTake t = g.generate(spec);
    const double corner = t.truth.head_fixed.col(marker("CORNER_L") * 3 + 1).mean();
    const double jaw = t.truth.controls.col(static_cast<int>(Control::JawOpen)).maxCoeff();
    switch (spec.emotion) {
      case Emotion::Neutral: corner_neutral += corner; jaw_neutral += jaw; break;
      case Emotion::Happy: corner_happy += corner; break;
      case Emotion::Sad: corner_sad += corner; jaw_sad += jaw; break;
      case Emotion::Angry: jaw_angry += jaw; break;
      default: break;
    }
  }
  // Over 2 sentences: smiles raise the mouth corners, sadness lowers them (mm).
  EXPECT_GT(corner_happy - corner_neutral, 2 * 1.0);
  EXPECT_LT(corner_sad - corner_neutral, -2 * 1.0);
  // Angry (high arousal) speech opens the jaw wider than neutral and than sad (low arousal)
  // speech. Sad against neutral is not asserted: its slower phones undershoot their targets
  // less, which can make up for the smaller gain.
  EXPECT_GT(jaw_angry, 1.1 * jaw_neutral);
  EXPECT_LT(jaw_sad, 0.9 * jaw_angry);
}

TEST(SynthGenerator, SameSeedSameTakesOnAnyThreadCount) {
  SynthParams p = small(2);
  p.swaps = true;
  p.threads = 1;
  const SynthCorpus one = generate_corpus(p);
  p.threads = 2;
  const SynthCorpus two = generate_corpus(p);
  ASSERT_EQ(one.takes.size(), 4u);
  ASSERT_EQ(two.takes.size(), 4u);
  for (std::size_t i = 0; i < one.takes.size(); ++i) {
    EXPECT_TRUE(same_bits(one.takes[i].motion.data, two.takes[i].motion.data)) << i;
    EXPECT_EQ(one.takes[i].phones.intervals.size(), two.takes[i].phones.intervals.size());
  }
  EXPECT_EQ(one.noise_floor_mm, two.noise_floor_mm);
  // A take does not depend on which others are generated with it.
  SynthParams bigger = p;
  bigger.sentences = 3;
  bigger.emotions = "neutral,sad,happy";
  SynthGenerator g(bigger);
  EXPECT_TRUE(same_bits(g.generate({0, 1, Emotion::Happy}).motion.data, one.takes[3].motion.data));
}

TEST(SynthGenerator, DifferentSeedsDifferentTakes) {
  SynthParams a = small(1), b = small(1);
  b.seed = a.seed + 1;
  const SynthTake ta = SynthGenerator(a).generate({0, 0, Emotion::Happy});
  const SynthTake tb = SynthGenerator(b).generate({0, 0, Emotion::Happy});
  EXPECT_NE(ta.text, tb.text);  // another pseudo-sentence
  const Index n = std::min(ta.truth.clean.rows(), tb.truth.clean.rows());
  EXPECT_GT((ta.truth.clean.topRows(n) - tb.truth.clean.topRows(n)).cwiseAbs().mean(), 1.0);
}

TEST(SynthGenerator, TwoDimensionsAreTheXYProjection) {
  SynthParams p = small(1);
  const SynthTake three = SynthGenerator(p).generate({0, 0, Emotion::Happy});
  p.dims = 2;
  const SynthTake two = SynthGenerator(p).generate({0, 0, Emotion::Happy});
  ASSERT_EQ(two.motion.data.cols(), 206);
  EXPECT_EQ(two.motion.dims, 2);
  for (Index m = 0; m < kMarkerCount; ++m)
    EXPECT_TRUE(same_bits(two.motion.data.middleCols(m * 2, 2), three.motion.data.middleCols(m * 3, 2))) << m;
}

TEST(SynthGenerator, NoiseFloorComesFromNoiseAndSpontaneousMotion) {
  SynthParams p = small(1);
  p.spontaneous = 0.0;
  const SynthTake quiet = SynthGenerator(p).generate({0, 0, Emotion::Happy});
  // Only the marker noise is left: its sample RMS, 0.2 mm within 2 %.
  EXPECT_NEAR(quiet.truth.noise_floor_mm, 0.2, 0.004);
  p.noise_mm = 0.0;
  EXPECT_EQ(SynthGenerator(p).generate({0, 0, Emotion::Happy}).truth.noise_floor_mm, 0.0);
  const SynthCorpus lively = generate_corpus(small(1));
  EXPECT_GT(lively.noise_floor_mm, 0.2);
  EXPECT_DOUBLE_EQ(lively.noise_floor_mm, lively.takes[1].truth.noise_floor_mm);  // the one emotional take
}

TEST(SynthGenerator, LabelsLookLikeAForcedAlignersOutput) {
  SynthGenerator g(small(2));
  for (const TakeSpec& spec : g.takes()) {
    const SynthTake t = g.generate(spec);
    const double end = static_cast<double>(t.motion.frames()) / t.motion.fps;
    for (const LabelTier* tier : {&t.phones, &t.words}) {
      ASSERT_FALSE(tier->intervals.empty());
      EXPECT_DOUBLE_EQ(tier->intervals.front().start, 0.0);
      EXPECT_NEAR(tier->intervals.back().end, end, 1e-9);
      for (std::size_t i = 0; i < tier->intervals.size(); ++i) {
        EXPECT_GT(tier->intervals[i].end, tier->intervals[i].start);
        if (i > 0) {
          EXPECT_DOUBLE_EQ(tier->intervals[i].start, tier->intervals[i - 1].end);
        }
      }
    }
    ASSERT_EQ(t.phones.intervals.size(), t.truth.phones.size());
    double worst = 0.0;
    bool any_error = false;
    for (std::size_t i = 0; i < t.phones.intervals.size(); ++i) {
      EXPECT_EQ(t.phones.intervals[i].label, t.truth.phones[i].label);
      const double e = std::abs(t.phones.intervals[i].start - t.truth.phones[i].start);
      worst = std::max(worst, e);
      any_error |= e > 1e-6;
    }
    EXPECT_TRUE(any_error);    // an aligner is never exact
    EXPECT_LT(worst, 0.06);    // but within a few frames
    std::string words;
    for (const auto& w : t.words.intervals)
      if (!w.label.empty()) words += (words.empty() ? "" : " ") + w.label;
    std::string text = t.text.substr(0, t.text.size() - 1);  // without the full stop
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    EXPECT_EQ(words, text);
  }
}

TEST(SynthGenerator, RejectsTakesOutsideTheCorpus) {
  SynthGenerator g(small(1));
  EXPECT_THROW(g.generate({0, 5, Emotion::Happy}), InvalidArgument);
  EXPECT_THROW(g.generate({2, 0, Emotion::Happy}), InvalidArgument);
}

}  // namespace
}  // namespace fetrans::synth
