// TransferOptions::intensity, hold_out(), align_time_map() and compare_with_truth().
#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/transfer/truth.hpp"
#include "transfer_test_corpus.hpp"

namespace fetrans {
namespace {

using testing::error_of;

MotionClip neutral_take(const std::string& sentence = "000") {
  return read_motion(testing::small_emotion_corpus().path_of("spk0_sen" + sentence + "_neutral.c3d"));
}

HeadFixedTransfer at_intensity(const TransferModel& model, const MotionClip& take, double a) {
  TransferOptions options;
  options.intensity = a;
  return model.transfer_head_fixed(take, options);
}

TEST(Intensity, ZeroGivesTheStabilisedInputAndOneTheModelsOutput) {
  const TransferModel model = testing::small_lr_model();
  const MotionClip take = neutral_take();
  const HeadFixedTransfer zero = at_intensity(model, take, 0.0);
  EXPECT_EQ((zero.output.data - zero.input.data).norm(), 0.0);
  EXPECT_EQ(zero.input.data, model.input_side().prepare(take).stabilised.data);
  const HeadFixedTransfer one = at_intensity(model, take, 1.0);
  EXPECT_EQ((one.output.data - model.transfer(take).data).norm(), 0.0);  // the default is 1
  EXPECT_GT((one.output.data - one.input.data).norm(), 0.0);
}

TEST(Intensity, TheChangeScalesLinearly) {
  const TransferModel model = testing::small_lr_model();
  const MotionClip take = neutral_take("001");
  const MatrixXd base = at_intensity(model, take, 0.0).output.data;
  const MatrixXd change = at_intensity(model, take, 1.0).output.data - base;
  for (const double a : {0.25, 0.5, 1.5, 2.0}) {
    // Positions are ~100 mm: 1e-12 relative is a few ulps of the blend's arithmetic.
    EXPECT_EIGEN_NEAR(at_intensity(model, take, a).output.data, MatrixXd(base + a * change), 1e-12) << a;
  }
  // With the head motion put back, the blend happens before it: same pose on both.
  TransferOptions options;
  options.intensity = 0.5;
  options.keep_head_motion = true;
  const MotionClip with_head = model.transfer(take, options);
  const HeadFixedTransfer half = at_intensity(model, take, 0.5);
  EXPECT_EIGEN_NEAR(with_head.data, apply_head_motion(half.output, half.pose).data, 1e-12);
}

TEST(Intensity, OutsideZeroToTwoIsRefused) {
  const TransferModel model = testing::small_lr_model();
  TransferOptions options;
  options.intensity = 2.5;
  EXPECT_NE(error_of<InvalidArgument>([&] { model.transfer(neutral_take(), options); }).find("intensity (2.5)"),
            std::string::npos);
  options.intensity = -0.1;
  EXPECT_THROW(model.transfer(neutral_take(), options), InvalidArgument);
}

TEST(HoldOut, LeavesEveryEmotionOfTheSentenceOut) {
  const Corpus& corpus = testing::small_emotion_corpus();
  const Corpus by_prefix = hold_out(corpus, {"spk0_sen000"});
  EXPECT_EQ(by_prefix.takes.size(), corpus.takes.size() - 3);  // neutral, happy and sad
  for (const auto& take : by_prefix.takes) EXPECT_EQ(take.id.rfind("spk0_sen000_", 0), std::string::npos) << take.id;
  EXPECT_EQ(hold_out(corpus, {"spk0_sen001_happy", "spk0_sen002"}).takes.size(), corpus.takes.size() - 6);
  EXPECT_EQ(pairs(by_prefix, "neutral", "sad").size(), 3u);
  EXPECT_NE(error_of<InvalidArgument>([&] { hold_out(corpus, {"spk9_sen000"}); }).find("no take 'spk9_sen000'"),
            std::string::npos);
}

TEST(Truth, ANeutralTakeComparedWithItselfAtIntensityZeroIsZero) {
  const TransferModel model = testing::small_lr_model();
  const MotionClip take = neutral_take("002");
  const TruthComparison self = compare_with_truth(model, at_intensity(model, take, 0.0), take);
  EXPECT_EQ(self.alignment, "dtw (no labels for both takes)");
  // DTW of a clip with itself is the identity, and both sides stabilise alike: only rounding.
  EXPECT_LT(self.rms_mm, 1e-9);
  EXPECT_EQ(self.truth.frames(), take.frames());
}

TEST(Truth, TheTransferIsCloserToTheTruthThanTheInputIs) {
  // The held-out sentence: the model never saw it.
  const Corpus corpus = hold_out(testing::small_emotion_corpus(), {"spk0_sen003"});
  const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", testing::small_pipeline(), AlignParams());
  const TransferModel model = TransferModel::train(prepared, "lr", ModelChoice(), "neutral", "happy");
  const Corpus& all = testing::small_emotion_corpus();
  const MotionClip take = read_motion(all.path_of("spk0_sen003_neutral.c3d"));
  const MotionClip truth = read_motion(all.path_of("spk0_sen003_happy.c3d"));
  const PhonemeTrack labels = read_phones(all.path_of("spk0_sen003_neutral.TextGrid"));
  const PhonemeTrack truth_labels = read_phones(all.path_of("spk0_sen003_happy.TextGrid"));
  const TruthComparison transferred = compare_with_truth(model, at_intensity(model, take, 1.0), truth, &labels, &truth_labels);
  const TruthComparison unchanged = compare_with_truth(model, at_intensity(model, take, 0.0), truth, &labels, &truth_labels);
  EXPECT_EQ(transferred.alignment, "labels");
  EXPECT_LT(transferred.rms_mm, unchanged.rms_mm);
}

TEST(AlignTimeMap, MethodLabelsWithoutTracksIsRefused) {
  const MotionClip take = testing::small_lr_model().input_side().prepare(neutral_take()).stabilised;
  AlignParams params;
  params.method = AlignMethod::Labels;
  std::string how;
  EXPECT_EQ(error_of<InvalidArgument>([&] { align_time_map(take, take, nullptr, nullptr, params, how); }),
            "no labels for both takes (align: labels)");
  params.method = AlignMethod::Dtw;
  const VectorXd map = align_time_map(take, take, nullptr, nullptr, params, how);
  EXPECT_EQ(how, "dtw");
  EXPECT_EIGEN_NEAR(map, VectorXd(VectorXd::LinSpaced(take.frames(), 0, static_cast<double>(take.frames() - 1))), 1e-12);
}

}  // namespace
}  // namespace fetrans
