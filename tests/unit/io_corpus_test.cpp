#include "fetrans/io/corpus.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/motion_io.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

namespace fs = std::filesystem;

Take take(const std::string& speaker, const std::string& sentence, const std::string& emotion) {
  Take t;
  t.id = speaker + "_" + sentence + "_" + emotion;
  t.speaker = speaker;
  t.sentence_id = sentence;
  t.sentence_text = "the \"quick\" fox";
  t.emotion = emotion;
  t.intensity = emotion == "neutral" ? 0.0 : 0.8;
  t.motion_file = t.id + ".c3d";
  t.label_file = t.id + ".TextGrid";
  t.ground_truth_file = "truth/" + t.id + ".json";
  return t;
}

Corpus sample_corpus() {
  Corpus c;
  c.fps = 100;
  c.dims = 3;
  c.marker_set.names = {"ForeheadL", "ForeheadR", "NoseBridge", "LipUpper", "LipLower"};
  c.marker_set.groups = {{"stable", {"ForeheadL", "ForeheadR", "NoseBridge"}},
                         {"lips", {"LipUpper", "LipLower"}},
                         {"forehead", {"ForeheadL", "ForeheadR"}}};
  c.marker_set.stabilisation = {"ForeheadL", "ForeheadR", "NoseBridge"};
  c.takes = {take("s1", "001", "neutral"), take("s1", "001", "happy"), take("s1", "002", "neutral"),
             take("s2", "001", "happy"), take("s2", "001", "neutral"), take("s1", "003", "happy")};
  c.metadata["seed"] = 42;
  c.metadata["noise_floor_mm"] = 0.25;
  return c;
}

TEST(Corpus, SaveLoadRoundTrip) {
  const auto dir = testing::fresh_temp_dir("corpus-rt") / "out";
  const Corpus c = sample_corpus();
  save_corpus(dir.string(), c);
  const Corpus back = load_corpus(dir.string());
  EXPECT_EQ(back.format, "fetrans-corpus");
  EXPECT_EQ(back.version, 1);
  EXPECT_EQ(back.fps, 100);
  EXPECT_EQ(back.dims, 3);
  EXPECT_EQ(back.root, dir.string());
  EXPECT_EQ(back.marker_set.names, c.marker_set.names);
  EXPECT_EQ(back.marker_set.groups, c.marker_set.groups);  // order kept
  EXPECT_EQ(back.marker_set.stabilisation, c.marker_set.stabilisation);
  EXPECT_EQ(back.metadata, c.metadata);
  ASSERT_EQ(back.takes.size(), c.takes.size());
  for (std::size_t i = 0; i < c.takes.size(); ++i) {
    EXPECT_EQ(back.takes[i].id, c.takes[i].id);
    EXPECT_EQ(back.takes[i].sentence_text, c.takes[i].sentence_text);
    EXPECT_EQ(back.takes[i].intensity, c.takes[i].intensity);
    EXPECT_EQ(back.takes[i].ground_truth_file, c.takes[i].ground_truth_file);
  }
  EXPECT_EQ(back.path_of("a.c3d"), (dir / "a.c3d").string());
  EXPECT_EQ(back.marker_set.group("lips"), (std::vector<std::string>{"LipUpper", "LipLower"}));
  EXPECT_THROW(back.marker_set.group("cheeks"), InvalidArgument);
  // Saving what was loaded gives the same bytes.
  const std::string first = read_file((dir / "corpus.json").string());
  save_corpus(dir.string(), back);
  EXPECT_EQ(read_file((dir / "corpus.json").string()), first);
}

TEST(Corpus, PairsTakesOfTheSameSpeakerAndSentence) {
  Corpus c = sample_corpus();
  Take repeat = take("s1", "001", "neutral");
  repeat.id += "_2";
  c.takes.push_back(repeat);
  const auto p = pairs(c, "neutral", "happy");
  ASSERT_EQ(p.size(), 2u);  // s1/001 and s2/001; s1/002 has no happy twin, the repeat no second
  EXPECT_EQ(p[0].from.id, "s1_001_neutral");
  EXPECT_EQ(p[0].to.id, "s1_001_happy");
  EXPECT_EQ(p[1].from.id, "s2_001_neutral");
  EXPECT_EQ(p[1].to.id, "s2_001_happy");
  EXPECT_TRUE(pairs(c, "neutral", "sad").empty());
}

TEST(Corpus, SaveRefusesInconsistentCorpora) {
  const auto dir = testing::fresh_temp_dir("corpus-bad-save").string();
  Corpus c = sample_corpus();
  c.takes[2].id = c.takes[0].id;
  EXPECT_THROW(save_corpus(dir, c), InvalidArgument);
  c = sample_corpus();
  c.marker_set.groups[1].second.push_back("Chin");
  try {
    save_corpus(dir, c);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), (dir + "/markerset.json: groups.lips: 'Chin' is not a marker").c_str());
  }
}

TEST(Corpus, DiscoversTakesByFileName) {
  const auto dir = testing::fresh_temp_dir("corpus-discover");
  MotionClip clip;
  clip.fps = 120;
  clip.marker_names = {"A", "B"};
  clip.data.setZero(3, 6);
  write_motion((dir / "anna_lee_s01_neutral.c3d").string(), clip);
  write_motion((dir / "anna_lee_s01_happy.csv").string(), clip);
  write_motion((dir / "bob_s01_happy.trc").string(), clip);
  write_file_atomically((dir / "anna_lee_s01_neutral.TextGrid").string(), std::string_view("x"));
  write_file_atomically((dir / "bob_s01_happy.lab").string(), std::string_view("x"));
  write_file_atomically((dir / "README.md").string(), std::string_view("not a take"));
  write_motion((dir / "calibration.c3d").string(), clip);  // not {speaker}_{sentence}_{emotion}

  const Corpus c = load_corpus(dir.string());
  ASSERT_EQ(c.takes.size(), 3u);
  EXPECT_EQ(c.takes[0].id, "anna_lee_s01_happy");
  EXPECT_EQ(c.takes[0].speaker, "anna_lee");
  EXPECT_EQ(c.takes[0].sentence_id, "s01");
  EXPECT_EQ(c.takes[0].label_file, "");
  EXPECT_EQ(c.takes[1].emotion, "neutral");
  EXPECT_EQ(c.takes[1].label_file, "anna_lee_s01_neutral.TextGrid");
  EXPECT_EQ(c.takes[2].label_file, "bob_s01_happy.lab");
  EXPECT_EQ(c.fps, 120);
  EXPECT_EQ(c.marker_set.names, clip.marker_names);
  EXPECT_EQ(c.metadata["discovered"], true);
  EXPECT_EQ(pairs(c, "neutral", "happy").size(), 1u);
}

TEST(Corpus, EmptyFolderSaysWhatItLookedFor) {
  const auto dir = testing::fresh_temp_dir("corpus-empty").string();
  try {
    load_corpus(dir);
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), dir);
    EXPECT_NE(std::string(e.what()).find("no corpus.json and no motion files named {speaker}_{sentence}_{emotion}"),
              std::string::npos);
  }
}

// Saves the sample corpus, applies `edit` to the text of corpus.json, and returns the message
// of the ParseError that loading gives.
std::string load_error(const std::string& name, const std::string& from, const std::string& to,
                       const char* file = "corpus.json") {
  const auto dir = testing::fresh_temp_dir("corpus-" + name);
  save_corpus(dir.string(), sample_corpus());
  const auto path = (dir / file).string();
  std::string text = read_file(path);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  write_file_atomically(path, text);
  try {
    load_corpus(dir.string());
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    const std::string what = e.what();
    return e.line() ? "line " + std::to_string(*e.line()) + ": " + e.detail() : what.substr(path.size() + 2);
  }
  return "<no error>";
}

TEST(CorpusBadInput, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(load_error("type", "\"emotion\": \"happy\"", "\"emotion\": 5"),
            "takes[1].emotion: expected a string, got 5");
  EXPECT_EQ(load_error("missing", "\"speaker\": \"s1\",", ""), "takes[0].speaker: missing");
  EXPECT_EQ(load_error("format", "fetrans-corpus", "other"),
            "format: expected \"fetrans-corpus\", got \"other\"");
  EXPECT_EQ(load_error("version", "\"version\": 1", "\"version\": 7"),
            "version: file format version 7 needs a newer fetrans (this one reads versions 1 to 1)");
  EXPECT_EQ(load_error("dup", "\"id\": \"s1_001_happy\"", "\"id\": \"s1_001_neutral\""),
            "takes[1].id: 's1_001_neutral' is also the id of takes[0]");
  EXPECT_EQ(load_error("dims", "\"dims\": 3", "\"dims\": 4"), "dims: expected 2 or 3, got 4");
  EXPECT_EQ(load_error("markers", "\"LipLower\"\n", "\"Chin\"\n", "markerset.json"),
            "groups.lips: 'LipLower' is not a marker");  // renamed in names, still in lips
  const std::string json = load_error("json", "\"fps\": 100", "\"fps\": 100,,");
  EXPECT_EQ(json.rfind("line 4: invalid JSON", 0), 0u) << json;
}

}  // namespace
}  // namespace fetrans
