#include "fetrans/io/lab.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/textgrid.hpp"

#include <gtest/gtest.h>

#include "fetrans/core/errors.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

std::vector<std::string> labels(const PhonemeTrack& t) {
  std::vector<std::string> out;
  for (const auto& i : t.intervals) out.push_back(i.label);
  return out;
}

TEST(Lab, HtkTimesInHundredNanoseconds) {
  const auto t = parse_lab("0 850000 pau\n850000 2850000 p -12.5\n\n2850000 3600000 l\n///\n0 1 other\n", "a.lab");
  EXPECT_EQ(labels(t), (std::vector<std::string>{"pau", "p", "l"}));
  EXPECT_DOUBLE_EQ(t.intervals[1].start, 0.085);
  EXPECT_DOUBLE_EQ(t.intervals[2].end, 0.36);
  EXPECT_EQ(t.source, "a.lab");
  EXPECT_EQ(sniff_lab("0 850000 pau\n"), LabFormat::Htk);
}

TEST(Lab, HtsFullContextReducedToThePhone) {
  const std::string text =
      "0 2050000 x^x-sil+ao=th@x_x/A:0_0_0/B:x-x-x@x-x&x-x#x-x$x-x\n"
      "2050000 3400000 sil^sil-ao+th=er@1_2/A:0_0_0/B:1-1-2@1-2\n";
  EXPECT_EQ(sniff_lab(text), LabFormat::HtsFullContext);
  EXPECT_EQ(labels(parse_lab(text, "hts.lab")), (std::vector<std::string>{"sil", "ao"}));
  EXPECT_EQ(hts_phone("a^b-c+d=e@1"), "c");
  EXPECT_EQ(hts_phone("pau"), "pau");
}

TEST(Lab, EspsEndTimesAfterTheHeader) {
  const std::string text = "signal a0001\nseparator ;\nnfields 1\n#\n 0.110 125 pau\n 0.23 125 hh\n0.4 125 ah ax\n";
  EXPECT_EQ(sniff_lab(text), LabFormat::Esps);
  const auto t = parse_lab(text, "f.lab");
  EXPECT_EQ(labels(t), (std::vector<std::string>{"pau", "hh", "ah ax"}));
  EXPECT_DOUBLE_EQ(t.intervals[0].start, 0.0);
  EXPECT_DOUBLE_EQ(t.intervals[1].start, 0.11);
  EXPECT_DOUBLE_EQ(t.intervals[2].end, 0.4);
}

TEST(Lab, SecondsLabelTracks) {
  const auto t = parse_lab("0.0\t0.5\tsil\n0.5\t0.75\tAH0\n", "s.lab");
  EXPECT_EQ(sniff_lab("0.0\t0.5\tsil\n"), LabFormat::Seconds);
  EXPECT_DOUBLE_EQ(t.intervals[1].end, 0.75);
}

std::string error_of(const std::string& text) {
  try {
    parse_lab(text, "bad.lab");
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.lab");
    return e.what();
  }
  return "<no error>";
}

TEST(LabBadInput, UntimedTranscriptIsRecognised) {
  EXPECT_EQ(sniff_lab("montreal forced aligner\n"), LabFormat::Transcript);
  EXPECT_EQ(error_of("montreal forced aligner\n"),
            "bad.lab: an untimed transcript (words without times, as the Montreal Forced Aligner "
            "takes as input), not a timed label file: align it first and read the aligner's TextGrid");
  EXPECT_EQ(error_of("  \n"), "bad.lab: empty label file");
}

TEST(LabBadInput, OverlapsNonFiniteAndShortLinesGiveTheLine) {
  EXPECT_EQ(error_of("0 100 a\n50 200 b\n"),
            "bad.lab:2: segment 'b' starts at 5e-06 s, before the previous one ends (1e-05 s)");
  EXPECT_EQ(error_of("0 100 a\n200 150 b\n"), "bad.lab:2: segment 'b' goes backwards (2e-05 to 1.5e-05 s)");
  EXPECT_EQ(error_of("0.0 0.5 a\n0.5 nan b\n"), "bad.lab:2: end time 'nan' is not finite");
  EXPECT_EQ(error_of("0 100 a\n100 200\n"), "bad.lab:2: expected 'start end label', found '100 200'");
  EXPECT_EQ(error_of("#\n0.5 125 a\n0.25 125 b\n"), "bad.lab:3: segment 'b' goes backwards (0.5 to 0.25 s)");
}

TEST(Lab, WriteReadRoundTrip) {
  const auto path = (testing::fresh_temp_dir("lab-rt") / "a.lab").string();
  const PhonemeTrack t{{{0.0, 0.085, "pau"}, {0.085, 0.2851234, "p"}}, "x"};
  write_lab(path, t);
  const auto back = read_lab(path);
  ASSERT_EQ(back.intervals.size(), 2u);
  EXPECT_EQ(labels(back), labels(t));
  EXPECT_NEAR(back.intervals[1].end, 0.2851234, 0.5e-7);  // rounded to 100 ns
  EXPECT_THROW(write_lab(path, PhonemeTrack{{{0.0, 0.1, "two words"}}, ""}), InvalidArgument);
}

TEST(LabelIo, ReadPhonesByExtension) {
  const auto dir = testing::fresh_temp_dir("label-io");
  const PhonemeTrack t{{{0.0, 0.5, "sil"}, {0.5, 1.0, "AH0"}}, ""};
  write_lab((dir / "a.lab").string(), t);
  write_textgrid((dir / "a.TextGrid").string(), {{"phones", false, t.intervals}}, 0.0, 1.0);
  EXPECT_EQ(labels(read_phones((dir / "a.lab").string())), labels(t));
  const auto from_grid = read_phones((dir / "a.TextGrid").string());
  EXPECT_EQ(labels(from_grid), labels(t));
  EXPECT_EQ(from_grid.source, (dir / "a.TextGrid").string() + " (tier phones)");
  try {
    read_phones("x.srt");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "x.srt: unknown label file extension '.srt', expected .TextGrid or .lab");
  }
}

}  // namespace
}  // namespace fetrans
