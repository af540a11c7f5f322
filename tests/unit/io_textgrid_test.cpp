#include "fetrans/io/textgrid.hpp"

#include <gtest/gtest.h>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

std::vector<LabelTier> sample_tiers() {
  LabelTier words{"words", false, {{0.0, 0.5, ""}, {0.5, 1.25, "say \"hi\""}, {1.25, 2.0, ""}}};
  LabelTier phones{"phones", false, {{0.0, 0.5, "sil"}, {0.5, 0.7, "S"}, {0.7, 1.25, "EY1"}, {1.25, 2.0, ""}}};
  LabelTier points{"brows", true, {{0.3, 0.3, "flash"}, {1.1, 1.1, "ü"}}};
  return {words, phones, points};
}

void expect_same(const std::vector<LabelTier>& a, const std::vector<LabelTier>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name);
    EXPECT_EQ(a[k].is_point_tier, b[k].is_point_tier);
    ASSERT_EQ(a[k].intervals.size(), b[k].intervals.size()) << a[k].name;
    for (std::size_t i = 0; i < a[k].intervals.size(); ++i) {
      // Times are written with round-trip precision: exactly equal.
      EXPECT_EQ(a[k].intervals[i].start, b[k].intervals[i].start);
      EXPECT_EQ(a[k].intervals[i].end, b[k].intervals[i].end);
      EXPECT_EQ(a[k].intervals[i].label, b[k].intervals[i].label);
    }
  }
}

TEST(TextGrid, LongFormatRoundTrip) {
  const auto path = (testing::fresh_temp_dir("textgrid-rt") / "take.TextGrid").string();
  write_textgrid(path, sample_tiers(), 0.0, 2.0);
  expect_same(read_textgrid(path), sample_tiers());
  const std::string text = read_file(path);
  EXPECT_EQ(text.rfind("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n", 0), 0u);
  EXPECT_NE(text.find("text = \"say \"\"hi\"\"\""), std::string::npos);
  EXPECT_NE(text.find("class = \"TextTier\""), std::string::npos);
}

const char* kShort =
    "File type = \"ooTextFile\"\n"
    "Object class = \"TextGrid\"\n"
    "\n"
    "0 ! a comment with \"quotes\" and numbers 12\n"
    "1.5\n"
    "<exists>\n"
    "2\n"
    "\"IntervalTier\"\n"
    "\"phones\"\n"
    "0\n1.5\n2\n"
    "0\n0.75\n\"\"\n"
    "0.75\n1.5\n\"a\"\"b\"\n"
    "\"TextTier\"\n\"marks\"\n0\n1.5\n1\n0.5\n\"m\"\n";

TEST(TextGrid, ShortFormatWithCommentsAndEscapes) {
  const auto tiers = parse_textgrid(kShort, "short.TextGrid");
  ASSERT_EQ(tiers.size(), 2u);
  EXPECT_EQ(tiers[0].name, "phones");
  ASSERT_EQ(tiers[0].intervals.size(), 2u);
  EXPECT_EQ(tiers[0].intervals[0].label, "");
  EXPECT_EQ(tiers[0].intervals[1].label, "a\"b");
  EXPECT_DOUBLE_EQ(tiers[0].intervals[1].start, 0.75);
  EXPECT_TRUE(tiers[1].is_point_tier);
  EXPECT_DOUBLE_EQ(tiers[1].intervals[0].start, 0.5);
  EXPECT_DOUBLE_EQ(tiers[1].intervals[0].end, 0.5);
}

std::string utf16(const std::string& ascii_and_utf8, bool big_endian) {
  // The test texts hold ASCII and "ü" (U+00FC) only.
  std::string out = big_endian ? "\xfe\xff" : "\xff\xfe";
  for (std::size_t i = 0; i < ascii_and_utf8.size(); ++i) {
    unsigned code = static_cast<unsigned char>(ascii_and_utf8[i]);
    if (code == 0xc3) code = 0xc0 + (static_cast<unsigned char>(ascii_and_utf8[++i]) & 0x3f);
    const char hi = static_cast<char>(code >> 8), lo = static_cast<char>(code & 0xff);
    out += big_endian ? std::string{hi, lo} : std::string{lo, hi};
  }
  return out;
}

TEST(TextGrid, Utf16WithByteOrderMarkAndUtf8Bom) {
  const std::string text = format_textgrid(sample_tiers(), 0.0, 2.0);
  expect_same(parse_textgrid(utf16(text, false), "le.TextGrid"), sample_tiers());
  expect_same(parse_textgrid(utf16(text, true), "be.TextGrid"), sample_tiers());
  expect_same(parse_textgrid("\xef\xbb\xbf" + text, "bom.TextGrid"), sample_tiers());
}

std::string error_of(const std::string& text) {
  try {
    parse_textgrid(text, "bad.TextGrid");
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "bad.TextGrid");
    EXPECT_TRUE(e.line().has_value()) << e.what();
    return e.what();
  }
  return "<no error>";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(TextGridBadInput, OverlapsAndBackwardsIntervalsGiveTheLine) {
  // Line 16 of kShort holds the second interval's xmin (0.75): make it start at 0.5.
  EXPECT_EQ(error_of(replaced(kShort, "0.75\n1.5\n\"a", "0.5\n1.5\n\"a")),
            "bad.TextGrid:16: tier 'phones': interval 2 starts at 0.5, before the previous "
            "interval ends (0.75)");
  EXPECT_EQ(error_of(replaced(kShort, "0\n0.75\n\"\"", "0\n-0.25\n\"\"")),
            "bad.TextGrid:14: tier 'phones': interval 1 goes backwards (0 to -0.25)");
}

TEST(TextGridBadInput, NonFiniteNumbersAndTruncation) {
  EXPECT_EQ(error_of(replaced(kShort, "0.75\n1.5\n\"a", "0.75\nnan\n\"a")),
            "bad.TextGrid:17: non-finite number 'nan'");
  EXPECT_EQ(error_of(replaced(kShort, "0.75\n1.5\n\"a", "0.75\ninf\n\"a")),
            "bad.TextGrid:17: non-finite number 'inf'");
  const std::string cut(kShort, std::string(kShort).find("\"TextTier\""));
  EXPECT_EQ(error_of(cut), "bad.TextGrid:19: expected a tier class (a string), found the end of the file");
  EXPECT_EQ(error_of(cut + "\"Interval"), "bad.TextGrid:19: string not closed by a '\"'");
  EXPECT_EQ(error_of("File type = \"ooTextFile\"\nObject class = \"Sound\"\n"),
            "bad.TextGrid:2: object class 'Sound', expected \"TextGrid\"");
  EXPECT_EQ(error_of("hello"), "bad.TextGrid:1: expected File type = \"ooTextFile\" (a string), "
                               "found the end of the file");
  EXPECT_EQ(error_of(std::string("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0 1 <exists> 1\n\"IntervalTier\" \"x\" 0 1 2.5\n")),
            "bad.TextGrid:4: expected the number of intervals or points (a count from 0 to 93), found 2.5");
}

TEST(TextGridBadInput, InvalidUtf8) {
  EXPECT_NE(error_of("File type = \"ooTextFile\"\n\xff\xff").find("bad.TextGrid:2: invalid UTF-8"),
            std::string::npos);
}

TEST(TextGrid, WriterRefusesOverlaps) {
  auto tiers = sample_tiers();
  tiers[1].intervals[2].start = 0.6;  // overlaps [0.5, 0.7]
  try {
    format_textgrid(tiers, 0.0, 2.0);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "write_textgrid: tier 'phones' interval 3 [0.6, 1.25] overlaps the "
                           "previous one or starts before xmin");
  }
  EXPECT_THROW(format_textgrid(sample_tiers(), 0.0, 1.0), InvalidArgument);  // past xmax
}

TEST(TextGrid, PhoneTierOfMfaGrids) {
  auto tiers = sample_tiers();
  const auto track = phone_tier(tiers, "a.TextGrid");
  EXPECT_EQ(track.intervals.size(), 4u);
  EXPECT_EQ(track.source, "a.TextGrid (tier phones)");
  tiers[1].name = "spk1 - phones";
  LabelTier other = tiers[1];
  other.name = "spk2 - phones";
  other.intervals.resize(1);
  tiers.push_back(other);
  EXPECT_EQ(phone_tier(tiers, "a.TextGrid").source, "a.TextGrid (tier spk1 - phones)");
  EXPECT_EQ(phone_tier(tiers, "a.TextGrid", "spk2").intervals.size(), 1u);
  try {
    phone_tier({tiers[0]}, "a.TextGrid");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "a.TextGrid: no 'phones' tier (tiers: 'words')");
  }
}

}  // namespace
}  // namespace fetrans
