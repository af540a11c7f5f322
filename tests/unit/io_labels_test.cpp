#include "fetrans/io/labels.hpp"

#include <gtest/gtest.h>

#include "fetrans/core/errors.hpp"

namespace fetrans {
namespace {

PhonemeTrack track() {
  return {{{0.0, 0.1, ""}, {0.1, 0.2, "HH"}, {0.2, 0.3, "AH0"}, {0.3, 0.35, "sp"},
           {0.35, 0.5, "L"}, {0.5, 0.6, "OW1"}, {0.6, 0.7, "SIL"}, {0.7, 0.8, "spn"}},
          "take.TextGrid (tier phones)"};
}

std::vector<std::string> labels(const PhonemeTrack& t) {
  std::vector<std::string> out;
  for (const auto& i : t.intervals) out.push_back(i.label);
  return out;
}

TEST(Labels, SilenceFilterDropsEmptySilSpSpn) {
  const auto speech = without_silence(track());
  EXPECT_EQ(labels(speech), (std::vector<std::string>{"HH", "AH0", "L", "OW1"}));
  EXPECT_EQ(speech.source, track().source);
  EXPECT_DOUBLE_EQ(speech.intervals[2].start, 0.35);
  EXPECT_TRUE(is_silence_label(" sil "));
  EXPECT_FALSE(is_silence_label("S"));
}

TEST(Labels, StressDigitsStripped) {
  EXPECT_EQ(strip_stress("AH0"), "AH");
  EXPECT_EQ(strip_stress("IY1"), "IY");
  EXPECT_EQ(strip_stress("ER2"), "ER");
  EXPECT_EQ(strip_stress("B"), "B");
  EXPECT_EQ(strip_stress("1"), "1");  // a label that is only a digit stays
  EXPECT_EQ(labels(with_stress_stripped(without_silence(track()))),
            (std::vector<std::string>{"HH", "AH", "L", "OW"}));
}

TEST(Labels, TrackLongerThanTheMotionIsRefused) {
  EXPECT_NO_THROW(check_track_fits(track(), 0.8, 0.0));
  EXPECT_NO_THROW(check_track_fits(track(), 0.79, 0.02));
  try {
    check_track_fits(track(), 0.5, 0.01);
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "take.TextGrid (tier phones)");
    EXPECT_STREQ(e.what(), "take.TextGrid (tier phones): labels end at 0.8 s, after the motion's "
                           "0.5 s (tolerance 0.01 s)");
  }
}

}  // namespace
}  // namespace fetrans
