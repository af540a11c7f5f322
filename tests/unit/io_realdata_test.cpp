// Conformance of the readers on real files that no one on this project wrote
// (../shared/realdata, found through FETRANS_REALDATA; skipped when absent).
//
// The expected values were recorded with independent readers (not fetrans):
// - C3D: ezc3d 1.5 (coordinates, marker and frame counts, gap counts, first frame) and py-c3d
//   0.5 (residuals, which ezc3d does not report as the C3D spec defines them), on 2026-12-12;
// - TextGrid: praatio 6 (openTextgrid(..., includeEmptyIntervals=True));
// - .lab and CSV: Python's str.split and csv module on the raw lines.
// Coordinates were printed with 6 decimals from float32 values: compared to within 1e-5 mm.

#include <gtest/gtest.h>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/c3d.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/lab.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/io/textgrid.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

std::string real(const std::string& relative) { return (testing::realdata_dir() / relative).string(); }

constexpr double kPrinted = 1e-5;  // 6 printed decimals

void expect_point(const MotionClip& clip, Index t, Index m, double x, double y, double z) {
  EXPECT_NEAR(clip.data(t, 3 * m), x, kPrinted) << "frame " << t << " marker " << m;
  EXPECT_NEAR(clip.data(t, 3 * m + 1), y, kPrinted) << "frame " << t << " marker " << m;
  EXPECT_NEAR(clip.data(t, 3 * m + 2), z, kPrinted) << "frame " << t << " marker " << m;
}

TEST(RealData, ViconC3d) {
  FETRANS_REQUIRE_REALDATA();
  const C3dFile f = read_c3d_file(real("c3d/Vicon.c3d"));
  const MotionClip& c = f.clip;
  EXPECT_EQ(c.markers(), 51);
  EXPECT_EQ(c.frames(), 580);
  EXPECT_DOUBLE_EQ(c.fps, 100.0);
  EXPECT_EQ(f.first_frame, 1);
  EXPECT_EQ(c.marker_names.front(), "boite:gauche_ext");
  EXPECT_EQ(c.marker_names.back(), "Daphnee:LATH");
  EXPECT_EQ(c.gap_count(), 305);
  expect_point(c, 0, 0, 44.162788, -276.861938, 675.696838);
  expect_point(c, 10, 1, 32.640450, -243.122040, 676.571472);
  expect_point(c, 579, 50, 623.751526, 610.844727, 99.682587);
  EXPECT_EQ(f.analog.rows(), 580);
  EXPECT_EQ(f.analog.cols(), 38 * 20);  // 38 channels at 2000 Hz: 20 samples a frame
  EXPECT_EQ(c.find_marker("LATH"), 50);  // the Vicon `Subject:` prefix is optional
}

TEST(RealData, QualisysC3d) {
  FETRANS_REQUIRE_REALDATA();
  const C3dFile f = read_c3d_file(real("c3d/Qualisys.c3d"));
  const MotionClip& c = f.clip;
  EXPECT_EQ(c.markers(), 55);
  EXPECT_EQ(c.frames(), 340);
  EXPECT_DOUBLE_EQ(c.fps, 200.0);
  EXPECT_EQ(f.first_frame, 705);
  EXPECT_EQ(c.marker_names.front(), "L_IAS");
  EXPECT_EQ(c.marker_names.back(), "R_SAJ");
  EXPECT_EQ(c.gap_count(), 0);
  expect_point(c, 0, 0, -220.122620, 306.424805, 846.336121);
  expect_point(c, 339, 54, 2198.347412, 12.150410, 1302.315552);
  EXPECT_NEAR(f.residuals(0, 0), 1.4484129, 1e-6);  // py-c3d
  EXPECT_NEAR(f.residuals(0, 54), 2.7443612, 1e-6);
  EXPECT_EQ(f.analog.cols(), 69 * 10);
}

TEST(RealData, OptotrakC3dIsTruncatedAndReadWithTheOption) {
  FETRANS_REQUIRE_REALDATA();
  // The file declares 1149 frames but holds 29 (cut short): refused by default...
  try {
    read_c3d(real("c3d/Optotrak.c3d"));
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.byte_offset(), 28640);
    EXPECT_NE(std::string(e.what()).find("1149 frames of 54 points"), std::string::npos) << e.what();
  }
  // ...and read as ezc3d and py-c3d read it with allow_truncated.
  C3dReadOptions options;
  options.allow_truncated = true;
  const C3dFile f = read_c3d_file(real("c3d/Optotrak.c3d"), options);
  const MotionClip& c = f.clip;
  EXPECT_EQ(c.markers(), 54);
  EXPECT_EQ(c.frames(), 29);
  EXPECT_DOUBLE_EQ(c.fps, 30.0);
  EXPECT_EQ(c.marker_names[0], "Marker_1");
  EXPECT_EQ(c.gap_count(), 59);
  EXPECT_TRUE(c.is_gap(0, 53));
  expect_point(c, 0, 0, 326.313751, 328.631134, -366.170624);
  expect_point(c, 10, 53, 1223.070923, 343.218292, -285.654510);
  expect_point(c, 28, 1, 317.574646, 319.392456, -498.704346);
  EXPECT_NEAR(f.residuals(0, 0), 999.0, 1e-3);  // py-c3d: residual byte 127 × |scale| 7.866
}

TEST(RealData, ViconRewriteKeepsEverything) {
  FETRANS_REQUIRE_REALDATA();
  const C3dFile f = read_c3d_file(real("c3d/Vicon.c3d"));
  const auto path = (testing::fresh_temp_dir("realdata-rewrite") / "vicon.c3d").string();
  write_c3d_file(path, f);
  const C3dFile back = read_c3d_file(path);
  ASSERT_EQ(back.parameters.groups.size(), f.parameters.groups.size());
  for (std::size_t g = 0; g < f.parameters.groups.size(); ++g) {
    EXPECT_EQ(back.parameters.groups[g].name, f.parameters.groups[g].name);
    EXPECT_EQ(back.parameters.groups[g].parameters.size(), f.parameters.groups[g].parameters.size())
        << f.parameters.groups[g].name;
  }
  const auto* force = back.parameters.find("FORCE_PLATFORM", "CORNERS");
  ASSERT_NE(force, nullptr);
  EXPECT_EQ(force->bytes, f.parameters.find("FORCE_PLATFORM", "CORNERS")->bytes);
  // Both float storage: points, gaps, analog exactly the same.
  EXPECT_TRUE(back.clip.data.cwiseEqual(f.clip.data).count() + 3 * f.clip.gap_count() == f.clip.data.size());
  EXPECT_TRUE(back.analog == f.analog);
}

TEST(RealData, TextGrids) {
  FETRANS_REQUIRE_REALDATA();
  const auto phones = read_textgrid_phones(real("textgrid/mfa_michael.TextGrid"));
  ASSERT_EQ(phones.intervals.size(), 18u);
  EXPECT_EQ(phones.intervals[0].label, "m");
  EXPECT_DOUBLE_EQ(phones.intervals[0].end, 0.11);
  EXPECT_EQ(phones.intervals[1].label, "ɑ");
  EXPECT_EQ(phones.intervals.back().label, "ɚ");
  EXPECT_DOUBLE_EQ(phones.intervals.back().start, 1.2);
  EXPECT_DOUBLE_EQ(phones.intervals.back().end, 1.358685);

  const auto bobby = read_textgrid(real("textgrid/praatio_bobby_phones.TextGrid"));
  ASSERT_EQ(bobby.size(), 1u);
  EXPECT_EQ(bobby[0].name, "phone");
  ASSERT_EQ(bobby[0].intervals.size(), 15u);
  EXPECT_DOUBLE_EQ(bobby[0].intervals[0].start, 0.0124716553288);
  EXPECT_DOUBLE_EQ(bobby[0].intervals[1].start, 0.06469123242311078);
  EXPECT_EQ(bobby[0].intervals[1].label, "B");
  EXPECT_EQ(with_stress_stripped(without_silence({bobby[0].intervals, ""})).intervals[1].label, "AA");

  const auto words = read_textgrid(real("textgrid/praatio_bobby_words.TextGrid"));
  ASSERT_EQ(words.size(), 2u);
  EXPECT_EQ(words[1].intervals[1].label, "BOBBY RIPPED THE LEDGER");
  EXPECT_DOUBLE_EQ(words[0].intervals.back().end, 1.18979591837);

  const auto mary = read_textgrid(real("textgrid/praatio_mary.TextGrid"));  // short format, IPA
  ASSERT_EQ(mary.size(), 3u);
  EXPECT_EQ(mary[0].intervals.size(), 16u);
  EXPECT_EQ(mary[1].intervals.size(), 6u);
  EXPECT_EQ(mary[1].intervals[1].label, "mary");
  EXPECT_DOUBLE_EQ(mary[1].intervals[1].end, 0.6755499913498981);
  EXPECT_TRUE(mary[2].is_point_tier);
  ASSERT_EQ(mary[2].intervals.size(), 4u);
  EXPECT_DOUBLE_EQ(mary[2].intervals[0].start, 0.5978689404359245);
  EXPECT_EQ(mary[2].intervals[0].label, "120");
}

TEST(RealData, LabFiles) {
  FETRANS_REQUIRE_REALDATA();
  const auto p225 = read_lab(real("lab/p225_001.lab"));
  ASSERT_EQ(p225.intervals.size(), 15u);
  EXPECT_EQ(p225.intervals[2].label, "p");
  EXPECT_DOUBLE_EQ(p225.intervals[0].end, 0.085);
  EXPECT_DOUBLE_EQ(p225.intervals.back().start, 1.76);
  EXPECT_DOUBLE_EQ(p225.intervals.back().end, 2.04);

  const auto a0001 = read_lab(real("lab/arctic_a0001_phone_align.lab"));
  ASSERT_EQ(a0001.intervals.size(), 37u);
  EXPECT_EQ(a0001.intervals[0].label, "sil");
  EXPECT_EQ(a0001.intervals[1].label, "ao");
  EXPECT_DOUBLE_EQ(a0001.intervals[1].start, 0.205);
  EXPECT_DOUBLE_EQ(a0001.intervals.back().end, 3.335);

  const auto a0009 = read_lab(real("lab/arctic_a0009_phone.lab"));
  ASSERT_EQ(a0009.intervals.size(), 40u);
  EXPECT_EQ(a0009.intervals[1].label, "hh");
  EXPECT_DOUBLE_EQ(a0009.intervals.back().start, 2.925);
}

TEST(RealData, FacialMocapCsv) {
  FETRANS_REQUIRE_REALDATA();
  const struct {
    const char* file;
    Index frames;
    double last_value_cm;
  } cases[] = {{"CheeksMoCap_60fps_cm.csv", 1499, 0.52509},
               {"EyebrowsMoCap_60fps_cm.csv", 902, 1.92246},
               {"JawMoCap_60fps_cm.csv", 1590, 0.79671},
               {"NoseMoCap_60fps_cm.csv", 962, 0.84893}};
  for (const auto& c : cases) {
    const MotionClip clip = read_motion(real(std::string("facial_mocap/") + c.file));
    EXPECT_EQ(clip.markers(), 41) << c.file;
    EXPECT_EQ(clip.frames(), c.frames) << c.file;
    EXPECT_DOUBLE_EQ(clip.fps, 60.0) << c.file;
    EXPECT_EQ(clip.marker_names.front(), "Chin");
    EXPECT_EQ(clip.marker_names.back(), "Reyebrow_Outside");
    EXPECT_NEAR(clip.data(clip.frames() - 1, 122), c.last_value_cm * 10.0, 1e-9) << c.file;  // cm -> mm
    EXPECT_GE(clip.find_marker("ForeHead_M"), 0);
  }
  const MotionClip cheeks = read_motion(real("facial_mocap/CheeksMoCap_60fps_cm.csv"));
  EXPECT_NEAR(cheeks.data(0, 0), 140.5045, 1e-9);
}

}  // namespace
}  // namespace fetrans
