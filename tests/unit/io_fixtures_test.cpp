// The C3D reader on files written by other programs (data/fixtures/io/README.md says how).

#include <gtest/gtest.h>

#include "fetrans/io/c3d.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

TEST(C3dFixtures, FloatFileWrittenByEzc3d) {
  const C3dFile f = read_c3d_file(testing::fixture_path("io/ezc3d_float.c3d").string());
  const MotionClip& c = f.clip;
  ASSERT_EQ(c.frames(), 4);
  EXPECT_EQ(c.marker_names, (std::vector<std::string>{"Nose", "LipUpper", "Chin"}));
  EXPECT_DOUBLE_EQ(c.fps, 50.0);
  EXPECT_EQ(c.gap_count(), 1);
  EXPECT_TRUE(c.is_gap(2, 1));
  // The values are exact in float32: compared exactly.
  for (Index t = 0; t < 4; ++t)
    for (Index m = 0; m < 3; ++m) {
      if (t == 2 && m == 1) continue;
      EXPECT_EQ(c.data(t, 3 * m), 10.0 * m + t);
      EXPECT_EQ(c.data(t, 3 * m + 1), -20.5 + m);
      EXPECT_EQ(c.data(t, 3 * m + 2), 100.25 * (m + 1));
    }
}

TEST(C3dFixtures, IntegerFileWrittenByPyC3d) {
  const C3dFile f = read_c3d_file(testing::fixture_path("io/pyc3d_integer.c3d").string());
  const MotionClip& c = f.clip;
  ASSERT_EQ(c.frames(), 3);
  EXPECT_EQ(c.marker_names, (std::vector<std::string>{"Forehead", "Jaw"}));
  EXPECT_DOUBLE_EQ(c.fps, 120.0);
  EXPECT_TRUE(c.is_gap(1, 1));
  EXPECT_EQ(c.gap_count(), 1);
  // int16 × float32(0.1): 1500 × 0.1f = 150.0000022 mm; within 1e-5 mm of the decimal values.
  EXPECT_NEAR(c.data(2, 0), 3.0, 1e-5);
  EXPECT_NEAR(c.data(0, 3), 150.0, 1e-5);
  EXPECT_NEAR(c.data(0, 4), -150.0, 1e-5);
  EXPECT_NEAR(c.data(2, 5), 75.5, 1e-5);
  EXPECT_NEAR(f.residuals(0, 0), 0.5, 1e-6);  // residual byte 5 × 0.1
  EXPECT_EQ(f.residuals(1, 1), -1.0f);
}

}  // namespace
}  // namespace fetrans
