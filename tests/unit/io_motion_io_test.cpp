#include "fetrans/io/motion_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/trc.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

MotionClip random_clip(int dims, std::uint64_t seed) {
  MotionClip clip;
  clip.dims = dims;
  clip.fps = 60;
  clip.marker_names = {"Chin", "Mouth_Lend", "ForeHead_M"};
  clip.data.resize(9, 3 * dims);
  RandomStream rng(seed, {2});
  for (Index t = 0; t < clip.data.rows(); ++t)
    for (Index c = 0; c < clip.data.cols(); ++c) clip.data(t, c) = 200.0 * rng.uniform() - 100.0;
  clip.data.block(2, 0, 1, dims).setConstant(NAN);     // first marker, frame 2
  clip.data.block(8, 2 * dims, 1, dims).setConstant(NAN);  // last marker, last frame
  return clip;
}

void expect_same_clip(const MotionClip& a, const MotionClip& b) {
  EXPECT_EQ(a.marker_names, b.marker_names);
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_DOUBLE_EQ(a.fps, b.fps);
  ASSERT_EQ(a.data.rows(), b.data.rows());
  ASSERT_EQ(a.data.cols(), b.data.cols());
  // Text formats write round-trip precision: exact, NaN where the other has NaN.
  for (Index t = 0; t < a.data.rows(); ++t)
    for (Index c = 0; c < a.data.cols(); ++c) {
      if (std::isnan(b.data(t, c))) {
        EXPECT_TRUE(std::isnan(a.data(t, c))) << t << "," << c;
      } else {
        EXPECT_EQ(a.data(t, c), b.data(t, c)) << t << "," << c;
      }
    }
}

TEST(MotionIo, RoundTripEveryFormatByExtension) {
  const auto dir = testing::fresh_temp_dir("motion-io");
  const MotionClip clip = random_clip(3, testing::test_seed());
  for (const char* name : {"take.trc", "take.csv", "TAKE.CSV"}) {
    const auto path = (dir / name).string();
    write_motion(path, clip);
    expect_same_clip(read_motion(path), clip);
  }
  const auto c3d = (dir / "take.c3d").string();
  write_motion(c3d, clip);
  const MotionClip back = read_motion(c3d);
  EXPECT_EQ(back.gap_count(), clip.gap_count());
  // float32 storage: |x| <= 100 mm -> error <= 100 * 2^-24 ≈ 6e-6 mm.
  EXPECT_EIGEN_NEAR(back.data.unaryExpr([](double v) { return std::isnan(v) ? 0.0 : v; }),
                    clip.data.unaryExpr([](double v) { return std::isnan(v) ? 0.0 : v; }), 1e-5);
}

TEST(MotionIo, TwoDimensionalCsv) {
  const auto path = (testing::fresh_temp_dir("motion-io-2d") / "track.csv").string();
  const MotionClip clip = random_clip(2, 5);
  write_csv(path, clip);
  expect_same_clip(read_csv(path), clip);
  EXPECT_THROW(write_motion(path + ".trc", clip), ShapeError);
}

TEST(MotionIo, UnknownExtensionNamesIt) {
  try {
    read_motion("/data/take.bvh");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "/data/take.bvh: unknown motion file extension '.bvh', expected .c3d, .trc or .csv");
  }
  EXPECT_THROW(write_motion("take", random_clip(3, 1)), InvalidArgument);
}

const char* kTrc =
    "PathFileType\t4\t(X/Y/Z)\tface.trc\n"
    "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
    "50\t50\t3\t2\tcm\t50\t1\t3\n"
    "Frame#\tTime\tNose\t\t\tChin\t\t\n"
    "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
    "\n"
    "1\t0\t1\t2\t3\t4\t5\t6\n"
    "2\t0.02\t1.5\t2\t3\t\t\t\n"
    "3\t0.04\t1\t2\t3\n";

TEST(Trc, ReadsUnitsGapsAndShortRows) {
  const MotionClip clip = parse_trc(kTrc, "face.trc");
  EXPECT_EQ(clip.marker_names, (std::vector<std::string>{"Nose", "Chin"}));
  EXPECT_DOUBLE_EQ(clip.fps, 50);
  ASSERT_EQ(clip.frames(), 3);
  EXPECT_DOUBLE_EQ(clip.data(1, 0), 15.0);  // cm -> mm
  EXPECT_DOUBLE_EQ(clip.data(0, 5), 60.0);
  EXPECT_TRUE(clip.is_gap(1, 1));
  EXPECT_TRUE(clip.is_gap(2, 1));  // short row
  EXPECT_FALSE(clip.is_gap(2, 0));
}

std::string parse_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParseError& e) {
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

TEST(TrcBadInput, MessagesNameTheLineAndColumn) {
  const auto err = [](const std::string& text) { return parse_error_of([&] { parse_trc(text, "f.trc"); }); };
  EXPECT_EQ(err(replaced(kTrc, "\tcm\t", "\tft\t")), "f.trc:3: unknown Units 'ft', expected mm, cm, m or in");
  EXPECT_EQ(err(replaced(kTrc, "1.5\t2", "1.5\tinf")), "f.trc:8: column 4 (Nose): non-finite 'inf'");
  EXPECT_EQ(err(replaced(kTrc, "1.5\t2", "1.5\tabc")), "f.trc:8: column 4 (Nose): not a number 'abc'");
  EXPECT_EQ(err(replaced(kTrc, "\tChin\t", "\tNose\t")), "f.trc:4: duplicate marker name 'Nose' (column 3 and column 6)");
  EXPECT_EQ(err(replaced(kTrc, "50\t50\t3", "50\t50\t4")), "f.trc:9: 3 rows of data, but NumFrames is 4");
  EXPECT_EQ(err(replaced(kTrc, "50\t50\t3", "50\t50\t2")), "f.trc:9: more rows than NumFrames (2)");
  EXPECT_EQ(err("hello\n"), "f.trc:1: expected a TRC file starting with 'PathFileType'");
}

TEST(Csv, UnitsFromTheFileNameAndFpsFromTime) {
  const std::string text =
      "frame,time_s,Chin_X,Chin_Y,Chin_Z,Nose_X,Nose_Y,Nose_Z\n"
      "0,0.00000,1,2,3,4,5,6\n"
      "1,0.01667,1,2,3,,,\n"
      "2,0.03333,1,2,3,NaN,NaN,NaN\n";
  const MotionClip clip = parse_csv(text, "/x/JawMoCap_60fps_cm.csv");
  EXPECT_DOUBLE_EQ(clip.fps, 60.0);
  EXPECT_DOUBLE_EQ(clip.data(0, 5), 60.0);  // cm -> mm
  EXPECT_TRUE(clip.is_gap(1, 1));
  EXPECT_TRUE(clip.is_gap(2, 1));
  CsvReadOptions options;
  options.units = "mm";
  options.fps = 30;
  const MotionClip mm = parse_csv(text, "/x/JawMoCap_60fps_cm.csv", options);
  EXPECT_DOUBLE_EQ(mm.data(0, 5), 6.0);
  EXPECT_DOUBLE_EQ(mm.fps, 30.0);
}

TEST(Csv, OpenFaceLayouts) {
  const std::string text =
      "frame, face_id, timestamp, confidence, success, x_0, x_1, y_0, y_1, X_0, X_1, Y_0, Y_1, Z_0, Z_1\n"
      "1, 0, 0.000, 0.98, 1, 10, 11, 20, 21, 1, 2, 3, 4, 5, 6\n"
      "2, 0, 0.040, 0.10, 0, 10, 11, 20, 21, 1, 2, 3, 4, 5, 6\n";
  const MotionClip three = parse_csv(text, "of.csv");  // auto: 3D when X_0.. exist
  EXPECT_EQ(three.dims, 3);
  EXPECT_EQ(three.marker_names, (std::vector<std::string>{"landmark_0", "landmark_1"}));
  EXPECT_DOUBLE_EQ(three.fps, 25.0);
  EXPECT_DOUBLE_EQ(three.data(0, 3), 2.0);  // X_1
  EXPECT_DOUBLE_EQ(three.data(0, 5), 6.0);  // Z_1
  EXPECT_EQ(three.gap_count(), 2);           // success = 0: every landmark missing
  CsvReadOptions options;
  options.layout = CsvLayout::OpenFace2d;
  const MotionClip two = parse_csv(text, "of.csv", options);
  EXPECT_EQ(two.dims, 2);
  EXPECT_DOUBLE_EQ(two.data(0, 2), 11.0);  // x_1, pixels
  EXPECT_DOUBLE_EQ(two.data(0, 3), 21.0);
}

TEST(CsvBadInput, MessagesNameTheLineAndColumn) {
  const auto err = [](const std::string& text) { return parse_error_of([&] { parse_csv(text, "f.csv"); }); };
  const std::string good = "frame,time,A_X,A_Y,A_Z\n0,0,1,2,3\n1,0.01,1,2,3\n";
  EXPECT_EQ(err(replaced(good, "1,2,3\n1", "1,inf,3\n1")), "f.csv:2: column 4 'A_Y': non-finite 'inf'");
  EXPECT_EQ(err(replaced(good, "1,2,3\n1", "1,2\n1")), "f.csv:2: 4 cells, but the header has 5 columns");
  EXPECT_EQ(err(replaced(good, "A_Z", "A_W")), "f.csv:1: column 5 'A_W': expected <marker>_X, <marker>_Y or <marker>_Z (or frame, time)");
  EXPECT_EQ(err(replaced(good, "A_Z", "A_X")), "f.csv:1: column 5 'A_X': duplicate column (also column 3)");
  EXPECT_EQ(err("frame,time,A_X,A_Y,B_X\n"), "f.csv:1: marker 'B' has no Y column (B_Y)");
}

}  // namespace
}  // namespace fetrans
