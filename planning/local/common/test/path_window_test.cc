#include "planning/local/common/path_window.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

Path2 LPath() {  // (0,0) -> (4,0) -> (4,4)
  Path2 path;
  for (int i = 0; i <= 4; ++i) path.push_back({1.0 * i, 0.0, 0.0});
  for (int i = 1; i <= 4; ++i) path.push_back({4.0, 1.0 * i, M_PI / 2});
  return path;
}

TEST(PathWindowTest, FollowsThePathFromTheRobotsProjection) {
  const PathWindow w({1.5, 0.2, 0.0}, LPath(), {4.0, 2.0, 0.0}, 10.0);
  // Vertices after the projection (1.5, 0): (2,0), (3,0), (4,0), (4,1), then
  // the subgoal (the vertex (4,2) equals it).
  ASSERT_GE(w.polyline().size(), 5u);
  EXPECT_EQ(w.polyline().front(), Vec2(2.0, 0.0));
  EXPECT_EQ(w.end(), Vec2(4.0, 2.0));
  EXPECT_NEAR(w.length(), std::hypot(0.5, 0.2) + 2.0 + 2.0, 1e-9);
  EXPECT_NEAR(w.EndHeading(0.0), M_PI / 2, 1e-9);
}

TEST(PathWindowTest, CutsAtMaxLength) {
  const PathWindow w({0.0, 0.0, 0.0}, LPath(), {4.0, 4.0, 0.0}, 5.0);
  EXPECT_NEAR(w.length(), 5.0, 1e-9);
  EXPECT_NEAR((w.end() - Vec2(4.0, 1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((w.PointAt(4.5) - Vec2(4.0, 0.5)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((w.PointAt(99.0) - w.end()).norm(), 0.0, 1e-12);
}

TEST(PathWindowTest, WithoutPathIsTheStraightLine) {
  const PathWindow w({0.0, 0.0, 0.0}, {}, {3.0, 4.0, 0.0}, 10.0);
  ASSERT_EQ(w.polyline().size(), 1u);
  EXPECT_NEAR(w.length(), 5.0, 1e-12);
  Vec2 tangent;
  double s;
  const Vec2 q = w.Closest(Vec2(3.0, 0.0), &tangent, &s);
  EXPECT_NEAR(s, 1.8, 1e-12);
  EXPECT_NEAR((q - Vec2(1.08, 1.44)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(tangent.x(), 0.6, 1e-12);
}

}  // namespace
}  // namespace aio
