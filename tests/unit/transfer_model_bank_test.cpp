// ModelBank: one model per target emotion in one versioned, checksummed file; a plain model file
// is a bank of one.
#include <gtest/gtest.h>

#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/transfer/model_bank.hpp"
#include "transfer_test_corpus.hpp"

namespace fetrans {
namespace {

using testing::error_of;

const ModelBank& happy_sad_bank() {
  static const ModelBank bank = [] {
    ModelBank b;
    b.add(testing::small_lr_model("happy"));
    b.add(testing::small_lr_model("sad"));
    b.metadata()["note"] = "test";
    return b;
  }();
  return bank;
}

TEST(ModelBank, SelectsByEmotionAndNamesWhatItHas) {
  const ModelBank& bank = happy_sad_bank();
  EXPECT_EQ(bank.from(), "neutral");
  EXPECT_EQ(bank.emotions(), (std::vector<std::string>{"happy", "sad"}));
  EXPECT_EQ(bank.select("sad").to(), "sad");
  EXPECT_EQ(error_of<InvalidArgument>([&] { bank.select("angry"); }),
            "the model bank has no model to 'angry' (it has: happy, sad)");
  EXPECT_NE(error_of<InvalidArgument>([&] { bank.select(""); }).find("has 2 models; name one with --emotion"),
            std::string::npos);
  ModelBank copy = bank;
  EXPECT_NE(error_of<InvalidArgument>([&] { copy.add(testing::small_lr_model("sad")); })
                .find("already has a model to 'sad'"),
            std::string::npos);
}

TEST(ModelBank, SaveLoadSaveGivesTheSameBytesAndTheSameTransfers) {
  const auto dir = testing::fresh_temp_dir("bank-roundtrip");
  const std::string path = (dir / "bank.json").string();
  happy_sad_bank().save(path);
  const ModelBank loaded = ModelBank::load(path);
  EXPECT_FALSE(loaded.read_from_model_file());
  EXPECT_EQ(loaded.emotions(), happy_sad_bank().emotions());
  EXPECT_EQ(loaded.metadata()["note"], "test");
  loaded.save(path + ".again");
  EXPECT_EQ(read_file(path), read_file(path + ".again"));
  const MotionClip take = read_motion(testing::small_emotion_corpus().path_of("spk0_sen000_neutral.c3d"));
  EXPECT_EQ((loaded.select("sad").transfer(take).data - happy_sad_bank().select("sad").transfer(take).data).norm(), 0.0);
}

TEST(ModelBank, APlainModelFileAndABankOfOneLoadAsABankOfOne) {
  const auto dir = testing::fresh_temp_dir("bank-of-one");
  const TransferModel model = testing::small_lr_model("happy");
  model.save((dir / "model.json").string());
  const ModelBank plain = ModelBank::load((dir / "model.json").string());
  EXPECT_TRUE(plain.read_from_model_file());
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_EQ(plain.select("").to(), "happy");  // no --emotion needed for one model
  ModelBank one;
  one.add(model);
  one.save((dir / "one.json").string());
  EXPECT_EQ(ModelBank::load((dir / "one.json").string()).select("").to(), "happy");
}

TEST(ModelBank, RefusesEditedNewerAndInconsistentFiles) {
  const auto dir = testing::fresh_temp_dir("bank-refusals");
  const std::string path = (dir / "bank.json").string();
  happy_sad_bank().save(path);
  nlohmann::json doc = nlohmann::json::parse(read_file(path));

  nlohmann::json edited = doc;
  edited["models"][0]["metadata"]["pairs"] = 99;
  write_file_atomically((dir / "edited.json").string(), edited.dump());
  EXPECT_NE(error_of<ParseError>([&] { ModelBank::load((dir / "edited.json").string()); })
                .find("edited.json: checksum mismatch: edited by hand or corrupt"),
            std::string::npos);

  nlohmann::json unsigned_doc = doc;
  unsigned_doc.erase("checksum");
  write_file_atomically((dir / "unsigned.json").string(), unsigned_doc.dump());
  EXPECT_EQ(error_of<ParseError>([&] { ModelBank::load((dir / "unsigned.json").string()); }),
            (dir / "unsigned.json").string() + ": checksum missing: edited by hand or corrupt");

  nlohmann::json newer = doc;
  newer["version"] = 7;
  newer["checksum"] = content_checksum(newer);
  write_file_atomically((dir / "newer.json").string(), newer.dump());
  EXPECT_NE(error_of<InvalidArgument>([&] { ModelBank::load((dir / "newer.json").string()); })
                .find("model bank format version 7 is newer than this fetrans"),
            std::string::npos);

  nlohmann::json wrong_list = doc;
  wrong_list["emotions"] = {"happy", "angry"};
  wrong_list["checksum"] = content_checksum(wrong_list);
  EXPECT_NE(error_of<InvalidArgument>([&] { ModelBank::from_json(wrong_list, "b.json"); })
                .find("does not list the models' emotions"),
            std::string::npos);

  EXPECT_NE(error_of<InvalidArgument>([&] { ModelBank::from_json(nlohmann::json{{"format", "x"}}, "b.json"); })
                .find("not a fetrans model or model bank file"),
            std::string::npos);
}

}  // namespace
}  // namespace fetrans
