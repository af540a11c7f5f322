// The bytes the C3D writer produces for a fixed clip are frozen in data/fixtures/io/fetrans_*.c3d,
// which tests/python/test_io_oracles.py reads with ezc3d and py-c3d: a change to the writer's
// output shows up here, and is checked against the independent readers there.
// To regenerate after an intended change: FETRANS_UPDATE_FIXTURES=1 fetrans_io_tests.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/c3d.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

// Marker m in frame t at (10 m + t, −20.5 + 0.25 t, 100 (m + 1) − t) mm, residual 0.5 mm;
// "Face:LipUpper" missing in frame 2. The same numbers are in test_io_oracles.py.
C3dFile golden_clip() {
  C3dFile f;
  f.clip.fps = 100;
  f.clip.marker_names = {"Face:Nose", "Face:LipUpper", "Chin"};
  f.clip.data.resize(5, 9);
  f.residuals.setConstant(5, 3, 0.5f);
  for (Index t = 0; t < 5; ++t)
    for (Index m = 0; m < 3; ++m)
      f.clip.data.row(t).segment(3 * m, 3) << 10.0 * m + t, -20.5 + 0.25 * t, 100.0 * (m + 1) - t;
  f.clip.data.block(2, 3, 1, 3).setConstant(NAN);
  f.residuals(2, 1) = -1;
  return f;
}

void check_golden(const std::string& name, const C3dWriteOptions& options) {
  const std::string bytes = encode_c3d(golden_clip(), options);
  const std::string path = testing::fixture_path("io/" + name).string();
  const char* update = std::getenv("FETRANS_UPDATE_FIXTURES");
  if (update && *update) write_file_atomically(path, bytes);
  EXPECT_TRUE(read_file(path) == bytes)
      << name << " differs from what the writer produces now; if the change is intended, "
      << "regenerate with FETRANS_UPDATE_FIXTURES=1 and rerun tests/python/test_io_oracles.py";
}

TEST(C3dGolden, FloatStorage) {
  C3dWriteOptions options;
  options.scale = 0.1;
  check_golden("fetrans_float.c3d", options);
}

TEST(C3dGolden, IntegerStorage) {
  C3dWriteOptions options;
  options.storage = C3dStorage::Integer;
  options.scale = 0.1;
  check_golden("fetrans_integer.c3d", options);
}

}  // namespace
}  // namespace fetrans
