#include "sim/distance_field.h"

#include <gtest/gtest.h>

#include <random>

namespace aio {
namespace {

TEST(DistanceFieldTest, MatchesBruteForceNearestCell) {
  OccupancyGrid g;
  g.width = 37;
  g.height = 23;
  g.resolution_m = 0.1;
  g.origin_x_m = -1.0;
  g.origin_y_m = 0.5;
  g.occupied.assign(g.width * g.height, 0);
  std::mt19937_64 rng(4);
  std::bernoulli_distribution occ(0.03);
  for (auto& c : g.occupied) c = occ(rng);
  const DistanceField f(g);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const Vec2 p = g.CellCenter(x, y);
      double best = 1e9;
      for (int oy = 0; oy < g.height; ++oy)
        for (int ox = 0; ox < g.width; ++ox) {
          if (!g.occupied[g.Index(ox, oy)]) continue;
          const Vec2 lo = g.CellCenter(ox, oy) - Vec2(0.05, 0.05);
          const Vec2 q(std::clamp(p.x(), lo.x(), lo.x() + 0.1),
                       std::clamp(p.y(), lo.y(), lo.y() + 0.1));
          best = std::min(best, (p - q).norm());
        }
      const double edge =
          std::min({p.x() - g.origin_x_m, g.origin_x_m + 3.7 - p.x(),
                    p.y() - g.origin_y_m, g.origin_y_m + 2.3 - p.y()});
      // The transform finds the nearest cell by centre distance; its square
      // distance can exceed the true minimum by under half a cell.
      EXPECT_NEAR(f.CellClearance(x, y), std::min(best, edge), 0.05 + 1e-9)
          << x << "," << y;
      EXPECT_GE(f.CellClearance(x, y), std::min(best, edge) - 1e-9);
    }
  }
}

TEST(DistanceFieldTest, EmptyGridOnlyEdges) {
  OccupancyGrid g;
  g.width = 10;
  g.height = 10;
  g.resolution_m = 1.0;
  g.occupied.assign(100, 0);
  const DistanceField f(g);
  Vec2 q;
  EXPECT_FALSE(f.NearestObstaclePoint(Vec2(5, 5), &q));
  EXPECT_DOUBLE_EQ(f.Clearance(Vec2(5, 5)), 5.0);
  EXPECT_DOUBLE_EQ(f.Clearance(Vec2(-1, 5)), 0.0);
}

}  // namespace
}  // namespace aio
