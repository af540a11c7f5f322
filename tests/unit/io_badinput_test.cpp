// The bad-input suite (issue 9): damaged files of every kind fetrans reads (C3D, TRC, CSV,
// TextGrid, .lab, model files, corpus manifests) and takes that do not fit a model. Each case
// must be refused with a fetrans error whose message is one line, names the file and the
// position (line or byte offset; the key or the marker where there is none), and says what was
// expected. The cases are a table; the test names list what the suite tries:
//   fetrans_io_tests --gtest_filter='*BadInput*' --gtest_list_tests
// and each case records the message it got (the `error` property of --gtest_output=xml).
// The readers' own tests (io_c3d_test.cpp, ...) check the details of each message; the seeded
// random damage is in io_robustness_test.cpp, and the fuzz targets in tests/fuzz/.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <regex>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/c3d.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/io/textgrid.hpp"
#include "fetrans/io/trc.hpp"
#include "fetrans/transfer/transfer_model.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

namespace fs = std::filesystem;

// ---- good files, damaged below -----------------------------------------------------------

MotionClip small_clip() {
  MotionClip clip;
  clip.fps = 100;
  clip.marker_names = {"A", "B"};
  clip.data.resize(4, 6);
  for (Index t = 0; t < 4; ++t)
    for (Index c = 0; c < 6; ++c) clip.data(t, c) = 10.0 * static_cast<double>(t) + static_cast<double>(c);
  return clip;
}

std::string good_c3d() {
  C3dFile f;
  f.clip = small_clip();
  return encode_c3d(f);
}

std::string good_trc() { return format_trc(small_clip(), "take.trc"); }
std::string good_csv() { return format_csv(small_clip()); }
std::string good_textgrid() {
  return format_textgrid({{"phones", false, {{0, 0.5, "a"}, {0.5, 1, "b"}}}}, 0, 1);
}

// Byte offset of the data of the C3D parameter `name` in a file written by encode_c3d (record:
// name length, group id, name, int16 offset to the next record, type, #dims, dims, data).
std::size_t parameter_data(const std::string& c3d, const std::string& name) {
  for (std::size_t at = 514; (at = c3d.find(name, at)) != std::string::npos; ++at)
    if (static_cast<std::size_t>(c3d[at - 2]) == name.size() && c3d[at - 1] > 0) {
      const std::size_t dims_at = at + name.size() + 3;
      return dims_at + 1 + static_cast<unsigned char>(c3d[dims_at]);
    }
  throw std::logic_error("no parameter " + name);
}

std::string patched(std::string bytes, std::size_t at, const std::string& with) {
  bytes.replace(at, with.size(), with);
  return bytes;
}

std::string float_bytes(float v) {
  std::string s(4, '\0');
  std::memcpy(s.data(), &v, 4);  // the test machine is little-endian, as Intel C3D files are
  return s;
}

std::string int16_bytes(std::uint16_t v) {
  return {static_cast<char>(v & 0xff), static_cast<char>(v >> 8)};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the good file");
  return text.replace(at, from.size(), to);
}

std::string first_lines(const std::string& text, int n) {
  std::size_t at = 0;
  for (int i = 0; i < n; ++i) at = text.find('\n', at) + 1;
  return text.substr(0, at);
}

// A small model trained on the tiny fixture corpus (AR, which needs a history of frames; 4
// components: about a second).
const TransferModel& tiny_model() {
  static const TransferModel model = [] {
    const Corpus corpus = load_corpus(testing::fixture_path("synth/tiny").string());
    PipelineParams pipeline;
    pipeline.pca.n_components = 4;
    const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", pipeline, AlignParams());
    return TransferModel::train(prepared, "ar", ModelChoice(), "neutral", "happy");
  }();
  return model;
}

// The model file as save() writes it (with its checksum), edited by hand.
std::string model_text(const std::function<void(nlohmann::ordered_json&)>& edit = {}) {
  static const std::string saved = [] {
    const std::string path = (testing::fresh_temp_dir("badinput-model") / "model.json").string();
    tiny_model().save(path);
    return read_file(path);
  }();
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(saved);
  if (edit) edit(j);
  return j.dump();
}

// A model file as fetrans 0.1 wrote it before checksums (format version 1).
void version_1(nlohmann::ordered_json& j) {
  j["version"] = 1;
  j.erase("checksum");
}

// The first {"rows", "cols", "data"} matrix object inside j.
nlohmann::ordered_json* first_matrix(nlohmann::ordered_json& j) {
  if (j.is_object() && j.contains("rows") && j.contains("cols") && j.contains("data")) return &j;
  if (j.is_structured())
    for (auto& child : j)
      if (auto* m = first_matrix(child)) return m;
  return nullptr;
}

// ---- the table ---------------------------------------------------------------------------

// Line, Byte: a ParseError with that position; File: a ParseError about the file as a whole
// (empty, or another kind of file); Named: another fetrans error that names a key or field.
enum class Where { Line, Byte, File, Named };

struct BadInput {
  const char* name;  // the test name
  const char* file;  // file name: its extension (or corpus.json) picks the reader
  std::function<std::string()> bytes;
  Where where;
  std::int64_t at;     // the expected line or byte offset; -1: any
  const char* expect;  // a regular expression the message must contain
};

// What the CLI does with a file of this name: read_motion, read_phones, TransferModel::load
// (.json), load_corpus (corpus.json).
void read_by_name(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (path.filename() == "corpus.json") {
    load_corpus(path.parent_path().string());
  } else if (ext == ".json") {
    TransferModel::load(path.string());
  } else if (ext == ".TextGrid" || ext == ".lab") {
    read_phones(path.string());
  } else {
    read_motion(path.string());
  }
}

// gtest prints a failing case's parameter with this (instead of a byte dump).
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class BadInputFile : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputFile, RefusedInOneLineNamingTheFileAndWhere) {
  const BadInput& c = GetParam();
  const fs::path dir = testing::fresh_temp_dir(std::string("badinput-") + c.name);
  const fs::path path = dir / c.file;
  write_file_atomically(path.string(), c.bytes());
  std::string message;
  try {
    read_by_name(path);
    FAIL() << "accepted " << path;
  } catch (const ParseError& e) {
    message = e.what();
    EXPECT_EQ(e.file(), path.string());
    if (c.where == Where::Line) {
      ASSERT_TRUE(e.line().has_value()) << "no line in: " << message;
      if (c.at >= 0) {
        EXPECT_EQ(*e.line(), c.at) << message;
      }
    } else if (c.where == Where::Byte) {
      ASSERT_TRUE(e.byte_offset().has_value()) << "no byte offset in: " << message;
      if (c.at >= 0) {
        EXPECT_EQ(*e.byte_offset(), c.at) << message;
      }
    } else {
      EXPECT_TRUE(c.where == Where::File || c.where == Where::Named) << message;
    }
  } catch (const Error& e) {
    message = e.what();
    EXPECT_EQ(c.where, Where::Named) << "not a ParseError with a position: " << message;
  }
  RecordProperty("error", message);
  EXPECT_EQ(message.find('\n'), std::string::npos) << "more than one line: " << message;
  EXPECT_NE(message.find(path.string()), std::string::npos) << "the file is not named: " << message;
  EXPECT_TRUE(std::regex_search(message, std::regex(c.expect))) << message << "\nexpected: " << c.expect;
}

const BadInput kBadFiles[] = {
    // C3D: header, parameter section, frame counts, declared sizes.
    {"C3dZeroLength", "take.c3d", [] { return std::string(); }, Where::Byte, 0,
     "file of 0 bytes is shorter than the 512-byte C3D header"},
    {"C3dTruncatedHeader", "take.c3d", [] { return good_c3d().substr(0, 300); }, Where::Byte, 300,
     "shorter than the 512-byte C3D header"},
    {"C3dWrongMagic", "take.c3d", [] { return good_trc() + std::string(512, ' '); }, Where::Byte, 1,
     "expected the C3D key byte 0x50.*not a C3D file"},
    {"C3dParameterBlockZero", "take.c3d", [] { return patched(good_c3d(), 0, std::string(1, '\0')); },
     Where::Byte, 0, "parameter section block number is 0"},
    {"C3dUnknownProcessor", "take.c3d", [] { return patched(good_c3d(), 515, "Z"); },
     Where::Byte, 515,
     "unknown processor type 90, expected 84 \\(Intel\\)"},
    {"C3dParameterSectionPastTheEnd", "take.c3d", [] { return patched(good_c3d(), 0, "\x64"); },
     Where::Byte, -1, "expected the parameter section header"},
    {"C3dParameterRecordPointsPastTheEnd", "take.c3d",
     [] {
       const std::string c3d = good_c3d();  // the first record's offset to the next one
       return patched(c3d, 512 + 4 + 2 + static_cast<std::size_t>(std::abs(c3d[516])), "\xff\x7f");
     },
     Where::Byte, -1, "the next parameter would start at byte [0-9]+, past the end of the file"},
    // A misaligned record reads its name out of binary data: printed as \xNN, one line, no NUL.
    {"C3dParameterRecordMisaligned", "take.c3d", [] { return patched(good_c3d(), 512 + 4 + 2 + 5, "\x7f\x7f"); },
     Where::Byte, -1, "^[ -~]*: parameter 3D frame rate\\\\x06\\\\x02FRAMES[ -~]* declares more elements"},
    {"C3dParameterDeclaresHugeDimensions", "take.c3d",
     [] {
       const std::string c3d = good_c3d();
       return patched(c3d, parameter_data(c3d, "USED") - 2, "\x04\x03\xff\xff\xff");
     },
     Where::Byte, -1, "declares more elements than the file has bytes|expected parameter data"},
    {"C3dFrameCountBeyondTheFile", "take.c3d",
     [] {
       const std::string c3d = good_c3d();
       return patched(c3d, parameter_data(c3d, "FRAMES"), int16_bytes(60000));
     },
     Where::Byte, -1, "60000 frames of 2 points .*but the file ends at byte"},
    {"C3dTruncatedPointData", "take.c3d", [] { const auto c3d = good_c3d(); return c3d.substr(0, c3d.size() - 8); },
     Where::Byte, -1, "4 frames of 2 points"},
    {"C3dZeroScale", "take.c3d",
     [] {
       const std::string c3d = good_c3d();
       return patched(c3d, parameter_data(c3d, "SCALE"), float_bytes(0.0f));
     },
     Where::Byte, -1, "POINT:SCALE is 0.*expected a non-zero number"},
    {"C3dNanFrameRate", "take.c3d",
     [] {
       const std::string c3d = good_c3d();
       return patched(c3d, parameter_data(c3d, "RATE"), float_bytes(std::numeric_limits<float>::quiet_NaN()));
     },
     Where::Byte, -1, "frame rate is -?nan, expected a positive number"},
    {"C3dDataStartInTheHeader", "take.c3d", [] { return patched(good_c3d(), 16, int16_bytes(1)); },
     Where::Byte, 16, "data start block is 1, expected 2 or more"},
    {"C3dDuplicateLabels", "take.c3d",
     [] {
       const std::string c3d = good_c3d();
       const std::size_t labels = parameter_data(c3d, "LABELS");
       return patched(c3d, labels + c3d.find('B', labels) - labels, "A");
     },
     Where::Byte, -1, "duplicate marker name 'A' \\(points 1 and 2\\)"},
    {"C3dUnknownUnits", "take.c3d",
     [] {
       const std::string c3d = good_c3d();
       return patched(c3d, parameter_data(c3d, "UNITS"), "ft");
     },
     Where::Byte, -1, "unknown POINT:UNITS 'ft', expected mm, cm, m or in"},

    // TRC.
    {"TrcZeroLength", "take.trc", [] { return std::string(); },
     Where::Line, 1, "expected a TRC file"},
    {"TrcWrongMagic", "take.trc", [] { return good_c3d(); }, Where::Line, 1,
     "expected a TRC file starting with 'PathFileType'|invalid UTF-8"},
    {"TrcWrongMagicText", "take.trc", [] { return good_csv(); }, Where::Line, 1,
     "expected a TRC file starting with 'PathFileType'"},
    {"TrcTruncatedHeader", "take.trc", [] { return first_lines(good_trc(), 3); }, Where::Line, -1,
     "expected the five TRC header lines"},
    {"TrcHugeNumFrames", "take.trc", [] { return replaced(good_trc(), "\t4\t2\tmm", "\t4000000000000\t2\tmm"); },
     Where::Line, 3, "NumFrames is 4e\\+12 but the file has 10 lines"},
    {"TrcFewerRowsThanNumFrames", "take.trc", [] { return first_lines(good_trc(), 7); },
     Where::Line, -1,
     "NumFrames"},
    {"TrcNumMarkersDisagrees", "take.trc", [] { return replaced(good_trc(), "\t4\t2\tmm", "\t4\t3\tmm"); },
     Where::Line, 4, "2 marker names, but NumMarkers is 3"},
    {"TrcInfiniteCell", "take.trc", [] { return replaced(good_trc(), "\t31\t", "\tinf\t"); },
     Where::Line, 10,
     "column 4 \\(A\\): non-finite 'inf'"},
    {"TrcGarbageCell", "take.trc", [] { return replaced(good_trc(), "\t31\t", "\t3x1\t"); },
     Where::Line, 10,
     "column 4 \\(A\\): not a number '3x1'"},
    {"TrcNulInACell", "take.trc", [] { return replaced(good_trc(), "\t31\t", std::string("\t3\0\t", 4)); },
     Where::Line, 10, "not a number '3\\\\x00'"},
    {"TrcUnknownUnits", "take.trc", [] { return replaced(good_trc(), "\tmm\t", "\tft\t"); },
     Where::Line, 3,
     "unknown Units 'ft'"},
    {"TrcDuplicateMarkers", "take.trc", [] { return replaced(good_trc(), "\tB\t", "\tA\t"); },
     Where::Line, 4,
     "duplicate marker name 'A'"},
    // Regression (fuzzing): a NumFrames backed by blank lines only allocated NumFrames rows first.
    {"TrcBlankLinesBehindNumFrames", "take.trc",
     [] { return read_file(testing::fixture_path("io/regress/trc_blank_lines_behind_num_frames.trc").string()); },
     Where::Line, 60005, "0 rows of data, but NumFrames is 60000"},
    {"TrcZeroDataRate", "take.trc", [] { return replaced(good_trc(), "\n100\t", "\n0\t"); },
     Where::Line, 3,
     "DataRate must be positive"},

    // CSV.
    {"CsvZeroLength", "take.csv", [] { return std::string(); },
     Where::Line, 1, "expected a header line"},
    {"CsvWrongMagic", "take.csv", [] { return good_c3d(); }, Where::Line, 1, "invalid UTF-8"},
    {"CsvInfiniteCell", "take.csv", [] { return replaced(good_csv(), ",31,", ",-inf,"); },
     Where::Line, 5, "column"},
    {"CsvGarbageCell", "take.csv", [] { return replaced(good_csv(), ",31,", ",3..1,"); },
     Where::Line, 5, "column.*3\\.\\.1"},
    {"CsvShortRow", "take.csv", [] { return replaced(good_csv(), ",31,", ",31\n"); },
     Where::Line, 5, "4 cells, but the header has 8 columns"},
    {"CsvDuplicateMarker", "take.csv", [] { return replaced(good_csv(), "B_X", "A_X"); },
     Where::Line, 1,
     "A_X"},
    {"CsvUnknownColumn", "take.csv", [] { return replaced(good_csv(), "B_X", "B_Q"); },
     Where::Line, 1, "B_Q"},

    // TextGrid.
    {"TextGridZeroLength", "take.TextGrid", [] { return std::string(); }, Where::Line, 1,
     "expected File type = \"ooTextFile\" \\(a string\\), found the end of the file"},
    {"TextGridWrongMagic", "take.TextGrid", [] { return good_csv(); },
     Where::Line, -1, "expected a number, found"},
    {"TextGridTruncated", "take.TextGrid", [] { const auto t = good_textgrid(); return t.substr(0, t.size() / 2); },
     Where::Line, -1, "found the end of the file"},
    {"TextGridNanTime", "take.TextGrid", [] { return replaced(good_textgrid(), "xmax = 0.5", "xmax = nan"); },
     Where::Line, -1, "non-finite number 'nan'"},
    {"TextGridInfiniteTime", "take.TextGrid", [] { return replaced(good_textgrid(), "xmax = 0.5", "xmax = 1e999"); },
     Where::Line, -1, "expected a number, found '1e999'"},
    {"TextGridLatin1Label", "take.TextGrid", [] { return replaced(good_textgrid(), "\"b\"", "\"caf\xe9\""); },
     Where::Line, -1, "UTF-8"},
    // Malformed UTF-8 that a byte-pattern check alone lets through.
    {"TextGridOverlongUtf8", "take.TextGrid", [] { return replaced(good_textgrid(), "\"b\"", "\"\xc0\xaf\""); },
     Where::Line, -1, "invalid UTF-8"},
    {"TextGridUtf8Surrogate", "take.TextGrid", [] { return replaced(good_textgrid(), "\"b\"", "\"\xed\xa0\x80\""); },
     Where::Line, -1, "invalid UTF-8"},
    {"TextGridUtf8BeyondUnicode", "take.TextGrid",
     [] { return replaced(good_textgrid(), "\"b\"", "\"\xf4\x90\x80\x80\""); },
     Where::Line, -1, "invalid UTF-8"},
    {"TextGridUtf16OddLength", "take.TextGrid", [] { return std::string("\xff\xfe" "F\0i\0l\0e", 9); },
     Where::Byte, 8, "UTF-16 text with an odd number of bytes"},
    {"TextGridOverlappingIntervals", "take.TextGrid",
     [] { return replaced(good_textgrid(), "xmin = 0.5", "xmin = 0.4"); },
     Where::Line, -1, "tier 'phones': interval 2 starts at 0.4, before the previous interval ends \\(0.5\\)"},
    // Regression (fuzzing): a tier name with a line break split the "no phones tier" message.
    {"TextGridTierNameWithALineBreak", "take.TextGrid",
     [] { return format_textgrid({{"words\nof it", false, {{0, 1, "x"}}}}, 0, 1); }, Where::Named, -1,
     "no 'phones' tier \\(tiers: 'words\\\\x0aof it'\\)"},
    {"TextGridFuzzedTierNames", "take.TextGrid",
     [] { return read_file(testing::fixture_path("io/regress/textgrid_tier_name_with_line_break.TextGrid").string()); },
     Where::Named, -1, "no 'phones' tier \\(tiers: '[ -~]*'\\)$"},
    {"TextGridHugeIntervalCount", "take.TextGrid",
     [] { return replaced(good_textgrid(), "intervals: size = 2", "intervals: size = 4000000000"); },
     Where::Line, -1, "expected the number of intervals or points \\(a count from 0 to [0-9]+\\), found 4000000000"},

    // .lab.
    {"LabZeroLength", "take.lab", [] { return std::string(); },
     Where::File, -1, "empty label file"},
    {"LabUntimedTranscript", "take.lab", [] { return std::string("the quick brown fox\n"); },
     Where::File, -1,
     "an untimed transcript .*not a timed label file"},
    {"LabNanTime", "take.lab", [] { return std::string("0 1000 a\nnan 2000 b\n"); },
     Where::Line, 2, "start time 'nan' is not finite"},
    {"LabInfiniteTime", "take.lab", [] { return std::string("0 1000 a\n1000 1e999 b\n"); },
     Where::Line, 2, "end time '1e999' is not a number"},
    {"LabNegativeTime", "take.lab", [] { return std::string("-5000 1000 a\n1000 2000 b\n"); },
     Where::Line, 1, "start time -5000 is negative"},
    {"LabOverlap", "take.lab", [] { return std::string("0 1000 a\n500 2000 b\n"); },
     Where::Line, 2, "segment 'b' starts at 5e-05 s, before the previous one ends"},
    {"LabGarbageTime", "take.lab", [] { return std::string("0 1000 a\n1000 2x00 b\n"); },
     Where::Line, 2, "end time '2x00' is not a number"},

    // Model files.
    {"ModelZeroLength", "model.json", [] { return std::string(); },
     Where::Byte, -1, "not a JSON model file"},
    {"ModelWrongMagic", "model.json", [] { return good_csv(); },
     Where::Byte, -1, "not a JSON model file"},
    {"ModelTruncated", "model.json", [] { const auto m = model_text(); return m.substr(0, m.size() / 2); },
     Where::Byte, -1, "not a JSON model file"},
    {"ModelOfAnotherFormat", "model.json", [] { return model_text([](auto& j) { j["format"] = "fetrans-corpus"; }); },
     Where::Named, -1, "not a fetrans model file \\('format' is \"fetrans-corpus\"\\)"},
    {"ModelNewerFormatVersion", "model.json", [] { return model_text([](auto& j) { j["version"] = 99; }); },
     Where::Named, -1, "model format version 99 is newer than this fetrans"},
    {"ModelVersionNotAnInteger", "model.json", [] { return model_text([](auto& j) { j["version"] = "1"; }); },
     Where::Named, -1, "'version' must be an integer"},
    {"ModelWithoutItsModel", "model.json", [] { return model_text([](auto& j) { j.erase("model"); }); },
     Where::Named, -1, "model"},
    {"ModelEditedByHand", "model.json", [] { return model_text([](auto& j) { j["to"] = "sad"; }); },
     Where::File, -1, "checksum mismatch: edited by hand or corrupt"},
    // Version 1 files predate the checksum: what they hold is validated.
    {"ModelV1MatrixWithHugeDeclaredRows", "model.json",
     [] { return model_text([](auto& j) { version_1(j); (*first_matrix(j))["rows"] = 4000000000000; }); },
     Where::Named, -1, "values for a 4000000000000 x [0-9]+ matrix"},
    {"ModelV1MatrixMissingAValue", "model.json",
     [] { return model_text([](auto& j) { version_1(j); (*first_matrix(j))["data"].erase(0); }); },
     Where::Named, -1,
     "[0-9]+ values for a [0-9]+ x [0-9]+ matrix"},

    // Corpus manifests.
    {"CorpusZeroLength", "corpus.json", [] { return std::string(); },
     Where::Line, 1, "invalid JSON"},
    {"CorpusOfAnotherFormat", "corpus.json", [] { return std::string(R"({"format": "fetrans-model"})"); },
     Where::Named, -1, "format"},
};

INSTANTIATE_TEST_SUITE_P(Readers, BadInputFile, ::testing::ValuesIn(kBadFiles),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

// Regression (fuzzing): a wide header over many blank lines reserved room for a row per line
// (1.4 GB here); the fuzz target's -malloc_limit_mb catches a relapse, this checks the result.
TEST(BadInputRegression, WideCsvHeaderOverBlankLinesIsAClipWithoutFrames) {
  const MotionClip clip = read_motion(testing::fixture_path("io/regress/csv_wide_header_blank_lines.csv").string());
  EXPECT_EQ(clip.markers(), 1000);
  EXPECT_EQ(clip.frames(), 0);
}

// ---- takes that do not fit a model -------------------------------------------------------

struct BadTake {
  const char* name;
  std::function<MotionClip(const MotionClip& good)> take;  // from a good neutral take
  const char* expect;
};

void PrintTo(const BadTake& c, std::ostream* os) { *os << c.name; }

class BadInputTake : public ::testing::TestWithParam<BadTake> {};

TEST_P(BadInputTake, RefusedInOneLineNamingTheTake) {
  const BadTake& c = GetParam();
  const fs::path dir = testing::fresh_temp_dir(std::string("badtake-") + c.name);
  const std::string path = (dir / "take.c3d").string();
  write_motion(path, c.take(read_motion(testing::fixture_path("synth/tiny/spk0_sen001_neutral.c3d").string())));
  const std::string message = testing::error_of<InvalidArgument>([&] { tiny_model().transfer(read_motion(path)); });
  RecordProperty("error", message);
  EXPECT_EQ(message.find('\n'), std::string::npos) << "more than one line: " << message;
  EXPECT_NE(message.find(path), std::string::npos) << "the take is not named: " << message;
  EXPECT_TRUE(std::regex_search(message, std::regex(c.expect))) << message << "\nexpected: " << c.expect;
}

const BadTake kBadTakes[] = {
    {"TooShort", [](const MotionClip& good) { MotionClip t = good; t.data = good.data.topRows(5); return t; },
     "has 5 frames; the model needs more than 6"},
    {"OneFrame", [](const MotionClip& good) { MotionClip t = good; t.data = good.data.topRows(1); return t; },
     "has 1 frames; the model needs more than 6"},
    {"AMarkerMissing",
     [](const MotionClip& good) {
       std::vector<std::string> names(good.marker_names.begin() + 1, good.marker_names.end());
       return good.select(names);
     },
     "marker"},
    {"AnotherMarkerSet", [](const MotionClip&) { return small_clip(); }, "marker"},
};

INSTANTIATE_TEST_SUITE_P(Model, BadInputTake, ::testing::ValuesIn(kBadTakes),
                         [](const ::testing::TestParamInfo<BadTake>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fetrans
