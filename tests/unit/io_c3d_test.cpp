#include "fetrans/io/c3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

// A small face-like clip: coordinates within ±300 mm, some gaps, residuals up to 2 mm.
C3dFile sample_file(Index frames, Index markers, std::uint64_t seed) {
  C3dFile f;
  f.clip.fps = 120;
  f.clip.dims = 3;
  for (Index m = 0; m < markers; ++m) f.clip.marker_names.push_back("Face:M" + std::to_string(m));
  f.clip.data.resize(frames, 3 * markers);
  f.residuals.resize(frames, markers);
  RandomStream rng(seed, {1});
  for (Index t = 0; t < frames; ++t)
    for (Index m = 0; m < markers; ++m) {
      for (int a = 0; a < 3; ++a) f.clip.data(t, 3 * m + a) = 600.0 * (rng.uniform() - 0.5);
      f.residuals(t, m) = static_cast<float>(2.0 * rng.uniform());
    }
  for (Index t = 1; t < frames; t += 3) {  // gaps, including in the first marker
    const Index m = t % markers;
    f.clip.data.block(t, 3 * m, 1, 3).setConstant(NAN);
    f.residuals(t, m) = -1;
  }
  return f;
}

void expect_same_gaps(const MatrixXd& a, const MatrixXd& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (Index t = 0; t < a.rows(); ++t)
    for (Index c = 0; c < a.cols(); ++c)
      ASSERT_EQ(std::isnan(a(t, c)), std::isnan(b(t, c))) << "frame " << t << " column " << c;
}

// Coordinates compared where both are present; gaps compared apart.
MatrixXd zero_gaps(MatrixXd m) { return m.unaryExpr([](double v) { return std::isnan(v) ? 0.0 : v; }); }

TEST(C3d, FloatRoundTripKeepsCoordinatesGapsAndResiduals) {
  const auto dir = testing::fresh_temp_dir("c3d-float");
  const auto path = (dir / "take.c3d").string();
  const C3dFile f = sample_file(40, 7, testing::test_seed());
  C3dWriteOptions options;
  options.scale = 0.01;
  write_c3d_file(path, f, options);
  const C3dFile back = read_c3d_file(path);
  EXPECT_EQ(back.clip.marker_names, f.clip.marker_names);
  EXPECT_DOUBLE_EQ(back.clip.fps, 120.0);
  expect_same_gaps(back.clip.data, f.clip.data);
  // float32 keeps 24 bits: |x| <= 300 mm -> error <= 300 * 2^-24 ≈ 2e-5 mm.
  EXPECT_EIGEN_NEAR(zero_gaps(back.clip.data), zero_gaps(f.clip.data), 1e-4);
  // Residuals are stored as a byte times |scale|: error <= scale / 2.
  EXPECT_EIGEN_NEAR(back.residuals, f.residuals, 0.005 + 1e-6);
}

TEST(C3d, IntegerRoundTripWithinHalfTheScale) {
  const auto dir = testing::fresh_temp_dir("c3d-int");
  const auto path = (dir / "take.c3d").string();
  const C3dFile f = sample_file(30, 5, testing::test_seed() + 1);
  C3dWriteOptions options;
  options.storage = C3dStorage::Integer;
  write_c3d_file(path, f, options);
  const C3dFile back = read_c3d_file(path);
  const auto* scale = back.parameters.find("POINT", "SCALE");
  ASSERT_NE(scale, nullptr);
  const double s = scale->number();
  // Automatic scale: max(max|x| / 32000, max residual / 255), positive for integer storage.
  EXPECT_GT(s, 0.0);
  EXPECT_NEAR(s, std::max(zero_gaps(f.clip.data).cwiseAbs().maxCoeff() / 32000.0,
                          static_cast<double>(f.residuals.maxCoeff()) / 255.0),
              1e-7);
  expect_same_gaps(back.clip.data, f.clip.data);
  EXPECT_EIGEN_NEAR(zero_gaps(back.clip.data), zero_gaps(f.clip.data), s / 2 + 1e-9);
  EXPECT_EIGEN_NEAR(back.residuals, f.residuals, s / 2 + 1e-6);
}

TEST(C3d, GapsAreWrittenAsZerosWithANegativeFourthWordNeverNaN) {
  C3dFile f;
  f.clip.marker_names = {"A", "B"};
  f.clip.data.resize(1, 6);
  f.clip.data << 1, 2, 3, NAN, NAN, NAN;
  for (const auto storage : {C3dStorage::Float, C3dStorage::Integer}) {
    C3dWriteOptions options;
    options.storage = storage;
    const std::string bytes = encode_c3d(f, options);
    const int data_block = static_cast<unsigned char>(bytes[16]) | (static_cast<unsigned char>(bytes[17]) << 8);
    const char* b = bytes.data() + (data_block - 1) * 512;
    if (storage == C3dStorage::Float) {
      float w[8];
      std::memcpy(w, b, sizeof w);
      EXPECT_EQ(w[0], 1.0f);
      EXPECT_EQ(w[3], 0.0f);  // residual 0: seen
      EXPECT_EQ(w[4], 0.0f);
      EXPECT_EQ(w[5], 0.0f);
      EXPECT_EQ(w[6], 0.0f);
      EXPECT_LT(w[7], 0.0f);
    } else {
      std::int16_t w[8];
      std::memcpy(w, b, sizeof w);
      EXPECT_EQ(w[4], 0);
      EXPECT_EQ(w[5], 0);
      EXPECT_EQ(w[6], 0);
      EXPECT_LT(w[7], 0);
    }
  }
}

TEST(C3d, RewriteKeepsUnknownParametersAndAnalogData) {
  const auto dir = testing::fresh_temp_dir("c3d-keep");
  const auto path = (dir / "a.c3d").string();
  C3dFile f = sample_file(6, 3, 7);
  auto extra = C3dParameter::floats("GAINS", {1.5f, -2.0f}, false, "test gains");
  f.parameters.set("STUDIO", extra);
  f.parameters.set("STUDIO", C3dParameter::text("NAMES", {"left", "right", "top"}));
  f.parameters.set("ANALOG", C3dParameter::int16s("USED", {2}, true));
  f.analog.resize(6, 4);  // 2 channels × 2 samples a frame
  for (Index i = 0; i < f.analog.size(); ++i) f.analog.data()[i] = static_cast<float>(i) - 7.5f;
  write_c3d_file(path, f);

  C3dFile back = read_c3d_file(path);
  // Modify the points and write again: everything else survives.
  back.clip.data.array() += 1.0;
  const auto path2 = (dir / "b.c3d").string();
  write_c3d_file(path2, back);
  const C3dFile again = read_c3d_file(path2);
  const auto* gains = again.parameters.find("studio", "gains");
  ASSERT_NE(gains, nullptr);
  EXPECT_EQ(gains->description, "test gains");
  EXPECT_EQ(gains->number(0), 1.5);
  EXPECT_EQ(gains->number(1), -2.0);
  EXPECT_EQ(again.parameters.find("STUDIO", "NAMES")->strings(),
            (std::vector<std::string>{"left", "right", "top"}));
  EXPECT_EIGEN_NEAR(again.analog, f.analog, 0.0);
  const MatrixXd expected = f.clip.data.array() + 1.0;
  EXPECT_EIGEN_NEAR(zero_gaps(again.clip.data), zero_gaps(expected), 1e-4);  // float32 storage
}

TEST(C3d, IntegerStorageRefusesAnalogValuesItWouldRound) {
  C3dFile f = sample_file(2, 1, 4);
  f.parameters.set("ANALOG", C3dParameter::int16s("USED", {1}, true));
  f.analog.setConstant(2, 1, 3.0f);
  C3dWriteOptions options;
  options.storage = C3dStorage::Integer;
  EXPECT_NO_THROW(encode_c3d(f, options));
  f.analog(1, 0) = -0.25f;  // a float file's raw sample
  EXPECT_THROW(encode_c3d(f, options), InvalidArgument);
}

TEST(C3d, MoreThan255MarkersContinueInLabels2) {
  const auto dir = testing::fresh_temp_dir("c3d-labels2");
  const auto path = (dir / "many.c3d").string();
  const C3dFile f = sample_file(2, 300, 3);
  write_c3d_file(path, f);
  const C3dFile back = read_c3d_file(path);
  EXPECT_EQ(back.clip.marker_names, f.clip.marker_names);
  ASSERT_NE(back.parameters.find("POINT", "LABELS2"), nullptr);
  EXPECT_EQ(back.parameters.find("POINT", "LABELS2")->strings().size(), 45u);
}

TEST(C3d, LongTakesBeyond65535Frames) {
  const auto dir = testing::fresh_temp_dir("c3d-long");
  const auto path = (dir / "long.c3d").string();
  MotionClip clip;
  clip.marker_names = {"Nose"};
  const Index frames = 70000;
  clip.data.resize(frames, 3);
  for (Index t = 0; t < frames; ++t) clip.data.row(t) << t * 1e-3, 1.0, -1.0;
  write_c3d(path, clip);
  const C3dFile back = read_c3d_file(path);
  ASSERT_EQ(back.clip.frames(), frames);
  // No padding after the last frame: readers that count long takes from the file size agree.
  const auto data_block = back.parameters.find("POINT", "DATA_START")->number();
  EXPECT_EQ(read_file(path).size(), (data_block - 1) * 512 + frames * 16);
  EXPECT_NEAR(back.clip.data(frames - 1, 0), (frames - 1) * 1e-3, 1e-5);
  EXPECT_EQ(back.parameters.find("POINT", "LONG_FRAMES")->number(), frames);
  EXPECT_EQ(back.parameters.find("TRIAL", "ACTUAL_END_FIELD")->uint16(0), frames & 0xffff);
  EXPECT_EQ(back.parameters.find("TRIAL", "ACTUAL_END_FIELD")->uint16(1), frames >> 16);

  // Vicon's way: no LONG_FRAMES, POINT:FRAMES saturated, the TRIAL fields give the count.
  C3dFile vicon = back;
  vicon.parameters.erase("POINT", "LONG_FRAMES");
  std::string bytes = encode_c3d(vicon);
  // encode_c3d re-adds LONG_FRAMES past 65535 frames: rename it so that only TRIAL remains.
  const auto at = bytes.find("LONG_FRAMES");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 11, "XLONGFRAMES");
  write_file_atomically(path, bytes);
  EXPECT_EQ(read_c3d(path).frames(), frames);
}

TEST(C3d, WriterRefusesBadClips) {
  C3dFile f = sample_file(2, 2, 1);
  f.clip.dims = 2;
  f.clip.data.resize(2, 4);
  EXPECT_THROW(encode_c3d(f), ShapeError);
  f = sample_file(2, 2, 1);
  f.clip.data(0, 0) = 5000.0;
  C3dWriteOptions options;
  options.storage = C3dStorage::Integer;
  options.scale = 0.01;  // 5000 / 0.01 = 500000: does not fit int16
  try {
    encode_c3d(f, options);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("marker Face:M0 in frame 0"), std::string::npos) << e.what();
  }
}

// ---- Hand-made files in each processor format --------------------------------------------

// A minimal C3D file builder independent of the writer: two float points and one frame, with
// the processor type, units and labels chosen by the test.
struct Builder {
  int processor = 84;  // 84 Intel, 85 DEC, 86 MIPS
  std::string units = "mm";
  std::vector<std::string> labels = {"P1", "P2"};
  float coordinates[2][4] = {{1.5f, -2.25f, 300.0f, 0.0f}, {0, 0, 0, -1.0f}};

  void put16(std::string& s, std::size_t at, int v) const {
    const auto u = static_cast<std::uint16_t>(v);
    if (processor == 86) {
      s[at] = static_cast<char>(u >> 8);
      s[at + 1] = static_cast<char>(u);
    } else {
      s[at] = static_cast<char>(u);
      s[at + 1] = static_cast<char>(u >> 8);
    }
  }
  void putf(std::string& s, std::size_t at, float f) const {
    if (processor == 85) f *= 4;  // DEC: IEEE × 4 with the 16-bit halves swapped
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    if (processor == 85) b = (b >> 16) | (b << 16);
    for (int i = 0; i < 4; ++i)
      s[at + i] = static_cast<char>(processor == 86 ? b >> (24 - 8 * i) : b >> (8 * i));
  }
  std::string build() const {
    std::string s(3 * 512, '\0');
    s[0] = 2;
    s[1] = 0x50;
    put16(s, 2, 2);
    put16(s, 6, 1);
    put16(s, 8, 1);
    putf(s, 12, -1.0f);
    put16(s, 16, 3);
    putf(s, 20, 60.0f);
    s[512 + 2] = 1;
    s[512 + 3] = static_cast<char>(processor);
    std::size_t at = 512 + 4;
    // Group POINT (id 1).
    auto record = [&](const std::string& name, int group, const std::string& body) {
      s[at] = static_cast<char>(name.size());
      s[at + 1] = static_cast<char>(group);
      s.replace(at + 2, name.size(), name);
      put16(s, at + 2 + name.size(), static_cast<int>(2 + body.size()));
      s.replace(at + 4 + name.size(), body.size(), body);
      at += 4 + name.size() + body.size();
    };
    record("POINT", -1, std::string(1, '\0'));
    std::string used = std::string{2, 0} + "xx" + std::string(1, '\0');  // int16 scalar
    put16(used, 2, 2);
    record("USED", 1, used);
    std::string lab = std::string{'\xff', 2, 4, static_cast<char>(labels.size())};
    for (const auto& l : labels) lab += (l + "    ").substr(0, 4);
    lab += '\0';
    record("LABELS", 1, lab);
    std::string u = std::string{'\xff', 1, static_cast<char>(units.size())} + units + '\0';
    record("UNITS", 1, u);
    s[at] = 0;  // end
    // One frame: two points of four floats.
    for (int m = 0; m < 2; ++m)
      for (int k = 0; k < 4; ++k) putf(s, 1024 + 16 * m + 4 * k, coordinates[m][k]);
    return s;
  }
};

std::string write_temp(const std::string& name, const std::string& bytes) {
  const auto path = (testing::fresh_temp_dir("c3d-" + name) / (name + ".c3d")).string();
  write_file_atomically(path, bytes);
  return path;
}

TEST(C3d, ReadsIntelDecAndMipsFiles) {
  for (int processor : {84, 85, 86}) {
    Builder b;
    b.processor = processor;
    const MotionClip clip = read_c3d(write_temp("proc" + std::to_string(processor), b.build()));
    ASSERT_EQ(clip.frames(), 1) << processor;
    ASSERT_EQ(clip.markers(), 2);
    EXPECT_DOUBLE_EQ(clip.fps, 60.0) << processor;
    EXPECT_DOUBLE_EQ(clip.data(0, 0), 1.5) << processor;
    EXPECT_DOUBLE_EQ(clip.data(0, 1), -2.25) << processor;
    EXPECT_DOUBLE_EQ(clip.data(0, 2), 300.0) << processor;
    EXPECT_TRUE(clip.is_gap(0, 1)) << processor;
    EXPECT_EQ(clip.marker_names, (std::vector<std::string>{"P1", "P2"}));
  }
}

TEST(C3d, ConvertsUnitsToMillimetres) {
  const std::pair<const char*, double> cases[] = {{"mm", 1}, {"cm", 10}, {"m", 1000}, {"in", 25.4}};
  for (const auto& [units, factor] : cases) {
    Builder b;
    b.units = units;
    const MotionClip clip = read_c3d(write_temp(std::string("units-") + units, b.build()));
    EXPECT_NEAR(clip.data(0, 2), 300.0 * factor, 1e-9) << units;
  }
}

// The message of the ParseError thrown by reading `bytes`, checked for the file name.
std::string parse_error(const std::string& name, const std::string& bytes) {
  const std::string path = write_temp(name, bytes);
  try {
    read_c3d(path);
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_TRUE(e.byte_offset().has_value()) << e.what();
    return e.what();
  }
  ADD_FAILURE() << name << ": no ParseError";
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(C3dBadInput, UnknownUnitsNameTheParameter) {
  Builder b;
  b.units = "ft";
  const std::string message = parse_error("units-ft", b.build());
  EXPECT_TRUE(contains(message, "unknown POINT:UNITS 'ft'")) << message;
}

TEST(C3dBadInput, ShortFileAndWrongKey) {
  EXPECT_TRUE(contains(parse_error("short", std::string(100, '\0')), "byte 100: file of 100 bytes"));
  std::string bytes = Builder().build();
  bytes[1] = 0x51;
  EXPECT_TRUE(contains(parse_error("key", bytes), "byte 1: expected the C3D key byte 0x50"));
}

TEST(C3dBadInput, UnknownProcessor) {
  Builder b;
  b.processor = 90;
  EXPECT_TRUE(contains(parse_error("proc90", b.build()), "byte 515: unknown processor type 90"));
}

TEST(C3dBadInput, ParameterSectionOutsideTheFile) {
  std::string bytes = Builder().build();
  bytes[0] = 100;  // parameter section at block 100 of a 3-block file
  EXPECT_TRUE(contains(parse_error("param-outside", bytes), "byte 50691: expected the parameter section header"));
  bytes = Builder().build();
  bytes[512 + 4 + 2 + 5] = 0x7f;  // POINT group record: next record 0x7f00+ bytes ahead
  bytes[512 + 4 + 2 + 5 + 1] = 0x7f;
  EXPECT_TRUE(contains(parse_error("param-next", bytes), "past the end of the file"));
}

TEST(C3dBadInput, FrameCountDisagreesWithFileSize) {
  std::string bytes = Builder().build();
  bytes[8] = 17;  // last frame 17: 17 frames of 32 bytes do not fit the one block of data
  const std::string message = parse_error("frames", bytes);
  EXPECT_TRUE(contains(message, "byte 1536: 17 frames of 2 points")) << message;
  // Truncated: the file ends inside the data.
  C3dFile f = sample_file(20, 3, 2);
  const std::string full = encode_c3d(f);
  const std::string message2 = parse_error("truncated", full.substr(0, full.size() - 600));
  EXPECT_TRUE(contains(message2, "20 frames of 3 points")) << message2;
  // allow_truncated reads the whole frames that are there.
  const std::string path = write_temp("truncated-ok", full.substr(0, full.size() - 600));
  C3dReadOptions options;
  options.allow_truncated = true;
  const MotionClip part = read_c3d(path, options);
  EXPECT_GT(part.frames(), 0);
  EXPECT_LT(part.frames(), 20);
}

TEST(C3dBadInput, DuplicateMarkerNames) {
  Builder b;
  b.labels = {"Chin", "Chin"};
  const std::string message = parse_error("duplicate", b.build());
  EXPECT_TRUE(contains(message, "duplicate marker name 'Chin' (points 1 and 2)")) << message;
}

TEST(C3dBadInput, AbsurdDeclaredSizes) {
  // A parameter declaring 255 × 255 × 255 floats in a 1.5 KB file.
  std::string bytes = Builder().build();
  const std::size_t used = bytes.find("USED");
  ASSERT_NE(used, std::string::npos);
  bytes[used + 6] = 4;  // type float
  bytes[used + 7] = 3;  // three dimensions
  bytes[used + 8] = bytes[used + 9] = bytes[used + 10] = static_cast<char>(255);
  const std::string message = parse_error("absurd", bytes);
  EXPECT_TRUE(contains(message, "parameter USED declares more elements than the file has bytes") ||
              contains(message, "expected parameter data"))
      << message;
}

}  // namespace
}  // namespace fetrans
