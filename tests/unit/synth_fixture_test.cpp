#include <gtest/gtest.h>

#include <cmath>

#include "fetrans/io/corpus.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/synth/generator.hpp"
#include "test_support.hpp"

namespace fetrans::synth {
namespace {

TEST(SynthFixture, CommittedTinyCorpusMatchesTheGenerator) {
  const Corpus corpus = load_corpus(fetrans::testing::fixture_path("synth/tiny").string());
  ASSERT_EQ(corpus.takes.size(), 5u);
  EXPECT_EQ(corpus.marker_set.names.size(), 103u);
  ASSERT_EQ(corpus.metadata["generator_version"].get<int>(), kGeneratorVersion)
      << "the fixture is from another generator version: regenerate it (data/fixtures/synth/README.md)";
  SynthParams params;
  params_from_json(params, corpus.metadata["params"]);
  const SynthGenerator generator(params);
  const SynthTake take = generator.generate(generator.takes()[1]);
  ASSERT_EQ(take.id, corpus.takes[1].id);
  const MotionClip clip = read_motion(corpus.path_of(corpus.takes[1].motion_file));
  ASSERT_EQ(clip.frames(), take.motion.frames());
  EXPECT_EQ(clip.gap_count(), take.motion.gap_count());
  double worst = 0.0;
  for (Index f = 0; f < clip.frames(); ++f)
    for (Index c = 0; c < clip.data.cols(); ++c)
      if (!std::isnan(take.motion.data(f, c)))
        worst = std::max(worst, std::abs(clip.data(f, c) - take.motion.data(f, c)));
  // Integer C3D storage rounds to a scale step below 0.01 mm.
  EXPECT_LT(worst, 0.01) << "the generator's output changed: bump kGeneratorVersion and "
                            "regenerate the fixture (data/fixtures/synth/README.md)";
}

}  // namespace
}  // namespace fetrans::synth
