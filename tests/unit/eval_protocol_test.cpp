#include "fetrans/eval/protocol.hpp"

#include <gtest/gtest.h>

#include <mutex>

#include "eigen_near.hpp"
#include "fetrans/baselines/linear.hpp"
#include "fetrans/baselines/trivial.hpp"
#include "fetrans/core/random.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

// Eight 3D markers: three rigid "skull" markers that never move (so stabilisation is the
// identity) and five face markers moving smoothly; the emotional twin is a fixed affine
// change of the neutral face (plus a little noise when asked), so the truth is known.
std::vector<AlignedPair> make_pairs(int count, double emotional_noise, std::uint64_t seed) {
  std::vector<AlignedPair> pairs;
  const std::vector<std::string> names{"skull1", "skull2", "skull3", "a", "b", "c", "d", "e"};
  for (int n = 0; n < count; ++n) {
    RandomStream rng(seed, {static_cast<std::uint64_t>(n)});
    const Index T = 40 + static_cast<Index>(rng.below(20));
    MotionClip neutral;
    neutral.marker_names = names;
    neutral.data.resize(T, 24);
    const double phase = rng.uniform() * 6.28, speed = 0.1 + 0.1 * rng.uniform();
    for (Index t = 0; t < T; ++t) {
      neutral.data.row(t).head(9) << 0, 0, 0, 100, 0, 0, 0, 100, 0;
      for (Index m = 3; m < 8; ++m)
        for (Index a = 0; a < 3; ++a)
          neutral.data(t, m * 3 + a) =
              10.0 * m + 5.0 * std::sin(speed * t * (1 + 0.3 * a) + phase + m) + rng.normal() * 0.05;
    }
    MotionClip emotional = neutral;
    emotional.data.rightCols(15) = 1.2 * neutral.data.rightCols(15);
    emotional.data.rightCols(15).array() += 3.0;
    for (Index t = 0; t < T; ++t)
      for (Index c = 9; c < 24; ++c) emotional.data(t, c) += emotional_noise * rng.normal();
    pairs.push_back({"pair" + std::to_string(n), neutral, emotional});
  }
  return pairs;
}

Pipeline side_pipeline(const MotionClip& reference, int components) {
  PipelineParams params;
  params.pca.n_components = components;
  params.stabilise.reference_frame = 0;
  Pipeline pipe(MarkerRoles{{"skull1", "skull2", "skull3"}, {}, {}}, params);
  pipe.fit_stabiliser(reference);
  return pipe;
}

ModelEntry lr_entry() {
  return {"lr", [](const SplitContext&) { return std::make_unique<LrModel>(); }};
}
ModelEntry copy_entry() {
  return {"copy_input", [](const SplitContext& ctx) {
            auto [linear, offset] = copy_input_map(ctx.input, ctx.output);
            return std::make_unique<CopyInputModel>(linear, offset);
          }};
}
ModelEntry zero_velocity_entry() {
  return {"zero_velocity", [](const SplitContext&) { return std::make_unique<ZeroVelocityModel>(); }};
}

TEST(Protocol, TablesHaveTheRightShapeAndTheKnownAnswers) {
  const auto pairs = make_pairs(12, 0.0, testing::test_seed());
  const auto in = side_pipeline(pairs[0].neutral, 15), out = side_pipeline(pairs[0].neutral, 15);
  SplitParams splits;
  splits.splits = 3;
  EvalParams params;
  const auto result = evaluate(pairs, in, out, {lr_entry(), copy_entry(), zero_velocity_entry()}, splits, params);
  ASSERT_EQ(result.conditions.size(), 10u);  // clean + 3 targets × 3 sigmas
  EXPECT_EQ(result.conditions[0].label(), "clean");
  EXPECT_EQ(result.conditions[1].label(), "input σ=0.01");
  ASSERT_EQ(result.rms.size(), 10u);
  ASSERT_EQ(result.rms[0].size(), 3u);
  ASSERT_EQ(result.rms[0][0].size(), 3u);
  for (const auto& condition : result.rms)
    for (const auto& model : condition)
      for (const auto& cell : model) EXPECT_TRUE(std::isfinite(cell.mean));
  // The emotional face is an affine image of the neutral one and 15 components keep all 15
  // moving dimensions, so LR recovers it up to rounding (tolerance 1e-6 mm).
  EXPECT_LT(result.over_splits(0, 0).mean, 1e-6);
  // Copying the neutral face misses by the affine change: about 0.2·|x| + 3 per axis, > 1 mm.
  EXPECT_GT(result.over_splits(0, 1).mean, 1.0);
  EXPECT_GT(result.over_splits(0, 2).mean, 1.0);
  // LR ignores the output history: noise on the history alone changes nothing.
  for (std::size_t c = 0; c < result.conditions.size(); ++c)
    if (result.conditions[c].target == NoiseTarget::History)
      EXPECT_DOUBLE_EQ(result.over_splits(c, 0).mean, result.over_splits(0, 0).mean);
  // ...and noise on the input grows the error with sigma.
  EXPECT_LT(result.over_splits(1, 0).mean, result.over_splits(2, 0).mean);
  EXPECT_LT(result.over_splits(2, 0).mean, result.over_splits(3, 0).mean);
}

// A model that records what it is given: the protocol must hand it exactly the first
// given_frames true output frames and the full input.
class SpyModel : public SequenceModel {
 public:
  struct Seen {
    Index input_rows, given_rows;
    MatrixXd given;
  };
  explicit SpyModel(std::vector<Seen>* seen, std::mutex* mutex) : seen_(seen), mutex_(mutex) {}
  std::string kind() const override { return "spy"; }
  int input_order() const override { return 4; }
  int output_order() const override { return 6; }
  void fit(const SequenceSet<double>& train) override { output_dims_ = train.output_dims(); }
  MatrixXd predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                            const Eigen::Ref<const MatrixXd>& initial_output,
                            std::uint64_t) const override {
    std::lock_guard<std::mutex> lock(*mutex_);
    seen_->push_back({input.rows(), initial_output.rows(), initial_output});
    MatrixXd out = MatrixXd::Zero(input.rows(), output_dims_);
    out.topRows(initial_output.rows()) = initial_output;
    return out;
  }
  nlohmann::ordered_json to_json() const override { return {}; }

 private:
  std::vector<Seen>* seen_;
  std::mutex* mutex_;
  Index output_dims_ = 0;
};

TEST(Protocol, ModelsSeeOnlyTheGivenTrueFrames) {
  const auto pairs = make_pairs(8, 0.5, testing::test_seed() + 1);
  const auto in = side_pipeline(pairs[0].neutral, 10), out = side_pipeline(pairs[0].neutral, 10);
  std::vector<SpyModel::Seen> seen;
  std::mutex mutex;
  ModelEntry spy{"spy", [&](const SplitContext&) { return std::make_unique<SpyModel>(&seen, &mutex); }};
  SplitParams splits;
  splits.splits = 1;
  splits.test_size = 2;
  EvalParams params;
  params.noise_levels = "";
  const auto result = evaluate(pairs, in, out, {spy}, splits, params);
  ASSERT_EQ(seen.size(), 2u);
  for (const auto& s : seen) EXPECT_EQ(s.given_rows, 6);
  // With no noise, the given frames are the encoded truth's first six frames.
  Pipeline fitted_out = out;
  std::vector<MotionClip> train_clips;
  for (Index i : result.splits[0].train) train_clips.push_back(pairs[static_cast<std::size_t>(i)].emotional);
  fitted_out.fit_features(train_clips);
  std::vector<MatrixXd> expected;
  for (Index i : result.splits[0].test)
    expected.push_back(fitted_out.encode(pairs[static_cast<std::size_t>(i)].emotional).topRows(6));
  bool matched_first = false;
  for (const auto& s : seen) matched_first |= (s.given - expected[0]).norm() < 1e-12;
  EXPECT_TRUE(matched_first);
  for (const auto& s : seen) EXPECT_TRUE(s.input_rows == pairs[static_cast<std::size_t>(result.splits[0].test[0])].neutral.frames() ||
                                         s.input_rows == pairs[static_cast<std::size_t>(result.splits[0].test[1])].neutral.frames());
}

TEST(Protocol, SameResultOnOneAndTwoThreads) {
  const auto pairs = make_pairs(10, 0.5, testing::test_seed() + 2);
  const auto in = side_pipeline(pairs[0].neutral, 8), out = side_pipeline(pairs[0].neutral, 8);
  SplitParams splits;
  splits.splits = 2;
  EvalParams params;
  params.threads = 1;
  const auto one = evaluate(pairs, in, out, {lr_entry(), zero_velocity_entry()}, splits, params);
  params.threads = 2;
  const auto two = evaluate(pairs, in, out, {lr_entry(), zero_velocity_entry()}, splits, params);
  for (std::size_t c = 0; c < one.rms.size(); ++c)
    for (std::size_t m = 0; m < one.rms[c].size(); ++m)
      for (std::size_t s = 0; s < one.rms[c][m].size(); ++s)
        EXPECT_EQ(one.rms[c][m][s].mean, two.rms[c][m][s].mean);
}

TEST(Protocol, BadParametersAndPairsAreRefused) {
  auto pairs = make_pairs(6, 0.5, testing::test_seed() + 3);
  const auto in = side_pipeline(pairs[0].neutral, 8), out = side_pipeline(pairs[0].neutral, 8);
  SplitParams splits;
  EvalParams params;
  params.noise_levels = "0.1,abc";
  try {
    evaluate(pairs, in, out, {lr_entry()}, splits, params);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "EvalParams: noise_levels: 'abc' is not a positive number (expected e.g. 0.01,0.1,1)");
  }
  params = EvalParams();
  params.noise_targets = "input,output";
  EXPECT_THROW(evaluate(pairs, in, out, {lr_entry()}, splits, params), InvalidArgument);
  params = EvalParams();
  pairs[2].emotional.data.conservativeResize(pairs[2].emotional.frames() - 1, Eigen::NoChange);
  try {
    evaluate(pairs, in, out, {lr_entry()}, splits, params);
    FAIL() << "no exception";
  } catch (const ShapeError& e) {
    EXPECT_NE(std::string(e.what()).find("pair 'pair2' has"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fetrans
