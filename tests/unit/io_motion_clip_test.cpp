#include "fetrans/io/motion_clip.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {
namespace {

MotionClip three_markers() {
  MotionClip clip;
  clip.dims = 3;
  clip.fps = 100;
  clip.marker_names = {"Actor:NoseTip", "Actor:LipUpper", "Actor:Chin"};
  clip.data.resize(2, 9);
  for (Index c = 0; c < 9; ++c) {
    clip.data(0, c) = c;
    clip.data(1, c) = 10 + c;
  }
  clip.data.block(1, 3, 1, 3).setConstant(NAN);  // LipUpper missing in frame 1
  clip.source = "take.c3d";
  return clip;
}

TEST(MotionClip, GapsAndShape) {
  const auto clip = three_markers();
  EXPECT_EQ(clip.frames(), 2);
  EXPECT_EQ(clip.markers(), 3);
  EXPECT_TRUE(clip.is_gap(1, 1));
  EXPECT_FALSE(clip.is_gap(0, 1));
  EXPECT_EQ(clip.gap_count(), 1);
  EXPECT_NO_THROW(clip.validate());
}

TEST(MotionClip, SelectReordersAndMatchesWithoutSubjectPrefix) {
  const auto clip = three_markers();
  const auto picked = clip.select({"Chin", "Actor:NoseTip"});
  ASSERT_EQ(picked.markers(), 2);
  EXPECT_EQ(picked.marker_names, (std::vector<std::string>{"Chin", "Actor:NoseTip"}));
  EXPECT_EIGEN_NEAR(picked.marker(0), clip.marker(2), 0.0);
  EXPECT_EIGEN_NEAR(picked.marker(1), clip.marker(0), 0.0);
  EXPECT_EQ(clip.find_marker("Other:Chin"), 2);
  EXPECT_EQ(clip.find_marker("Forehead"), -1);
}

TEST(MotionClip, SelectNamesTheMissingMarkerAndTheSource) {
  try {
    three_markers().select({"Chin", "BrowLeft"});
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "marker 'BrowLeft' is not in take.c3d");
  }
}

TEST(MotionClip, ValidateRefusesInconsistentClips) {
  auto clip = three_markers();
  clip.marker_names.push_back("Extra");
  EXPECT_THROW(clip.validate(), ShapeError);
  clip = three_markers();
  clip.marker_names[2] = "Actor:NoseTip";
  try {
    clip.validate();
    FAIL() << "no exception";
  } catch (const ShapeError& e) {
    EXPECT_STREQ(e.what(), "take.c3d: marker name 'Actor:NoseTip' appears twice");
  }
  clip = three_markers();
  clip.dims = 4;
  EXPECT_THROW(clip.validate(), ShapeError);
}

}  // namespace
}  // namespace fetrans
