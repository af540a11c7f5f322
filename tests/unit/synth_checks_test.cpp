// The checks docs/CORPUS.md asks of the generator, run with the library's own preprocessing:
// stabilisation recovers the true head pose, and label-based alignment the true time map.
#include <gtest/gtest.h>

#include <cmath>

#include "fetrans/io/labels.hpp"
#include "fetrans/preprocess/phoneme_warp.hpp"
#include "fetrans/preprocess/stabilise.hpp"
#include "fetrans/synth/corpus_writer.hpp"
#include "fetrans/synth/generator.hpp"
#include "test_support.hpp"

namespace fetrans::synth {
namespace {

SynthParams params_for_checks() {
  SynthParams p = synth_preset("tiny");
  p.sentences = 2;
  p.emotions = "neutral,happy,angry";
  p.extra_sentences = 0;
  p.gap_rate = 0.0;  // the fits below need every stable marker in every frame
  p.seed = static_cast<std::int64_t>(fetrans::testing::test_seed());
  return p;
}

MarkerRoles roles() {
  const MarkerSet set = synth_marker_set();
  MarkerRoles r;
  r.stable = set.stabilisation;
  r.upper_lip = {"UIN_C", "UIN_1_L", "UIN_1_R"};
  r.lower_lip = {"LIN_C", "LIN_1_L", "LIN_1_R"};
  return r;
}

TEST(SynthChecks, StabilisationRecoversTheTrueHeadPose) {
  const SynthParams p = params_for_checks();
  SynthGenerator g(p);
  for (int sentence = 0; sentence < p.sentences; ++sentence) {
    const SynthTake neutral = g.generate({0, sentence, Emotion::Neutral});
    Stabiliser stabiliser(roles());
    stabiliser.fit(neutral.motion);
    const Index r = stabiliser.reference_frame();
    const Eigen::Matrix3d R_ref = neutral.truth.head_pose.rotation_matrix(r);
    const Eigen::Vector3d T_ref = neutral.truth.head_pose.translation.row(r).transpose();
    for (Emotion e : {Emotion::Neutral, Emotion::Happy, Emotion::Angry}) {
      const SynthTake take = g.generate({0, sentence, e});
      const StabiliseResult result = stabiliser.apply(take.motion);
      double worst_deg = 0.0, sum_deg2 = 0.0, sum = 0.0;
      Index cells = 0;
      for (Index t = 0; t < take.motion.frames(); ++t) {
        // The fitted A_t should be R_t R_ref^T: head coordinates are the reference frame's.
        const Eigen::Matrix3d truth = take.truth.head_pose.rotation_matrix(t) * R_ref.transpose();
        const Eigen::Matrix3d fitted = result.pose.rotation_at(t);
        const double angle = Eigen::AngleAxisd(fitted.transpose() * truth).angle() * 180.0 / 3.14159265358979323846;
        worst_deg = std::max(worst_deg, angle);
        sum_deg2 += angle * angle;
        // Every marker against the noise-free face placed in the reference pose.
        for (Index m = 0; m < kMarkerCount; ++m) {
          const Eigen::Vector3d expected =
              R_ref * take.truth.head_fixed.block<1, 3>(t, m * 3).transpose() + T_ref;
          sum += (result.clip.data.block<1, 3>(t, m * 3).transpose() - expected).squaredNorm();
          cells += 3;
        }
      }
      // CORPUS.md: rotation error well under a degree; the issue: < 0.5 degrees (RMS over the
      // frames; single frames reach about 0.5 degrees, from the noise (sd 0.2 mm per axis) and
      // skin slide (0.25 mm RMS per axis) of the 16 stable markers, in this frame and in the
      // reference frame).
      const double frames = static_cast<double>(take.motion.frames());
      const double rms_deg = std::sqrt(sum_deg2 / frames);
      EXPECT_LT(rms_deg, 0.5) << take.id;
      EXPECT_LT(worst_deg, 1.0) << take.id;
      // Every marker lands within half a millimetre (RMS per axis) of the noise-free face: a
      // wrong pose convention would be off by millimetres to centimetres.
      const double rms = std::sqrt(sum / static_cast<double>(cells));
      EXPECT_LT(rms, 0.5) << take.id;
      // The fit's own residual (RMS 3D distance of the stable markers to the reference) is at
      // the level of what moves them apart: noise and slide in both frames,
      // sqrt(2 * 3 * (0.2^2 + 0.25^2)) = 0.78 mm. The slide is slow, so a take's realised
      // amplitude varies: allow 1.5 times that; a non-rigid marker in the set would add mm.
      const double level = std::sqrt(2.0 * 3.0 * (p.noise_mm * p.noise_mm + 0.25 * 0.25));
      EXPECT_LT(result.residual.mean(), 1.5 * level) << take.id;
      RecordProperty(take.id + "_rotation_error_rms_deg", std::to_string(rms_deg));
      RecordProperty(take.id + "_rotation_error_max_deg", std::to_string(worst_deg));
      RecordProperty(take.id + "_marker_error_mm", std::to_string(rms));
      RecordProperty(take.id + "_fit_residual_mm", std::to_string(result.residual.mean()));
    }
  }
}

TEST(SynthChecks, LabelAlignmentRecoversTheTrueTimeMap) {
  const SynthParams p = params_for_checks();
  SynthGenerator g(p);
  for (int sentence = 0; sentence < p.sentences; ++sentence) {
    const SynthTake neutral = g.generate({0, sentence, Emotion::Neutral});
    for (Emotion e : {Emotion::Happy, Emotion::Angry}) {
      const SynthTake take = g.generate({0, sentence, e});
      const PhonemeTrack nl{neutral.phones.intervals, neutral.id};
      const PhonemeTrack el{take.phones.intervals, take.id};
      const VectorXd map = phoneme_time_map(nl, el, neutral.motion, take.motion);
      // The true map in the same direction: neutral time -> emotional frame.
      const MatrixXd& knots = take.truth.time_knots;
      double sum = 0.0;
      for (Index t = 0; t < map.size(); ++t) {
        const double tn = static_cast<double>(t) / p.fps;
        Index i = 0;
        while (i + 2 < knots.rows() && knots(i + 1, 1) <= tn) ++i;
        const double span = knots(i + 1, 1) - knots(i, 1);
        const double te = knots(i, 0) + (span > 0 ? (tn - knots(i, 1)) / span : 0.0) * (knots(i + 1, 0) - knots(i, 0));
        sum += (map[t] - te * p.fps) * (map[t] - te * p.fps);
      }
      // Both takes' labels carry aligner errors (sd 12 ms per boundary): the map is off by
      // about a frame, not more than two.
      const double rms_frames = std::sqrt(sum / static_cast<double>(map.size()));
      EXPECT_LT(rms_frames, 2.0) << take.id;
      RecordProperty(take.id + "_time_map_rms_frames", std::to_string(rms_frames));
    }
  }
}

}  // namespace
}  // namespace fetrans::synth
