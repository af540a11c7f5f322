// TransferModel::train with checkpoints, resume and cancellation: a resumed run gives the same
// model file bytes as the uninterrupted one.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

#include "fetrans/io/atomic_file.hpp"
#include "transfer_test_corpus.hpp"

namespace fetrans {
namespace {

using testing::error_of;

ModelChoice small_iotrbm() {
  ModelChoice c;
  c.iotrbm.hidden_units = 4;
  c.training.epochs = 5;
  c.training.patience = 0;
  c.training.seed = static_cast<std::int64_t>(testing::test_seed());
  c.generation.gibbs_steps = 3;
  return c;
}

const PreparedPairs& happy_pairs() {
  static const PreparedPairs prepared =
      prepare_pairs(testing::small_emotion_corpus(), "neutral", "happy", testing::small_pipeline(), AlignParams());
  return prepared;
}

// The checkpoint of a one-epoch training.
TransferCheckpoint one_epoch_checkpoint() {
  std::optional<TransferCheckpoint> taken;
  TransferTrainingHooks hooks;
  hooks.checkpoint_every = 1;
  hooks.checkpoint = [&](const TransferCheckpoint& c) { taken = c; };
  ModelChoice one_epoch = small_iotrbm();
  one_epoch.training.epochs = 1;
  TransferModel::train(happy_pairs(), "iotrbm", one_epoch, "neutral", "happy", hooks);
  if (!taken) throw std::logic_error("no checkpoint after one epoch");
  return *taken;
}

TEST(TransferCheckpoint, AResumedRunSavesTheSameBytesAsAnUninterruptedOne) {
  const auto dir = testing::fresh_temp_dir("transfer-checkpoint");
  TransferModel::train(happy_pairs(), "iotrbm", small_iotrbm(), "neutral", "happy").save((dir / "whole.json").string());

  // Stop after epoch 3 as Ctrl-C would, with a checkpoint every 2 epochs.
  std::vector<int> epochs;
  TransferTrainingHooks hooks;
  hooks.checkpoint_every = 2;
  hooks.checkpoint = [&](const TransferCheckpoint& c) {
    epochs.push_back(c.trainer.epoch);
    TransferCheckpoint with_config = c;
    with_config.configuration = {{"note", "from the test"}};
    with_config.save((dir / "run.checkpoint.json").string());
  };
  std::atomic<bool> cancel{false};
  hooks.cancel = &cancel;
  hooks.progress = [&](const TrainingProgress& p) {
    if (p.epoch == 3) cancel = true;  // seen after the next minibatch
    return true;
  };
  const TransferModel stopped = TransferModel::train(happy_pairs(), "iotrbm", small_iotrbm(), "neutral", "happy", hooks);
  EXPECT_EQ(stopped.metadata()["training_stop"], "cancelled");
  EXPECT_EQ(epochs, std::vector<int>{2});

  const TransferCheckpoint checkpoint = TransferCheckpoint::load((dir / "run.checkpoint.json").string());
  EXPECT_EQ(checkpoint.configuration["note"], "from the test");
  EXPECT_EQ(checkpoint.trainer.epoch, 2);
  TransferTrainingHooks resume;
  resume.resume_from = &checkpoint;
  TransferModel::train(happy_pairs(), "iotrbm", small_iotrbm(), "neutral", "happy", resume)
      .save((dir / "resumed.json").string());
  EXPECT_EQ(read_file((dir / "whole.json").string()), read_file((dir / "resumed.json").string()));
}

TEST(TransferCheckpoint, RefusesAnotherPairKindOrPipelineAndHooksOnModelsWithoutEpochs) {
  const TransferCheckpoint taken = one_epoch_checkpoint();

  TransferTrainingHooks resume;
  resume.resume_from = &taken;
  EXPECT_NE(error_of<InvalidArgument>([&] {
              TransferModel::train(happy_pairs(), "iotrbm", small_iotrbm(), "neutral", "sad", resume);
            }).find("the checkpoint is of a iotrbm model from neutral to happy"),
            std::string::npos);
  PipelineParams other = testing::small_pipeline();
  other.pca.n_components = 5;
  const PreparedPairs other_pairs = prepare_pairs(testing::small_emotion_corpus(), "neutral", "happy", other, AlignParams());
  EXPECT_NE(error_of<InvalidArgument>([&] {
              TransferModel::train(other_pairs, "iotrbm", small_iotrbm(), "neutral", "happy", resume);
            }).find("the checkpoint's pipelines differ"),
            std::string::npos);
  EXPECT_NE(error_of<InvalidArgument>([&] {
              TransferTrainingHooks hooks;
              hooks.checkpoint_every = 1;
              TransferModel::train(happy_pairs(), "lr", small_iotrbm(), "neutral", "happy", hooks);
            }).find("need a model trained by epochs (iotrbm), not 'lr'"),
            std::string::npos);
}

TEST(TransferCheckpoint, AnEditedCheckpointIsRefused) {
  const auto dir = testing::fresh_temp_dir("transfer-checkpoint-edit");
  const TransferCheckpoint taken = one_epoch_checkpoint();
  const std::string path = (dir / "c.json").string();
  taken.save(path);
  nlohmann::json doc = nlohmann::json::parse(read_file(path));
  doc["to"] = "sad";
  write_file_atomically(path, doc.dump());
  EXPECT_NE(error_of<ParseError>([&] { TransferCheckpoint::load(path); }).find("checksum mismatch"), std::string::npos);
}

}  // namespace
}  // namespace fetrans
