#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fetrans/core/errors.hpp"
#include "fetrans/synth/phonetics.hpp"
#include "test_support.hpp"

namespace fetrans::synth {
namespace {

TEST(SynthPhonetics, LexiconIsLargeAndCoversEveryArpabetPhone) {
  EXPECT_GE(lexicon().size(), 300u);
  std::set<std::string> seen;
  for (const Word& w : lexicon())
    for (const auto& ph : w.phones) seen.insert(phone_base(ph));
  EXPECT_EQ(arpabet_phones().size(), 39u);
  for (const auto& ph : arpabet_phones()) EXPECT_TRUE(seen.count(ph)) << ph;
}

TEST(SynthPhonetics, LooksUpWordsCaseInsensitively) {
  const Word& w = lookup_word("Measure");
  EXPECT_EQ(w.phones, (std::vector<std::string>{"M", "EH1", "ZH", "ER0"}));
  EXPECT_FALSE(w.function_word);
  EXPECT_TRUE(lookup_word("the").function_word);
  try {
    lookup_word("xylophonic");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'xylophonic'"), std::string::npos) << e.what();
  }
}

TEST(SynthPhonetics, PhoneInfoAndStress) {
  EXPECT_EQ(phone_base("ah0"), "AH");
  EXPECT_EQ(phone_stress("AH1"), 1);
  EXPECT_EQ(phone_stress("T"), -1);
  EXPECT_EQ(phone_info("P").viseme, Viseme::Bilabial);
  EXPECT_EQ(phone_info("UW1").viseme, Viseme::CloseRounded);
  EXPECT_THROW(phone_info("QX"), InvalidArgument);
}

TEST(SynthPhonetics, SentenceFromText) {
  const Sentence s = sentence_from_text(4, "The boy saw a ship, today.");
  ASSERT_EQ(s.words.size(), 6u);
  EXPECT_EQ(s.words[1].text, "boy");
  EXPECT_EQ(s.words[4].phones, (std::vector<std::string>{"SH", "IH1", "P"}));
  EXPECT_THROW(sentence_from_text(0, " ,. "), InvalidArgument);
}

TEST(SynthPhonetics, SentencesAreDeterministicPrefixStableAndBalanced) {
  const auto seed = fetrans::testing::test_seed();
  const auto a = make_sentences(seed, 60), b = make_sentences(seed, 20), c = make_sentences(seed + 1, 20);
  ASSERT_EQ(a.size(), 60u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(a[i].text, b[i].text) << i;
  int differ = 0;
  for (int i = 0; i < 20; ++i) differ += a[i].text != c[i].text;
  EXPECT_GT(differ, 15);
  // Balanced: in 60 sentences every phone occurs, the rarest at least twice.
  std::map<std::string, int> count;
  for (const auto& s : a) {
    EXPECT_GE(s.words.size(), 4u);
    EXPECT_LE(s.words.size(), 9u);
    for (const auto& w : s.words)
      for (const auto& ph : w.phones) ++count[phone_base(ph)];
  }
  for (const auto& ph : arpabet_phones()) EXPECT_GE(count[ph], 2) << ph;
}

}  // namespace
}  // namespace fetrans::synth
