#include "planning/local/test_support/planner_scene.h"

#include <cmath>

#include "gtest/gtest.h"
#include "planning/local/test_support/map_server_grid.h"

namespace aio {
namespace test_support {
namespace {

TEST(MapServerGridTest, LoadsEvalIndoorWithRosOrientation) {
  auto grid = LoadMapServerGrid("data/arena_eval/maps/eval_indoor/map.yaml");
  ASSERT_TRUE(grid.ok()) << grid.status();
  EXPECT_EQ(grid->width, 101);
  EXPECT_EQ(grid->height, 101);
  EXPECT_DOUBLE_EQ(grid->resolution_m, 0.3);
  // The scenario's robot start is free; the map's border is wall.
  EXPECT_FALSE(grid->OccupiedAt(3.66, 3.1));
  EXPECT_TRUE(grid->Occupied(0, 0));
  // Image row 90 (from the top) is free from column 8 to 32, i.e. cell row
  // 10 from the bottom: checks the vertical flip.
  EXPECT_FALSE(grid->Occupied(8, 10));
  EXPECT_TRUE(grid->Occupied(7, 10));
  EXPECT_TRUE(grid->Occupied(33, 10));
}

TEST(MapServerGridTest, MissingFileIsNotFound) {
  auto grid = LoadMapServerGrid("no/such/map.yaml");
  EXPECT_EQ(grid.status().code(), absl::StatusCode::kNotFound);
}

TEST(PlannerSceneTest, ScanHitsWallAtExpectedRange) {
  OccupancyGrid grid = MakeEmptyGrid(40, 40, 0.1, false);
  AddBox(3.0, 0.0, 4.0, 4.0, &grid);  // cells with centres x >= 3.0
  const Scan scan = CastScan(grid, {}, Pose2{1.0, 2.0, 0.0}, 360, 3.5);
  ASSERT_EQ(scan.size(), 360);
  // Beam 180 points along +x; the first wall cell spans x in [3.0, 3.1].
  EXPECT_NEAR(scan.ranges[180], 2.0, 1e-6);
  EXPECT_NEAR(scan.ranges[0], 1.0, 1e-6);  // -x: the map edge counts as wall
  const Scan open = CastScan(MakeEmptyGrid(100, 100, 0.1, false), {},
                             Pose2{5.0, 5.0, 0.3}, 360, 3.5);
  EXPECT_FLOAT_EQ(open.ranges[77], 3.5);
}

TEST(PlannerSceneTest, ScanSeesDisc) {
  OccupancyGrid grid = MakeEmptyGrid(40, 40, 0.1, false);
  DynamicObstacle disc;
  disc.position = Vec2(2.0, 2.0);
  disc.radius = 0.25;
  const Scan scan = CastScan(grid, {disc}, Pose2{1.0, 2.0, 0.0}, 360, 3.5);
  EXPECT_NEAR(scan.ranges[180], 0.75, 1e-6);
}

TEST(PlannerSceneTest, UnicycleArcIsExact) {
  // A quarter circle of radius 1.
  const Pose2 p = IntegrateUnicycle({0, 0, 0}, {M_PI / 2, M_PI / 2}, 1.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.theta, M_PI / 2, 1e-12);
}

TEST(PlannerSceneTest, BenchmarkSceneIsDeterministicAndFree) {
  auto a = MakeBenchmarkScene({});
  auto b = MakeBenchmarkScene({});
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a->obstacles.size(), 20u);
  for (size_t i = 0; i < a->obstacles.size(); ++i) {
    EXPECT_EQ(a->obstacles[i].position, b->obstacles[i].position);
    EXPECT_GE((a->obstacles[i].position - a->pose.position()).norm(), 1.0);
  }
  EXPECT_FALSE(a->costmap->LethalAt(a->pose.x, a->pose.y));
  EXPECT_NEAR(Distance(a->subgoal, a->pose), 3.5, 0.11);
  BenchmarkSceneOptions corridor;
  corridor.map_yaml = "";
  auto c = MakeBenchmarkScene(corridor);
  ASSERT_TRUE(c.ok());
  EXPECT_FALSE(c->costmap->LethalAt(c->pose.x, c->pose.y));
}

}  // namespace
}  // namespace test_support
}  // namespace aio
