#include <cmath>

#include "gtest/gtest.h"
#include "planning/global/global_planner.h"
#include "planning/global/test/test_maps.h"

namespace aio {
namespace {

using testing_maps::Empty;
using testing_maps::FillBox;
using testing_maps::MakeCostmap;
using testing_maps::Ring;
using Algorithm = planning::OmplConfig::Algorithm;

planning::GlobalPlannerConfig OmplConfig(Algorithm algorithm) {
  planning::GlobalPlannerConfig config;
  config.mutable_ompl()->set_algorithm(algorithm);
  config.mutable_ompl()->set_time_limit_s(0.2);
  config.set_seed(5);
  return config;
}

std::unique_ptr<GlobalPlanner> Make(const planning::GlobalPlannerConfig& c) {
  auto planner = GlobalPlanner::Create(c);
  EXPECT_TRUE(planner.ok()) << planner.status();
  return *std::move(planner);
}

// A 10 m x 6 m room with a wall across it at x = 5 m and a door at the top.
OccupancyGrid WallWithDoor() {
  OccupancyGrid g = Empty(100, 60, 0.1);
  Ring(&g, 0, 0, 99, 59);
  FillBox(&g, 49, 0, 51, 44);
  return g;
}

// Vertices are valid states; edges were checked every 0.05 m, so finer
// samples may clip a lethal cell's corner but never reach an occupied cell.
void ExpectCollisionFree(const Costmap& map, const Path2& path) {
  ASSERT_GE(path.size(), 2u);
  for (size_t i = 1; i < path.size(); ++i) {
    EXPECT_LE(Distance(path[i - 1], path[i]), map.resolution_m() + 1e-9);
    EXPECT_FALSE(map.LethalAt(path[i].x, path[i].y)) << "pose " << i;
    for (double f : {0.0, 0.25, 0.5, 0.75}) {
      const double x = path[i - 1].x + f * (path[i].x - path[i - 1].x);
      const double y = path[i - 1].y + f * (path[i].y - path[i - 1].y);
      EXPECT_FALSE(map.grid().OccupiedAt(x, y)) << "segment " << i;
    }
  }
}

class OmplPlannerTest : public ::testing::TestWithParam<Algorithm> {};

TEST_P(OmplPlannerTest, FindsAPathAroundAWall) {
  const Costmap map = MakeCostmap(WallWithDoor(), 0.3, 0.2);
  auto planner = Make(OmplConfig(GetParam()));
  const Pose2 start{2.0, 1.0, 0}, goal{8.0, 1.0, 0};
  const GlobalPlanResult r = planner->Plan(map, start, goal);
  ASSERT_EQ(r.status, GlobalPlanStatus::kOk) << r.detail;
  EXPECT_EQ(r.path.front().x, start.x);
  EXPECT_EQ(r.path.front().y, start.y);
  EXPECT_NEAR(r.path.back().x, goal.x, 1e-9);
  EXPECT_NEAR(r.path.back().y, goal.y, 1e-9);
  ExpectCollisionFree(map, r.path);
  double max_y = 0;
  for (const Pose2& p : r.path) max_y = std::max(max_y, p.y);
  EXPECT_GT(max_y, 4.5);  // through the door
  EXPECT_NEAR(r.cost, PathLength(r.path), 1e-9);
  // Straight-line distance via the door is at least 2 * hypot(3, 3.5).
  EXPECT_GT(r.cost, 9.2);
}

TEST_P(OmplPlannerTest, EnclosedGoalIsNoPathWithThePrecheck) {
  OccupancyGrid g = Empty(60, 60, 0.1);
  Ring(&g, 30, 30, 45, 45);
  const Costmap map = MakeCostmap(g, 0.2, 0.2);
  auto planner = Make(OmplConfig(GetParam()));
  const GlobalPlanResult r =
      planner->Plan(map, Pose2{1.0, 1.0, 0}, Pose2{3.8, 3.8, 0});
  EXPECT_EQ(r.status, GlobalPlanStatus::kNoPath) << r.detail;
  EXPECT_TRUE(r.path.empty());
}

TEST_P(OmplPlannerTest, EnclosedGoalTimesOutWithoutThePrecheck) {
  OccupancyGrid g = Empty(60, 60, 0.1);
  Ring(&g, 30, 30, 45, 45);
  const Costmap map = MakeCostmap(g, 0.2, 0.2);
  planning::GlobalPlannerConfig config = OmplConfig(GetParam());
  config.mutable_ompl()->set_reachability_precheck(false);
  config.mutable_ompl()->set_time_limit_s(0.05);
  const GlobalPlanResult r =
      Make(config)->Plan(map, Pose2{1.0, 1.0, 0}, Pose2{3.8, 3.8, 0});
  EXPECT_EQ(r.status, GlobalPlanStatus::kTimeout) << r.detail;
  EXPECT_TRUE(r.path.empty());
}

TEST_P(OmplPlannerTest, StartInTheLethalBandEscapes) {
  const Costmap map = MakeCostmap(WallWithDoor(), 0.4, 0.2);
  const Pose2 start{2.0, 0.15 + 0.1, 0};  // 0.15 m from the bottom wall
  ASSERT_TRUE(map.LethalAt(start.x, start.y));
  const GlobalPlanResult r =
      Make(OmplConfig(GetParam()))->Plan(map, start, Pose2{3.0, 3.0, 0});
  ASSERT_EQ(r.status, GlobalPlanStatus::kOk) << r.detail;
  for (const Pose2& p : r.path) {
    EXPECT_FALSE(map.grid().OccupiedAt(p.x, p.y));
  }
  EXPECT_FALSE(map.LethalAt(r.path.back().x, r.path.back().y));
}

INSTANTIATE_TEST_SUITE_P(Algorithms, OmplPlannerTest,
                         ::testing::Values(planning::OmplConfig::RRT_CONNECT,
                                           planning::OmplConfig::RRT_STAR,
                                           planning::OmplConfig::PRM),
                         [](const ::testing::TestParamInfo<Algorithm>& info) {
                           return planning::OmplConfig::Algorithm_Name(
                               info.param);
                         });

TEST(OmplPlannerDeterminismTest, RrtConnectIsReproducibleForASeed) {
  const Costmap map = MakeCostmap(WallWithDoor(), 0.3, 0.2);
  planning::GlobalPlannerConfig config =
      OmplConfig(planning::OmplConfig::RRT_CONNECT);
  config.mutable_ompl()->set_simplify(false);
  auto a = Make(config);
  auto b = Make(config);
  const Pose2 s{2.0, 1.0, 0}, t{8.0, 1.0, 0};
  const GlobalPlanResult ra = a->Plan(map, s, t);
  a->Plan(map, t, s);  // history does not matter
  const GlobalPlanResult ra2 = a->Plan(map, s, t);
  const GlobalPlanResult rb = b->Plan(map, s, t);
  ASSERT_TRUE(ra.ok() && ra2.ok() && rb.ok());
  ASSERT_EQ(ra.path.size(), rb.path.size());
  ASSERT_EQ(ra.path.size(), ra2.path.size());
  for (size_t i = 0; i < ra.path.size(); ++i) {
    EXPECT_EQ(ra.path[i].x, rb.path[i].x);
    EXPECT_EQ(ra.path[i].y, ra2.path[i].y);
  }
  config.set_seed(6);
  const GlobalPlanResult rc = Make(config)->Plan(map, s, t);
  ASSERT_TRUE(rc.ok());
  EXPECT_NE(PathLength(rc.path), PathLength(ra.path));
}

TEST(OmplPlannerConfigTest, RejectsBadValues) {
  planning::GlobalPlannerConfig config =
      OmplConfig(planning::OmplConfig::ALGORITHM_UNSPECIFIED);
  EXPECT_FALSE(GlobalPlanner::Create(config).ok());
  config = OmplConfig(planning::OmplConfig::PRM);
  config.mutable_ompl()->set_time_limit_s(0);
  auto bad = GlobalPlanner::Create(config);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("ompl.time_limit_s"),
            std::string::npos);
  config = OmplConfig(planning::OmplConfig::PRM);
  config.mutable_ompl()->set_validity_resolution_m(-1);
  EXPECT_FALSE(GlobalPlanner::Create(config).ok());
  config = OmplConfig(planning::OmplConfig::RRT_STAR);
  auto ok = GlobalPlanner::Create(config);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ((*ok)->name(), "ompl_rrt_star");
}

}  // namespace
}  // namespace aio
