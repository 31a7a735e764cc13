#include "planning/local/dwa/local_guide.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

Costmap Open(int w, int h, int bx0 = -1, int by0 = 0, int bx1 = -2,
             int by1 = 0) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution_m = 0.1;
  g.occupied.assign(w * h, 0);
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) g.occupied[g.Index(x, y)] = 1;
  }
  return *Costmap::Create(g, perception::PerceptionConfig());
}

// A scan whose beams around angle 0 hit a wall segment 1 m ahead.
Scan WallAhead(double half_width_m) {
  Scan s;
  s.angle_min_rad = -M_PI;
  s.angle_increment_rad = 2 * M_PI / 360;
  s.range_max_m = 3.5;
  for (int i = 0; i < 360; ++i) {
    const double a = s.angle(i);
    const double y = std::tan(a);
    s.ranges.push_back(std::cos(a) > 0 && std::abs(y) <= half_width_m
                           ? float(1.0 / std::cos(a))
                           : 3.5f);
  }
  return s;
}

planning::DwaConfig Config() { return planning::DwaConfig(); }

TEST(LocalGuideTest, LineOfSightGivesTheSubgoal) {
  const Costmap map = Open(100, 100);
  LocalGuide guide(Config());
  const auto c =
      guide.Carrot(map, nullptr, Pose2{2, 5, 0}, Vec2(5, 5), 0.45, 0.01);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR((*c - Vec2(5, 5)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(guide.detour());
}

TEST(LocalGuideTest, RoutesAroundAnObstacleSeenOnlyInTheScan) {
  const Costmap map = Open(100, 100);
  LocalGuide guide(Config());
  const Scan scan = WallAhead(0.5);  // wall x = 3 m, y in [4.5, 5.5]
  const auto c =
      guide.Carrot(map, &scan, Pose2{2, 5, 0}, Vec2(5, 5), 0.45, 0.01);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(guide.detour());
  // The carrot lies off the blocked straight line, about 1 m along.
  EXPECT_GT(std::abs(c->y() - 5.0), 0.4);
  EXPECT_NEAR((*c - Vec2(2, 5)).norm(), 1.0, 0.3);
  // Every route point keeps the inflation distance from the wall points
  // (up to half a cell diagonal).
  for (const Vec2& p : guide.route()) {
    if ((p - Vec2(2, 5)).norm() < 0.1) continue;
    for (int i = 0; i < scan.size(); ++i) {
      if (scan.ranges[i] >= 3.49) continue;
      const Vec2 h(2 + scan.ranges[i] * std::cos(scan.angle(i)),
                   5 + scan.ranges[i] * std::sin(scan.angle(i)));
      EXPECT_GE((p - h).norm(), 0.45 - 1e-9);
    }
  }
}

TEST(LocalGuideTest, NoRouteToABlockedOrEnclosedTarget) {
  // Target inside a static block.
  const Costmap map = Open(100, 100, 40, 40, 60, 60);
  LocalGuide guide(Config());
  EXPECT_FALSE(
      guide.Carrot(map, nullptr, Pose2{1, 1, 0}, Vec2(5, 5), 0.45, 0.01)
          .has_value());
}

TEST(LocalGuideTest, FarSubgoalsAreClampedToTheRange) {
  const Costmap map = Open(300, 100);
  LocalGuide guide(Config());  // guide_range_m 4
  const auto c =
      guide.Carrot(map, nullptr, Pose2{1, 5, 0}, Vec2(25, 5), 0.45, 0.01);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->x(), 5.0, 1e-9);
}

}  // namespace
}  // namespace aio
