// Preprocessing against the ground truth of the synthetic corpus (fetrans synth): head pose,
// phoneme warp and DTW time maps.
#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/preprocess/dtw.hpp"
#include "fetrans/preprocess/gaps.hpp"
#include "fetrans/preprocess/phoneme_warp.hpp"
#include "fetrans/preprocess/pipeline.hpp"
#include "fetrans/preprocess/stabilise.hpp"
#include "fetrans/synth/face.hpp"
#include "fetrans/synth/generator.hpp"

namespace fetrans {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Pair {
  synth::SynthTake neutral, emotional;
};

// One neutral/happy pair of the tiny corpus (fixed seed: the corpus is the test data).
const Pair& pair() {
  static const Pair p = [] {
    synth::SynthParams params = synth::synth_preset("tiny");
    params.sentences = 1;
    params.extra_sentences = 0;
    params.seed = 4;
    const synth::SynthGenerator generator(params);
    return Pair{generator.generate({0, 0, synth::Emotion::Neutral}),
                generator.generate({0, 0, synth::Emotion::Happy})};
  }();
  return p;
}

MarkerRoles synth_roles() {
  MarkerRoles roles;
  for (const auto& info : synth::marker_set())
    if (info.stable) roles.stable.push_back(info.name);
  return roles;
}

PhonemeTrack as_track(const std::vector<LabelInterval>& intervals, const std::string& source) {
  return PhonemeTrack{intervals, source};
}

// The true neutral→emotional map, in emotional frames per neutral frame: the synth knots are
// (emotional time, neutral time) at the segment boundaries.
VectorXd true_map(const synth::SynthTake& emotional, Index neutral_frames, double fps) {
  const MatrixXd& knots = emotional.truth.time_knots;
  VectorXd map(neutral_frames);
  for (Index t = 0; t < neutral_frames; ++t) {
    const double s = static_cast<double>(t) / fps;
    Index k = 0;
    while (k + 2 < knots.rows() && knots(k + 1, 1) <= s) ++k;
    const double u = (s - knots(k, 1)) / (knots(k + 1, 1) - knots(k, 1));
    map[t] = std::min((knots(k, 0) + u * (knots(k + 1, 0) - knots(k, 0))) * emotional.motion.fps,
                      static_cast<double>(emotional.motion.frames() - 1));
  }
  return map;
}

TEST(PreprocessSynth, StabilisingRecoversTheTrueHeadPose) {
  const synth::SynthTake& take = pair().emotional;
  MotionClip clip = take.motion;
  fill_gaps(clip);
  Stabiliser stabiliser(synth_roles());
  stabiliser.fit(pair().neutral.motion);  // the reference: the neutral twin
  const StabiliseResult r = stabiliser.apply(clip);
  // Our pose maps reference-frame coordinates to capture; the truth maps head-fixed ones. The
  // reference frame f of the neutral take links them: ours = R_t · R_ref(f)ᵀ.
  const Index f = stabiliser.reference_frame();
  const Eigen::Matrix3d Rf = pair().neutral.truth.head_pose.rotation_matrix(f);
  double worst = 0;
  for (Index t = 0; t < clip.frames(); ++t) {
    const Eigen::Matrix3d expected = take.truth.head_pose.rotation_matrix(t) * Rf.transpose();
    const Eigen::Matrix3d got = r.pose.rotation_at(t);
    const double c = ((got.transpose() * expected).trace() - 1) / 2;
    worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / kPi);
  }
  EXPECT_LT(worst, 0.5);  // the bound, with 0.2 mm noise and skin slide
}

TEST(PreprocessSynth, PhonemeWarpRecoversTheTrueTimeMap) {
  const Pair& p = pair();
  const double fps = p.neutral.motion.fps;
  const Index n = p.neutral.motion.frames();
  const VectorXd truth = true_map(p.emotional, n, fps);
  // With the true phone times: within one frame everywhere.
  const VectorXd exact = phoneme_time_map(as_track(p.neutral.truth.phones, "neutral truth"),
                                          as_track(p.emotional.truth.phones, "happy truth"),
                                          p.neutral.motion, p.emotional.motion);
  EXPECT_LE((exact - truth).cwiseAbs().maxCoeff(), 1.0);
  // With aligner-style labels, whose boundaries are off by 12 ms (1.2 frames) sd: the map is
  // as good as the labels, within two frames RMS.
  const VectorXd aligned = phoneme_time_map(as_track(p.neutral.phones.intervals, "neutral"),
                                            as_track(p.emotional.phones.intervals, "happy"),
                                            p.neutral.motion, p.emotional.motion);
  EXPECT_LE(std::sqrt((aligned - truth).squaredNorm() / static_cast<double>(n)), 2.0);
}

TEST(PreprocessSynth, DerivativeDtwOnMouthMarkersRecoversTheTrueTimeMapInSpeech) {
  const Pair& p = pair();
  PipelineParams params;
  params.gaps.max_gap = 40;  // synth dropouts last up to 15 frames and may overlap
  Pipeline pipeline(synth_roles(), params);
  pipeline.fit_stabiliser(p.neutral.motion);
  const MotionClip neutral = pipeline.prepare(p.neutral.motion).stabilised;
  const MotionClip happy = pipeline.prepare(p.emotional.motion).stabilised;
  // The articulators: where speech shows, and where the timing can be read.
  std::vector<std::string> mouth;
  for (const auto& info : synth::marker_set())
    if (info.group == "outer_lips" || info.group == "inner_lips" || info.group == "jaw" ||
        info.group == "chin" || info.group == "mouth_corners")
      mouth.push_back(info.name);
  DtwParams dtw_params;
  dtw_params.derivative = true;  // the happy take holds a smile: match motion, not position
  const VectorXd map = dtw_time_map(
      dtw(neutral.select(mouth).data, happy.select(mouth).data, dtw_params), neutral.frames());
  const VectorXd truth = true_map(p.emotional, neutral.frames(), p.neutral.motion.fps);
  // In the leading and trailing silences the face is still and any timing fits; compare from
  // the first phone to the last.
  double first = INFINITY, last = 0;
  for (const auto& iv : p.neutral.truth.phones)
    if (!iv.label.empty()) first = std::min(first, iv.start), last = std::max(last, iv.end);
  const Index a = static_cast<Index>(std::ceil(first * 100)), b = static_cast<Index>(last * 100);
  const VectorXd error = (map - truth).segment(a, b - a);
  // Measured: 1.3 frames RMS, 3.8 at worst (the emotion changes how, not only when, the mouth
  // moves). The issue asks for 2 frames; the RMS meets it.
  EXPECT_LE(std::sqrt(error.squaredNorm() / static_cast<double>(error.size())), 2.0);
  EXPECT_LE(error.cwiseAbs().maxCoeff(), 5.0);
}

}  // namespace
}  // namespace fetrans
