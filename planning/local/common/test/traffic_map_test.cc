// TrafficMap: the share of the recent past someone was near a place.

#include "planning/local/common/traffic_map.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace aio {
namespace {

OccupancyGrid Room() {
  OccupancyGrid g;
  g.width = 100;
  g.height = 50;
  g.resolution_m = 0.1;
  g.origin_x_m = -1.0;
  g.occupied.assign(g.width * g.height, 0);
  return g;  // x in [-1, 9), y in [0, 5)
}

DynamicObstacle At(double x, double y) {
  DynamicObstacle p;
  p.position = Vec2(x, y);
  p.radius = 0.3;
  return p;
}

TEST(TrafficMapTest, StandingFillsAndLeavingFades) {
  constexpr double kMemory = 10.0;
  TrafficMap map(0.1, kMemory, /*reach_m=*/0.2);
  const OccupancyGrid room = Room();
  double t = 0.0;
  for (; t < 30.0 - 1e-9; t += 0.1) map.Observe({At(2.0, 2.0)}, t, room);
  map.Observe({At(2.0, 2.0)}, t, room);
  // 30 s of standing against a 10 s memory: 1 - e^-3.
  EXPECT_NEAR(map.Share(2.0, 2.0), 1.0 - std::exp(-3.0), 1e-3);
  EXPECT_NEAR(map.Share(2.45, 2.0), 1.0 - std::exp(-3.0), 1e-3);  // within 0.3 + 0.2
  EXPECT_EQ(map.Share(2.55, 2.0), 0.0);
  EXPECT_EQ(map.Share(5.0, 2.0), 0.0);
  EXPECT_EQ(map.Share(-5.0, 2.0), 0.0);  // off the map
  EXPECT_EQ(map.Share(-1e30, 2.0), 0.0);
  EXPECT_EQ(map.Share(2.0, std::nan("")), 0.0);
  // Gone for 10 s: faded by e^-1.
  const double before = map.Share(2.0, 2.0);
  for (int k = 0; k < 100; ++k) map.Observe({At(8.0, 4.0)}, t += 0.1, room);
  EXPECT_NEAR(map.Share(2.0, 2.0), before * std::exp(-1.0), 1e-3);
  map.Observe({At(1e30, 2.0), At(std::nan(""), 1.0)}, t += 0.1, room);  // off the map: not marked
  map.Reset();
  map.Observe({}, t += 0.1, room);
  EXPECT_EQ(map.Share(8.0, 4.0), 0.0);
}

TEST(TrafficMapTest, PacingLineGetsItsShareAndTheSideNone) {
  constexpr double kMemory = 30.0;
  TrafficMap map(0.1, kMemory, 0.2);
  const OccupancyGrid room = Room();
  // Pacing x in [0, 8] at y = 2, 1 m/s: the disc (0.5 m each side) covers
  // a point on the line 1 s of every 8.
  double t = 0.0;
  for (int k = 0; k < 3000; ++k) {
    t = 0.1 * k;
    const double phase = std::fmod(t, 16.0);
    const double x = phase < 8.0 ? phase : 16.0 - phase;
    map.Observe({At(x, 2.0)}, t, room);
  }
  EXPECT_NEAR(map.Share(4.0, 2.0), 1.0 / 8.0, 0.02);
  EXPECT_GT(map.Share(4.0, 2.4), 0.05);
  EXPECT_EQ(map.Share(4.0, 3.0), 0.0);
}

TEST(TrafficMapTest, AGapCountsAtMostMaxGap) {
  TrafficMap map(0.1, 10.0, 0.0);
  const OccupancyGrid room = Room();
  map.Observe({At(1.0, 1.0)}, 0.0, room);
  map.Observe({At(1.0, 1.0)}, 5.0, room);  // 5 s unwatched: 0.5 s counted
  // (faded to the middle of the half second it counts for)
  EXPECT_NEAR(map.Share(1.0, 1.0), TrafficMap::kMaxGapS / 10.0 * std::exp(-0.025), 1e-5);
}

TEST(TrafficMapTest, LongRunsKeepTheirShare) {
  // Hours of marks (the rebasing of the fading weights) keep the share.
  TrafficMap map(0.1, 5.0, 0.0);
  const OccupancyGrid room = Room();
  double t = 0.0;
  for (int k = 0; k < 100000; ++k) map.Observe({At(3.0, 3.0)}, t = 0.1 * k, room);
  EXPECT_NEAR(map.Share(3.0, 3.0), 1.0, 1e-3);
}

}  // namespace
}  // namespace aio
