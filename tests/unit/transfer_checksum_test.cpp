// The model file's checksum: FNV-1a over the canonical JSON (sorted keys, compact) without the
// checksum field; same training twice gives the same bytes; hand edits are refused.
#include <gtest/gtest.h>

#include "fetrans/io/atomic_file.hpp"
#include "transfer_test_corpus.hpp"

namespace fetrans {
namespace {

using testing::error_of;

TEST(ContentChecksum, KnownAnswersAndKeyOrderDoesNotMatter) {
  // Known answers computed independently (Python) for the texts {"a":1,"b":[true,null]} and "".
  EXPECT_EQ(content_checksum(nlohmann::json::parse(R"({"b": [true, null], "a": 1})")), "fnv1a64:595cf28929e773ea");
  EXPECT_EQ(content_checksum(nlohmann::json::parse(R"({"a":1,"b":[true,null],"checksum":"x"})")),
            "fnv1a64:595cf28929e773ea");  // the field itself is left out
  EXPECT_NE(content_checksum(nlohmann::json::parse(R"({"a":2,"b":[true,null]})")), "fnv1a64:595cf28929e773ea");
}

TEST(ModelChecksum, SameTrainingTwiceGivesTheSameBytes) {
  const auto dir = testing::fresh_temp_dir("checksum-determinism");
  testing::small_lr_model().save((dir / "a.json").string());
  testing::small_lr_model().save((dir / "b.json").string());
  EXPECT_EQ(read_file((dir / "a.json").string()), read_file((dir / "b.json").string()));
}

TEST(ModelChecksum, AHandEditedFileIsRefusedButARewrittenOneIsNot) {
  const auto dir = testing::fresh_temp_dir("checksum-edit");
  const std::string path = (dir / "m.json").string();
  testing::small_lr_model().save(path);
  const nlohmann::json doc = nlohmann::json::parse(read_file(path));
  EXPECT_EQ(doc["version"], TransferModel::kFormatVersion);
  EXPECT_EQ(doc["checksum"], content_checksum(doc));

  nlohmann::json edited = doc;
  edited["to"] = "sad";
  write_file_atomically(path, edited.dump());
  EXPECT_NE(error_of<ParseError>([&] { TransferModel::load(path); }).find(path + ": checksum mismatch: edited by hand or corrupt"),
            std::string::npos);

  // The same values pretty-printed (as a JSON tool would rewrite it) still verify.
  write_file_atomically(path, doc.dump(2));
  EXPECT_EQ(TransferModel::load(path).to(), "happy");

  nlohmann::json unsigned_doc = doc;
  unsigned_doc.erase("checksum");
  write_file_atomically(path, unsigned_doc.dump());
  EXPECT_EQ(error_of<ParseError>([&] { TransferModel::load(path); }), path + ": checksum missing: edited by hand or corrupt");
  // Format version 1 predates the checksum: such a file loads without one.
  unsigned_doc["version"] = 1;
  write_file_atomically(path, unsigned_doc.dump());
  EXPECT_EQ(TransferModel::load(path).to(), "happy");
}

TEST(ModelChecksum, ANewerFormatVersionIsNamed) {
  const auto dir = testing::fresh_temp_dir("checksum-newer");
  const std::string path = (dir / "m.json").string();
  nlohmann::json doc = testing::small_lr_model().to_json();
  doc["version"] = TransferModel::kFormatVersion + 1;
  write_file_atomically(path, doc.dump());
  EXPECT_NE(error_of<InvalidArgument>([&] { TransferModel::load(path); })
                .find("model format version " + std::to_string(TransferModel::kFormatVersion + 1) + " is newer"),
            std::string::npos);
}

}  // namespace
}  // namespace fetrans
