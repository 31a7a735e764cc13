#include "perception/costmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "gtest/gtest.h"

namespace aio {
namespace {

OccupancyGrid RandomGrid(int w, int h, double fill, uint32_t seed) {
  OccupancyGrid grid;
  grid.width = w;
  grid.height = h;
  grid.resolution_m = 0.1;
  grid.origin_x_m = -1.3;
  grid.origin_y_m = 2.2;
  grid.occupied.assign(w * h, 0);
  std::mt19937 rng(seed);
  std::bernoulli_distribution occupied(fill);
  for (auto& c : grid.occupied) c = occupied(rng) ? 1 : 0;
  return grid;
}

// Distance from cell (x, y)'s centre to the nearest occupied centre, by
// checking every occupied cell.
double BruteForceDistance(const OccupancyGrid& g, int x, int y) {
  double best = std::numeric_limits<double>::infinity();
  for (int oy = 0; oy < g.height; ++oy) {
    for (int ox = 0; ox < g.width; ++ox) {
      if (!g.occupied[g.Index(ox, oy)]) continue;
      best = std::min(best, std::hypot(ox - x, oy - y) * g.resolution_m);
    }
  }
  return best;
}

perception::PerceptionConfig Config(double min_distance, double inflation) {
  perception::PerceptionConfig config;
  config.set_min_distance_m(min_distance);
  config.set_inflation_m(inflation);
  return config;
}

TEST(CostmapTest, DistanceFieldMatchesBruteForceOnRandomGrids) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    for (double fill : {0.02, 0.2}) {
      const OccupancyGrid grid = RandomGrid(37, 23, fill, seed);
      auto map = Costmap::Create(grid, Config(0.3, 0.2));
      ASSERT_TRUE(map.ok()) << map.status();
      for (int y = 0; y < grid.height; ++y) {
        for (int x = 0; x < grid.width; ++x) {
          ASSERT_NEAR(map->CellDistance(x, y), BruteForceDistance(grid, x, y),
                      1e-5)
              << "cell " << x << "," << y << " seed " << seed;
        }
      }
    }
  }
}

TEST(CostmapTest, LethalAndInflationBands) {
  const OccupancyGrid grid = RandomGrid(40, 30, 0.05, 7);
  const double min_d = 0.3, infl = 0.2;
  auto map = Costmap::Create(grid, Config(min_d, infl));
  ASSERT_TRUE(map.ok()) << map.status();
  int lethal = 0, inflated = 0, free = 0;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const double d = BruteForceDistance(grid, x, y);
      const double cost = map->CellCost(x, y);
      if (d < min_d - 1e-6) {
        EXPECT_TRUE(map->LethalCell(x, y));
        EXPECT_EQ(cost, 1.0);
        ++lethal;
      } else if (d > min_d + 1e-6) {
        EXPECT_FALSE(map->LethalCell(x, y)) << x << "," << y;
        const double expected = std::max(0.0, 1.0 - (d - min_d) / infl);
        EXPECT_NEAR(cost, expected, 1e-5) << x << "," << y;
        if (expected > 0.0) ++inflated;
        if (expected == 0.0) ++free;
      }
      const Vec2 c = grid.CellCenter(x, y);
      EXPECT_EQ(map->LethalAt(c.x(), c.y()), map->LethalCell(x, y));
    }
  }
  // The random grid exercises all three bands.
  EXPECT_GT(lethal, 0);
  EXPECT_GT(inflated, 0);
  EXPECT_GT(free, 0);
}

TEST(CostmapTest, OutsideTheMapIsLethal) {
  const OccupancyGrid grid = RandomGrid(10, 10, 0.0, 1);
  auto map = Costmap::Create(grid, Config(0.3, 0.2));
  ASSERT_TRUE(map.ok());
  EXPECT_TRUE(map->LethalCell(-1, 3));
  EXPECT_TRUE(map->LethalCell(3, 10));
  EXPECT_EQ(map->CellCost(10, 0), 1.0);
  // No obstacle at all: nothing inside is lethal or inflated.
  EXPECT_FALSE(map->LethalCell(5, 5));
  EXPECT_EQ(map->CellCost(5, 5), 0.0);
}

TEST(CostmapTest, DistanceAtApproximatesDistanceToAWallFace) {
  // A wall filling column 0; free space to the right. The wall face is at
  // x = origin + resolution.
  OccupancyGrid grid = RandomGrid(30, 30, 0.0, 1);
  for (int y = 0; y < grid.height; ++y) grid.occupied[grid.Index(0, y)] = 1;
  auto map = Costmap::Create(grid, Config(0.3, 0.2));
  ASSERT_TRUE(map.ok());
  const double face_x = grid.origin_x_m + grid.resolution_m;
  for (double d : {0.05, 0.2, 0.55, 1.3}) {
    EXPECT_NEAR(map->DistanceAt(face_x + d, grid.origin_y_m + 1.5), d, 1e-6)
        << d;
  }
  // Inside the wall the distance is 0.
  EXPECT_EQ(map->DistanceAt(grid.origin_x_m + 0.01, grid.origin_y_m + 1.5),
            0.0);
}

TEST(CostmapTest, DistanceAtIsTheBilinearFieldEverywhere) {
  // Reference: bilinear interpolation of CellDistance (0 outside the map)
  // minus half a cell, clamped at 0; checked inside, at and beyond edges.
  const OccupancyGrid grid = RandomGrid(23, 17, 0.05, 5);
  auto map = Costmap::Create(grid, Config(0.3, 0.2));
  ASSERT_TRUE(map.ok());
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> ux(grid.origin_x_m - 0.5,
                                            grid.origin_x_m + 2.8),
      uy(grid.origin_y_m - 0.5, grid.origin_y_m + 2.2);
  for (int i = 0; i < 5000; ++i) {
    const double x = ux(rng), y = uy(rng);
    const double gx = (x - grid.origin_x_m) / grid.resolution_m - 0.5;
    const double gy = (y - grid.origin_y_m) / grid.resolution_m - 0.5;
    const int x0 = static_cast<int>(std::floor(gx));
    const int y0 = static_cast<int>(std::floor(gy));
    const double fx = gx - x0, fy = gy - y0;
    const double d = (1 - fy) * ((1 - fx) * map->CellDistance(x0, y0) +
                                 fx * map->CellDistance(x0 + 1, y0)) +
                     fy * ((1 - fx) * map->CellDistance(x0, y0 + 1) +
                           fx * map->CellDistance(x0 + 1, y0 + 1));
    ASSERT_NEAR(map->DistanceAt(x, y),
                std::max(0.0, d - 0.5 * grid.resolution_m), 1e-9)
        << x << "," << y;
  }
}

TEST(CostmapTest, BoundaryPointsAreTheOutlineOfABlock) {
  OccupancyGrid grid = RandomGrid(12, 12, 0.0, 1);
  for (int y = 3; y < 8; ++y) {
    for (int x = 4; x < 9; ++x) grid.occupied[grid.Index(x, y)] = 1;
  }
  auto map = Costmap::Create(grid, Config(0.3, 0.2));
  ASSERT_TRUE(map.ok());
  // A 5 x 5 block has 16 outline cells and 9 interior ones.
  EXPECT_EQ(map->boundary_points().size(), 16u);
  for (const Vec2& p : map->boundary_points()) {
    EXPECT_TRUE(grid.OccupiedAt(p.x(), p.y()));
  }
}

TEST(CostmapTest, RejectsInconsistentGridAndNegativeDistances) {
  OccupancyGrid grid = RandomGrid(5, 5, 0.0, 1);
  grid.occupied.pop_back();
  EXPECT_FALSE(Costmap::Create(grid, Config(0.3, 0.2)).ok());
  grid = RandomGrid(5, 5, 0.0, 1);
  grid.resolution_m = 0.0;
  EXPECT_FALSE(Costmap::Create(grid, Config(0.3, 0.2)).ok());
  grid = RandomGrid(5, 5, 0.0, 1);
  auto bad = Costmap::Create(grid, Config(-0.1, 0.2));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("min_distance_m"), std::string::npos);
}

}  // namespace
}  // namespace aio
