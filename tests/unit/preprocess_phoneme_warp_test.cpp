#include "fetrans/preprocess/phoneme_warp.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/preprocess/resample.hpp"

namespace fetrans {
namespace {

using testing::error_of;

PhonemeTrack track(const std::vector<std::pair<const char*, double>>& phones, double start,
                   const char* source) {
  PhonemeTrack t;
  t.source = source;
  for (const auto& [label, end] : phones) {
    t.intervals.push_back({start, end, label});
    start = end;
  }
  return t;
}

// "Hello world", neutral at 100 fps (3.0 s) and emotional at 120 fps (3.2 s). The neutral take
// pauses after "hello"; the emotional one does not, but pauses before the last phone.
PhonemeTrack neutral_labels() {
  return track({{"sil", 0.303}, {"HH", 0.507}, {"AH0", 0.752}, {"L", 0.905}, {"OW1", 1.204},
                {"sp", 1.402}, {"W", 1.655}, {"ER1", 1.951}, {"L", 2.155}, {"D", 2.403},
                {"sil", 3.0}},
               0.0, "n.TextGrid:phones");
}
PhonemeTrack emotional_labels() {
  return track({{"sil", 0.205}, {"HH", 0.508}, {"AH1", 0.761}, {"L", 0.962}, {"OW0", 1.413},
                {"W", 1.702}, {"ER0", 2.054}, {"L", 2.301}, {"sp", 2.452}, {"D", 2.653},
                {"SIL", 3.2}},
               0.0, "e.TextGrid:phones");
}

// The true map (seconds → seconds) through the matching boundaries, written out by hand. At a
// repeated neutral time (a pause only the emotional take has) the later knot applies.
double true_map(double t) {
  static const std::vector<std::array<double, 2>> knots{
      {0, 0},           {0.303, 0.205}, {0.507, 0.508}, {0.752, 0.761}, {0.905, 0.962},
      {1.204, 1.413},   {1.402, 1.413}, {1.655, 1.702}, {1.951, 2.054}, {2.155, 2.301},
      {2.155, 2.452},   {2.403, 2.653}, {3.0, 3.2}};
  for (std::size_t k = knots.size() - 1; k-- > 0;)
    if (t >= knots[k][0] && knots[k + 1][0] > knots[k][0])
      return knots[k][1] + (knots[k + 1][1] - knots[k][1]) * (t - knots[k][0]) /
                               (knots[k + 1][0] - knots[k][0]);
  return 0;
}

MotionClip take(Index frames, double fps, const char* source) {
  MotionClip clip;
  clip.dims = 3;
  clip.fps = fps;
  clip.marker_names = {"A", "B"};
  clip.source = source;
  clip.data = MatrixXd::Zero(frames, 6);
  return clip;
}

TEST(PhonemeWarp, NormalisePhoneStripsStressAndCase) {
  EXPECT_EQ(normalise_phone("ah0"), "AH");
  EXPECT_EQ(normalise_phone("OW1"), "OW");
  EXPECT_EQ(normalise_phone(" sil "), "SIL");
}

TEST(PhonemeWarp, SilencesAreDroppedButRealPhonesAreNot) {
  // SH is a phone ("she"); sp, spn, pau and empty labels are silences.
  const PhonemeTrack n = track({{"", 0.2}, {"SH", 0.5}, {"IY1", 0.9}, {"spn", 1.0}}, 0, "n");
  const PhonemeTrack e = track({{"pau", 0.3}, {"sh", 0.6}, {"iy0", 1.1}, {"sp", 1.2}}, 0, "e");
  const auto knots = phone_boundaries(n, e);
  const std::vector<std::array<double, 2>> expected{{0.2, 0.3}, {0.5, 0.6}, {0.9, 1.1}};
  EXPECT_EQ(knots, expected);
}

TEST(PhonemeWarp, RecoversTheMapThroughPhoneBoundariesWithDifferentPauses) {
  const MotionClip n = take(300, 100, "n.c3d"), e = take(384, 120, "e.c3d");
  const VectorXd map = phoneme_time_map(neutral_labels(), emotional_labels(), n, e);
  ASSERT_EQ(map.size(), 300);
  for (Index t = 0; t < 300; ++t) {
    const double expected = std::min(true_map(t / 100.0) * 120.0, 383.0);
    // Exact boundaries: the map is the truth up to round-off.
    EXPECT_NEAR(map[t], expected, 1e-9) << "neutral frame " << t;
    if (t > 0) EXPECT_GE(map[t], map[t - 1]);
  }
  // The neutral pause (1.204-1.402 s) holds the emotional time; the emotional pause is skipped.
  EXPECT_NEAR(map[130], 1.413 * 120, 1e-9);
  EXPECT_GT(map[216] - map[215], 0.15 * 120);
}

TEST(PhonemeWarp, AlignerJitterStaysWithinOneFrame) {
  PhonemeTrack jittered = emotional_labels();
  // Forced aligners misplace boundaries by a few milliseconds: ±4 ms, alternating.
  for (std::size_t k = 0; k + 1 < jittered.intervals.size(); ++k) {
    const double shift = (k % 2 ? 0.004 : -0.004);
    jittered.intervals[k].end += shift;
    jittered.intervals[k + 1].start += shift;
  }
  const MotionClip n = take(300, 100, "n.c3d"), e = take(384, 120, "e.c3d");
  const VectorXd map = phoneme_time_map(neutral_labels(), jittered, n, e);
  double worst = 0;
  for (Index t = 0; t < 300; ++t)
    if (std::abs(t / 100.0 - 2.155) > 0.01)  // away from the jump over the emotional pause
      worst = std::max(worst, std::abs(map[t] - std::min(true_map(t / 100.0) * 120.0, 383.0)));
  EXPECT_LE(worst, 1.0);  // the tolerance: one frame
}

TEST(PhonemeWarp, DtwInsideSegmentsFollowsAWarpTheLabelsDoNotShow) {
  // The truth bends inside ER (neutral 1.80 s → emotional 1.95 s); the labels only give the
  // phone ends, so the linear map is off there by about 9 emotional frames.
  const std::vector<std::array<double, 2>> knots{{0, 0},           {0.507, 0.508}, {0.905, 0.962},
                                                 {1.655, 1.702},   {1.80, 1.95},   {1.951, 2.054},
                                                 {2.403, 2.653},   {3.0, 3.2}};
  auto forward = [&](double x, int from, int to) {
    for (std::size_t k = 0; k + 1 < knots.size(); ++k)
      if (x <= knots[k + 1][from])
        return knots[k][to] + (knots[k + 1][to] - knots[k][to]) * (x - knots[k][from]) /
                                  (knots[k + 1][from] - knots[k][from]);
    return knots.back()[to];
  };
  const PhonemeTrack nl = track({{"HH", 0.507}, {"OW", 0.905}, {"W", 1.655}, {"ER", 1.951},
                                 {"D", 2.403}, {"sil", 3.0}}, 0.0, "n");
  const PhonemeTrack el = track({{"HH", 0.508}, {"OW", 0.962}, {"W", 1.702}, {"ER", 2.054},
                                 {"D", 2.653}, {"sil", 3.2}}, 0.0, "e");
  MotionClip n = take(300, 100, "n.c3d"), e = take(384, 120, "e.c3d");
  auto signal = [](double s) {
    Eigen::Matrix<double, 1, 6> row;
    row << std::sin(7 * s), std::cos(11 * s), std::sin(13 * s + 1), std::sin(5 * s) * std::cos(3 * s),
        std::cos(17 * s), std::sin(2 * s);
    return row;
  };
  for (Index t = 0; t < 300; ++t) n.data.row(t) = signal(t / 100.0);
  for (Index j = 0; j < 384; ++j) e.data.row(j) = signal(forward(j / 120.0, 1, 0));
  PhonemeWarpParams params;
  const VectorXd linear = phoneme_time_map(nl, el, n, e, params);
  params.dtw_in_segments = true;
  const VectorXd refined = phoneme_time_map(nl, el, n, e, params);
  double worst_linear = 0, worst_refined = 0;
  for (Index t = 0; t < 300; ++t) {
    const double truth = std::min(forward(t / 100.0, 0, 1) * 120.0, 383.0);
    worst_linear = std::max(worst_linear, std::abs(linear[t] - truth));
    worst_refined = std::max(worst_refined, std::abs(refined[t] - truth));
  }
  EXPECT_GT(worst_linear, 5.0);
  EXPECT_LE(worst_refined, 2.0);  // the DTW tolerance of the issue
  // Resampling the emotional take through the refined map gives back the neutral signal
  // (within what a 2-frame timing error makes of these sinusoids).
  const MotionClip aligned = resample(e, refined, n.fps, Interpolation::Cubic);
  EXPECT_LT((aligned.data - n.data).cwiseAbs().maxCoeff(), 0.5);
}

TEST(PhonemeWarp, MismatchedPhonesAreReportedWithPositionAndBothPhones) {
  const MotionClip n = take(300, 100, "n.c3d"), e = take(384, 120, "e.c3d");
  PhonemeTrack wrong = emotional_labels();
  wrong.intervals[6].label = "IY0";
  EXPECT_EQ(error_of([&] { phoneme_time_map(neutral_labels(), wrong, n, e); }),
            "phoneme_warp: the phone sequences differ at phone 5 (silences dropped; 8 neutral and "
            "8 emotional phones): 'ER1' at 1.655 s in labels 'n.TextGrid:phones' vs 'IY0' at "
            "1.702 s in labels 'e.TextGrid:phones'");
  PhonemeTrack shorter = emotional_labels();
  shorter.intervals[9].label = "sp";  // D becomes silence
  EXPECT_EQ(error_of([&] { phoneme_time_map(neutral_labels(), shorter, n, e); }),
            "phoneme_warp: the phone sequences differ at phone 7 (silences dropped; 8 neutral and "
            "7 emotional phones): 'D' at 2.155 s in labels 'n.TextGrid:phones' vs the end of "
            "labels 'e.TextGrid:phones'");
}

TEST(PhonemeWarp, LabelsMustCoverTheMotion) {
  const MotionClip longer = take(350, 100, "n.c3d"), e = take(384, 120, "e.c3d");
  EXPECT_EQ(error_of([&] { phoneme_time_map(neutral_labels(), emotional_labels(), longer, e); }),
            "phoneme_warp: labels 'n.TextGrid:phones' end at 3.000 s but take 'n.c3d' lasts "
            "3.500 s (350 frames at 100 fps): the label track is shorter than the motion");
  const MotionClip n = take(300, 100, "n.c3d"), shorter = take(300, 120, "e.c3d");
  EXPECT_EQ(error_of([&] { phoneme_time_map(neutral_labels(), emotional_labels(), n, shorter); }),
            "phoneme_warp: labels 'e.TextGrid:phones' run to 3.200 s but take 'e.c3d' lasts "
            "2.500 s (300 frames at 120 fps): the label track is longer than the motion");
}

TEST(PhonemeWarp, MalformedTracksNameTheInterval) {
  PhonemeTrack bad = neutral_labels();
  bad.intervals[3].start = 0.700;
  const MotionClip n = take(300, 100, "n.c3d"), e = take(384, 120, "e.c3d");
  EXPECT_EQ(error_of([&] { phoneme_time_map(bad, emotional_labels(), n, e); }),
            "phoneme_warp: labels 'n.TextGrid:phones': interval 3 ('L') starts at 0.700 s, before "
            "the previous one ends");
}

}  // namespace
}  // namespace fetrans
