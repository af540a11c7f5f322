// From a generated corpus to aligned pairs and the evaluation tables: the stages of the main job
// working together on data whose truth is known.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fetrans/baselines/linear.hpp"
#include "fetrans/baselines/trivial.hpp"
#include "fetrans/eval/protocol.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/model/iotrbm_model.hpp"
#include "fetrans/synth/corpus_writer.hpp"
#include "fetrans/synth/generator.hpp"
#include "fetrans/transfer/prepare.hpp"
#include "fetrans/transfer/transfer_model.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

// A small corpus, generated once for this test binary.
const std::string& small_corpus() {
  static const std::string dir = [] {
    const auto root = testing::fresh_temp_dir("transfer-pipeline");
    synth::SynthParams params = synth::synth_preset("tiny");
    params.sentences = 8;
    params.extra_sentences = 0;
    params.seed = 11;
    synth::write_synth_corpus((root / "corpus").string(), params);
    return (root / "corpus").string();
  }();
  return dir;
}

// The emotional frame whose true neutral time is t_neutral, by inverting the truth's
// (increasing) map of emotional frames to neutral times.
double true_emotional_frame(const std::vector<double>& neutral_time_of_frame, double t_neutral) {
  const auto& m = neutral_time_of_frame;
  if (t_neutral <= m.front()) return 0;
  for (std::size_t e = 1; e < m.size(); ++e)
    if (m[e] >= t_neutral) return static_cast<double>(e - 1) + (t_neutral - m[e - 1]) / (m[e] - m[e - 1]);
  return static_cast<double>(m.size() - 1);
}

PhonemeTrack true_phones(const nlohmann::json& truth) {
  PhonemeTrack track;
  for (const auto& p : truth.at("phones"))
    track.intervals.push_back({p.at("start").get<double>(), p.at("end").get<double>(), p.at("label").get<std::string>()});
  return track;
}

TEST(TransferPipeline, PairsAreAlignedByTheirLabelsToTheTrueTimeMap) {
  const Corpus corpus = load_corpus(small_corpus());
  const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", PipelineParams(), AlignParams());
  ASSERT_EQ(prepared.pairs.size(), 8u);
  const auto take_pairs = pairs(corpus, "neutral", "happy");
  double worst = 0, worst_true_labels = 0, sum_squared = 0;
  Index frames = 0;
  for (std::size_t i = 0; i < prepared.pairs.size(); ++i) {
    EXPECT_NE(prepared.alignment[i].find(": labels"), std::string::npos) << prepared.alignment[i];
    const auto& pair = prepared.pairs[i];
    EXPECT_EQ(pair.neutral.frames(), pair.emotional.frames());
    std::ifstream neutral_in(corpus.path_of(take_pairs[i].from.ground_truth_file));
    std::ifstream emotional_in(corpus.path_of(take_pairs[i].to.ground_truth_file));
    const auto neutral_truth = nlohmann::json::parse(neutral_in);
    const auto truth = nlohmann::json::parse(emotional_in);
    const auto map = truth.at("time_map").at("neutral_time_s").get<std::vector<double>>();
    // The same warp through the true phone times, to separate the method from the labels' jitter.
    const MotionClip emotional_take = read_motion(corpus.path_of(take_pairs[i].to.motion_file));
    const VectorXd exact = phoneme_time_map(true_phones(neutral_truth), true_phones(truth), pair.neutral,
                                            emotional_take, PhonemeWarpParams());
    const VectorXd& ours = prepared.time_maps[i];
    for (Index t = 0; t < ours.size(); ++t) {
      const double expected = true_emotional_frame(map, t / corpus.fps);
      const double error = std::abs(ours(t) - expected);
      worst = std::max(worst, error);
      sum_squared += error * error;
      ++frames;
      worst_true_labels = std::max(worst_true_labels, std::abs(exact(t) - expected));
    }
  }
  const double rms = std::sqrt(sum_squared / static_cast<double>(frames));
  RecordProperty("alignment_rms_frames", std::to_string(rms));
  RecordProperty("alignment_worst_frames", std::to_string(worst));
  // Through the true phone times the warp is the true map but for the timing changes inside
  // phones that only the knots' linear pieces approximate: measured 0.11 frame; bound 0.25.
  EXPECT_LT(worst_true_labels, 0.25);
  // Through the aligner-style labels (boundary jitter of a few ms to tens of ms, like a forced
  // aligner's), the map is off by the jitter: measured (seed 11) RMS 1.16 frames, worst 4.66
  // frames at 100 fps; the bounds leave a little room: RMS < 1.5 frames, worst < 6 frames.
  EXPECT_LT(rms, 1.5) << "worst " << worst;
  EXPECT_LT(worst, 6.0) << "rms " << rms;
}

TEST(TransferPipeline, EvaluationOnTheGeneratedCorpusRanksTheTrivialBaselinesLast) {
  const Corpus corpus = load_corpus(small_corpus());
  PipelineParams pipeline;
  pipeline.pca.n_components = 10;
  const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", pipeline, AlignParams());
  std::vector<ModelEntry> models{
      {"lr", [](const SplitContext&) { return std::make_unique<LrModel>(); }},
      {"ar", [](const SplitContext&) { return std::make_unique<ArModel>(); }},
      {"iotrbm", [](const SplitContext&) {
         CdParams training;
         training.epochs = 3;
         GeneratorParams generation;
         generation.gibbs_steps = 5;
         return std::make_unique<IotrbmModel>(IotrbmParams(), training, generation);
       }},
      {"copy_input", [](const SplitContext& ctx) {
         auto [linear, offset] = copy_input_map(ctx.input, ctx.output);
         return std::make_unique<CopyInputModel>(linear, offset);
       }},
  };
  SplitParams splits;
  splits.splits = 2;
  EvalParams params;
  params.noise_levels = "1";
  params.noise_targets = "input";
  params.repeats = 1;
  const EvalResult result = evaluate(prepared.pairs, prepared.input_side, prepared.output_side, models, splits, params);
  for (std::size_t m = 0; m < models.size(); ++m)
    for (std::size_t c = 0; c < result.conditions.size(); ++c)
      EXPECT_TRUE(std::isfinite(result.over_splits(c, m).mean)) << result.models[m];
  // A learned linear map beats copying the neutral face: the corpus's emotion is not nothing.
  EXPECT_LT(result.over_splits(0, 0).mean, result.over_splits(0, 3).mean);
  EXPECT_GT(result.over_splits(0, 3).mean, 0.5);
}

TEST(TransferPipeline, TrainSaveLoadTransfer) {
  const Corpus corpus = load_corpus(small_corpus());
  PipelineParams pipeline;
  pipeline.pca.n_components = 10;
  const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", pipeline, AlignParams());
  ModelChoice params;
  params.training.epochs = 2;
  params.generation.gibbs_steps = 3;
  const auto dir = testing::fresh_temp_dir("transfer-model");
  const MotionClip take = read_motion(corpus.path_of(pairs(corpus, "neutral", "happy")[0].from.motion_file));
  for (const std::string kind : {"iotrbm", "ar", "lr"}) {
    const TransferModel model = TransferModel::train(prepared, kind, params, "neutral", "happy");
    EXPECT_EQ(model.metadata()["pairs"], 8);
    const std::string path = (dir / (kind + ".json")).string();
    model.save(path);
    const TransferModel loaded = TransferModel::load(path);
    loaded.save(path + ".again");
    EXPECT_EQ(read_file(path), read_file(path + ".again")) << kind;  // the same bytes

    const MotionClip out = loaded.transfer(take);
    EXPECT_EQ(out.frames(), take.frames());
    EXPECT_EQ(out.marker_names, prepared.input_side.marker_names());
    EXPECT_DOUBLE_EQ(out.fps, take.fps);
    EXPECT_TRUE(out.data.allFinite());
    // The loaded model transfers exactly like the trained one (same seed).
    EXPECT_EQ((model.transfer(take).data - out.data).norm(), 0.0) << kind;
    const MotionClip with_head = loaded.transfer(take, [] { TransferOptions o; o.keep_head_motion = true; return o; }());
    EXPECT_GT((with_head.data - out.data).norm(), 0.0);  // the head motion is back
  }
  MotionClip wrong = take.select({take.marker_names[0], take.marker_names[1], take.marker_names[2]});
  EXPECT_THROW(TransferModel::load((dir / "lr.json").string()).transfer(wrong), InvalidArgument);
}

TEST(TransferPipeline, APairWithAnUnfillableGapIsSkippedAndReported) {
  const auto dir = testing::fresh_temp_dir("skip-pair");
  synth::SynthParams params = synth::synth_preset("tiny");
  params.sentences = 3;
  params.extra_sentences = 0;
  params.gap_rate = 0.0;
  synth::write_synth_corpus((dir / "corpus").string(), params);
  Corpus corpus = load_corpus((dir / "corpus").string());
  // A 60-frame gap in one lip marker of one happy take: longer than max_gap (20).
  const Take victim = pairs(corpus, "neutral", "happy")[1].to;
  MotionClip clip = read_motion(corpus.path_of(victim.motion_file));
  clip.marker(clip.find_marker("LLIP_C")).middleRows(20, 60).setConstant(NAN);
  write_motion(corpus.path_of(victim.motion_file), clip);
  const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", PipelineParams(), AlignParams());
  EXPECT_EQ(prepared.pairs.size(), 2u);
  ASSERT_EQ(prepared.skipped.size(), 1u);
  EXPECT_NE(prepared.skipped[0].find(victim.id), std::string::npos) << prepared.skipped[0];
  EXPECT_NE(prepared.skipped[0].find("LLIP_C"), std::string::npos) << prepared.skipped[0];
}

TEST(TransferPipeline, ModelFilesThatAreNotOursAreRefused) {
  const auto dir = testing::fresh_temp_dir("model-files");
  write_file_atomically((dir / "broken.json").string(), "{\"format\": \"fetrans-model\",");
  EXPECT_THROW(TransferModel::load((dir / "broken.json").string()), ParseError);
  write_file_atomically((dir / "other.json").string(), R"({"format": "something-else"})");
  try {
    TransferModel::load((dir / "other.json").string());
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("not a fetrans model file"), std::string::npos) << e.what();
  }
  write_file_atomically((dir / "newer.json").string(), R"({"format": "fetrans-model", "version": 99})");
  try {
    TransferModel::load((dir / "newer.json").string());
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("model format version 99 is newer"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TransferModel::load((dir / "missing.json").string()), IoError);
}

}  // namespace
}  // namespace fetrans
