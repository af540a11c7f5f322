#include "fetrans/report/wireframe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "test_support.hpp"

namespace fetrans {
namespace {

using Links = std::vector<std::array<int, 2>>;

TEST(Wireframe, KnownLinksOnALineWithAnOutlier) {
  MatrixXd points(4, 2);
  points << 0, 0, 1, 0, 2, 0, 10, 0;
  // Nearest-neighbour distances 1, 1, 1, 8: median 1, so links longer than 3 go, except the
  // outlier's link to its nearest marker.
  EXPECT_EQ(wireframe_links(points, 2), (Links{{0, 1}, {0, 2}, {1, 2}, {2, 3}}));
  EXPECT_EQ(wireframe_links(points, 1), (Links{{0, 1}, {1, 2}, {2, 3}}));
}

TEST(Wireframe, LinksAreSortedUniqueAndLeaveNoMarkerAlone) {
  RandomStream random(testing::test_seed(), {1});
  MatrixXd points(60, 2);
  for (Index i = 0; i < points.size(); ++i) points.data()[i] = 100.0 * random.uniform();
  const Links links = wireframe_links(points);
  std::set<int> linked;
  for (std::size_t l = 0; l < links.size(); ++l) {
    EXPECT_LT(links[l][0], links[l][1]);
    if (l > 0) EXPECT_LT(links[l - 1], links[l]);
    linked.insert(links[l][0]);
    linked.insert(links[l][1]);
  }
  EXPECT_EQ(linked.size(), 60u);
  EXPECT_LE(links.size(), 60u * 3u);
}

TEST(Wireframe, DepthKeepsMarkersThatOverlapInFrontApart) {
  // Two rows of markers 10 mm apart, and one 100 mm behind the first: in 3D its nearest marker
  // is still the first, but no other link reaches it.
  MatrixXd points(5, 3);
  points << 0, 0, 0, 10, 0, 0, 0, 10, 0, 10, 10, 0, 0, 0, -100;
  EXPECT_EQ(wireframe_links(points, 2), (Links{{0, 1}, {0, 2}, {0, 4}, {1, 3}, {2, 3}}));
}

TEST(Wireframe, MarkersWithAGapGetNoLink) {
  MatrixXd points(4, 2);
  points << 0, 0, 1, 0, NAN, 0, 0, 1;
  for (const auto& link : wireframe_links(points)) {
    EXPECT_NE(link[0], 2);
    EXPECT_NE(link[1], 2);
  }
  MatrixXd one(1, 2);
  one << 0, 0;
  EXPECT_TRUE(wireframe_links(one).empty());
}

TEST(Wireframe, RefusesBadArguments) {
  EXPECT_EQ(testing::error_of<ShapeError>([] { wireframe_links(MatrixXd::Zero(3, 4)); }),
            "wireframe_links: points has 4 columns; expected 2 or 3");
  EXPECT_EQ(testing::error_of<InvalidArgument>([] { wireframe_links(MatrixXd::Zero(3, 2), 0); }),
            "wireframe_links: neighbours (0) must be at least 1");
  EXPECT_EQ(testing::error_of<ShapeError>([] { view_axes(MatrixXd::Zero(3, 4)); }),
            "view_axes: points has 4 columns; expected 2 or 3");
}

// A face-like cloud: wide along `wide`, tall along `tall`, shallow along `shallow`.
MatrixXd cloud(int wide, int tall, int shallow) {
  RandomStream random(testing::test_seed(), {2});
  MatrixXd points(50, 3);
  for (Index i = 0; i < points.rows(); ++i) {
    points(i, wide) = 150.0 * random.uniform();
    points(i, tall) = 200.0 * random.uniform();
    points(i, shallow) = 40.0 * random.uniform();
  }
  return points;
}

TEST(Wireframe, ViewAxesFollowTheShallowestAxis) {
  // y up, z out of the face (the synthetic corpus).
  auto views = view_axes(cloud(0, 1, 2));
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].right_axis, 0);
  EXPECT_EQ(views[0].up_axis, 1);
  EXPECT_EQ(views[1].right_axis, 2);
  EXPECT_EQ(views[1].up_axis, 1);
  // z up, the face looking along y (Vicon).
  views = view_axes(cloud(0, 2, 1));
  EXPECT_EQ(views[0].right_axis, 0);
  EXPECT_EQ(views[0].up_axis, 2);
  EXPECT_EQ(views[1].right_axis, 1);
  EXPECT_EQ(views[1].up_axis, 2);
  // 2D: one view, x right and y up.
  views = view_axes(MatrixXd::Zero(5, 2));
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].right_axis, 0);
  EXPECT_EQ(views[0].up_axis, 1);
}

}  // namespace
}  // namespace fetrans
