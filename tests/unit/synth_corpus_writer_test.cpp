#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/io/textgrid.hpp"
#include "fetrans/synth/corpus_writer.hpp"
#include "test_support.hpp"

namespace fetrans::synth {
namespace {

namespace fs = std::filesystem;

SynthParams tiny() {
  SynthParams p = synth_preset("tiny");
  p.seed = static_cast<std::int64_t>(fetrans::testing::test_seed());
  return p;
}

TEST(SynthCorpusWriter, FilesReadBackWithTheReaders) {
  const fs::path dir = fetrans::testing::fresh_temp_dir("synth-writer") / "corpus";
  const SynthParams p = tiny();
  const Corpus written = write_synth_corpus(dir.string(), p);
  const Corpus corpus = load_corpus(dir.string());
  ASSERT_EQ(corpus.takes.size(), 5u);  // 2 sentences x (neutral, happy) + 1 sad
  EXPECT_EQ(corpus.marker_set.names.size(), 103u);
  EXPECT_EQ(corpus.marker_set.stabilisation.size(), 16u);
  EXPECT_EQ(corpus.marker_set.group("stable"), corpus.marker_set.stabilisation);
  EXPECT_GT(corpus.metadata["noise_floor_mm"].get<double>(), 0.2);
  EXPECT_EQ(corpus.metadata["params"]["seed"].get<std::int64_t>(), p.seed);
  EXPECT_EQ(pairs(corpus, "neutral", "happy").size(), 2u);

  const SynthGenerator generator(p);
  for (std::size_t i = 0; i < corpus.takes.size(); ++i) {
    const Take& entry = corpus.takes[i];
    const SynthTake take = generator.generate(generator.takes()[i]);
    ASSERT_EQ(entry.id, take.id);
    const MotionClip clip = read_motion(corpus.path_of(entry.motion_file));
    ASSERT_EQ(clip.frames(), take.motion.frames());
    EXPECT_EQ(clip.marker_names, take.motion.marker_names);
    EXPECT_EQ(clip.gap_count(), take.motion.gap_count());
    // Integer C3D storage: coordinates within half a scale step (< 0.01 mm) of the take.
    double worst = 0.0;
    for (Index f = 0; f < clip.frames(); ++f)
      for (Index c = 0; c < clip.data.cols(); ++c)
        if (!std::isnan(take.motion.data(f, c)))
          worst = std::max(worst, std::abs(clip.data(f, c) - take.motion.data(f, c)));
    EXPECT_LT(worst, 0.01);
    const auto tiers = read_textgrid(corpus.path_of(entry.label_file));
    ASSERT_EQ(tiers.size(), 2u);
    EXPECT_EQ(tiers[0].name, "words");
    EXPECT_EQ(tiers[1].name, "phones");
    ASSERT_EQ(tiers[1].intervals.size(), take.phones.intervals.size());
    for (std::size_t k = 0; k < tiers[1].intervals.size(); ++k) {
      EXPECT_EQ(tiers[1].intervals[k].label, take.phones.intervals[k].label);
      EXPECT_NEAR(tiers[1].intervals[k].start, take.phones.intervals[k].start, 1e-9);
    }
    const auto truth = nlohmann::json::parse(read_file(corpus.path_of(entry.ground_truth_file)));
    EXPECT_EQ(truth["format"], "fetrans-synth-truth");
    EXPECT_EQ(truth["neutral_twin"], take.truth.neutral_twin);
    ASSERT_EQ(truth["head_pose"]["rotation_wxyz"].size(), static_cast<std::size_t>(clip.frames()));
    // JSON doubles read back exactly.
    EXPECT_EQ(truth["head_pose"]["translation_mm"][3][1].get<double>(), take.truth.head_pose.translation(3, 1));
    EXPECT_EQ(truth["time_map"]["neutral_time_s"].size(), static_cast<std::size_t>(clip.frames()));
    EXPECT_EQ(truth["phones"].size(), take.truth.phones.size());
  }
  EXPECT_EQ(written.takes.size(), corpus.takes.size());
}

TEST(SynthCorpusWriter, SameSeedSameFiles) {
  const fs::path base = fetrans::testing::fresh_temp_dir("synth-same");
  SynthParams p = tiny();
  p.sentences = 1;
  p.extra_sentences = 0;
  p.format = MotionFormat::Trc;
  write_synth_corpus((base / "a").string(), p);
  p.threads = 1;
  write_synth_corpus((base / "b").string(), p);
  for (const char* name : {"spk0_sen000_happy.trc", "spk0_sen000_happy.TextGrid",
                           "truth/spk0_sen000_happy.json", "markerset.json"})
    EXPECT_EQ(read_file((base / "a" / name).string()), read_file((base / "b" / name).string())) << name;
}

TEST(SynthCorpusWriter, ReplacesACorpusButRefusesOtherFolders) {
  const fs::path base = fetrans::testing::fresh_temp_dir("synth-refuse");
  SynthParams p = tiny();
  p.sentences = 1;
  p.extra_sentences = 0;
  p.format = MotionFormat::Csv;
  write_synth_corpus((base / "c").string(), p);
  p.emotions = "neutral";
  write_synth_corpus((base / "c").string(), p);  // a corpus: replaced as a whole
  EXPECT_EQ(load_corpus((base / "c").string()).takes.size(), 1u);
  EXPECT_FALSE(fs::exists(base / "c" / "spk0_sen000_happy.csv"));
  write_synth_corpus((base / "e").string() + "/", p);  // a trailing separator names the same folder
  EXPECT_EQ(load_corpus((base / "e").string()).takes.size(), 1u);
  fs::create_directories(base / "mine");
  std::ofstream(base / "mine" / "notes.txt") << "precious";
  try {
    write_synth_corpus((base / "mine").string(), p);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("not empty"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file((base / "mine" / "notes.txt").string()), "precious");
  p.dims = 2;
  p.format = MotionFormat::C3d;
  EXPECT_THROW(write_synth_corpus((base / "d").string(), p), InvalidArgument);
  EXPECT_FALSE(fs::exists(base / "d"));
  // Only the corpora are left: no temporary folders.
  for (const auto& e : fs::directory_iterator(base))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST(SynthCorpusWriter, TwoDimensionalCsvTakes) {
  const fs::path dir = fetrans::testing::fresh_temp_dir("synth-2d") / "c";
  SynthParams p = tiny();
  p.sentences = 1;
  p.extra_sentences = 0;
  p.dims = 2;
  p.format = MotionFormat::Csv;
  const Corpus corpus = write_synth_corpus(dir.string(), p);
  EXPECT_EQ(corpus.dims, 2);
  const MotionClip clip = read_motion(corpus.path_of(corpus.takes[0].motion_file));
  EXPECT_EQ(clip.dims, 2);
  EXPECT_EQ(clip.data.cols(), 206);
}

TEST(SynthCorpusWriter, DefaultCorpusIsGeneratedOnceIntoTheCache) {
  // The default preset is large; the cache key is what matters here, so point the cache at a
  // folder that already holds a (tiny) corpus under the default name and check it is reused.
  const fs::path cache = fetrans::testing::fresh_temp_dir("synth-cache");
  const fs::path expected = cache / "fetrans" / ("corpus-v" + std::to_string(kGeneratorVersion) + "-5");
  SynthParams p = tiny();
  p.sentences = 1;
  p.extra_sentences = 0;
  p.format = MotionFormat::Csv;
  write_synth_corpus(expected.string(), p);
  ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  std::ostringstream log;
  EXPECT_EQ(default_corpus_dir(5, &log), expected.string());
  const std::string said = log.str();
  EXPECT_NE(said.find("using the default synthetic corpus"), std::string::npos) << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1);  // one line
  ::unsetenv("XDG_CACHE_HOME");
}

}  // namespace
}  // namespace fetrans::synth
