#include "planning/local/mpc/mpc_planner.h"

#include <cmath>
#include <memory>

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace {

using planning::MpcConfig;
using test_support::AddBox;
using test_support::MakeEmptyGrid;
using test_support::MakeScene;
using test_support::PlannerScene;

proto::LocalPlannerConfig Config(MpcConfig::Objective objective) {
  proto::LocalPlannerConfig config;
  config.mutable_mpc()->set_objective(objective);
  return config;
}

std::unique_ptr<LocalPlanner> MakeMpc(const proto::LocalPlannerConfig& config) {
  auto planner = CreateLocalPlanner(config, RobotModel());
  EXPECT_TRUE(planner.ok()) << planner.status();
  return std::move(planner).value();
}

PlannerScene Scene(const OccupancyGrid& grid, const Pose2& pose,
                   const Pose2& goal) {
  auto scene = MakeScene(grid, pose, goal);
  EXPECT_TRUE(scene.ok()) << scene.status();
  return std::move(scene).value();
}

TEST(MpcPlannerTest, RejectsBadConfigNamingTheField) {
  proto::LocalPlannerConfig config = Config(MpcConfig::MINIMUM_TIME);
  config.mutable_mpc()->set_step_dt_s(0.0);
  auto planner = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.status().message().find("mpc.step_dt_s"),
            std::string::npos);
  config = Config(MpcConfig::MINIMUM_TIME);
  config.mutable_mpc()->set_weight_obstacle(-1.0);
  EXPECT_FALSE(CreateLocalPlanner(config, RobotModel()).ok());
  config = Config(MpcConfig::MINIMUM_TIME);
  config.mutable_mpc()->mutable_evasion()->mutable_social_prediction()->set_wall_sigma_m(-1.0);
  planner = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.status().message().find("mpc.evasion.social_prediction.wall_sigma_m = -1"),
            std::string::npos);
}

TEST(MpcPlannerTest, RegisteredAsMpc) {
  EXPECT_EQ(MakeMpc(Config(MpcConfig::MINIMUM_TIME))->name(), "mpc");
}

class MpcObjectiveTest : public ::testing::TestWithParam<MpcConfig::Objective> {
 protected:
  std::unique_ptr<LocalPlanner> Planner() {
    return MakeMpc(Config(GetParam()));
  }
};

TEST_P(MpcObjectiveTest, DrivesTowardsSubgoalInOpenSpace) {
  PlannerScene scene =
      Scene(MakeEmptyGrid(60, 60, 0.1, true), {1.0, 3.0, 0.0}, {5.0, 3.0, 0.0});
  auto result = Planner()->Plan(scene.Input());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_NE(result->termination, PlanTermination::kInfeasible);
  EXPECT_GT(result->command.v, 0.0);
  EXPECT_NEAR(result->command.w, 0.0, 0.05);
  ASSERT_EQ(result->trajectory.size(), 21u);
  // 6 s at up to 0.3 m/s along the line.
  EXPECT_GT(result->trajectory.back().x, 2.5);
  EXPECT_LE(result->trajectory.back().x, 1.0 + 1.8 + 1e-9);
  for (const Pose2& p : result->trajectory) EXPECT_NEAR(p.y, 3.0, 0.05);
}

TEST_P(MpcObjectiveTest, SolutionRespectsLimitsOnEveryStep) {
  // A turn and an obstacle make the optimiser push against the limits.
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, true);
  AddBox(2.5, 2.6, 2.9, 3.4, &grid);
  PlannerScene scene = Scene(grid, {1.0, 3.0, 2.5}, {5.0, 3.0, 0.0});
  auto planner = Planner();
  for (int call = 0; call < 30; ++call) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    const std::vector<Pose2>& t = result->trajectory;
    for (size_t i = 0; i + 1 < t.size(); ++i) {
      // The chord of an arc is at most its length v dt.
      EXPECT_LE(Distance(t[i], t[i + 1]), 0.3 * 0.3 + 1e-9) << call << " " << i;
      EXPECT_LE(std::abs(WrapAngle(t[i + 1].theta - t[i].theta)),
                2.7 * 0.3 + 1e-9);
    }
    EXPECT_LE(result->command.v, 0.3 + 1e-12);
    EXPECT_GE(result->command.v, -0.15 - 1e-12);
    EXPECT_LE(std::abs(result->command.w), 2.7 + 1e-12);
    EXPECT_LE(std::abs(result->command.v - scene.velocity.v),
              2.5 * 0.1 + 1e-12);
    EXPECT_LE(std::abs(result->command.w - scene.velocity.w),
              3.2 * 0.1 + 1e-12);
    scene.Step(result->command, 0.1);
  }
}

TEST_P(MpcObjectiveTest, StopsBeforeAWall) {
  OccupancyGrid grid = MakeEmptyGrid(80, 60, 0.1, true);
  AddBox(3.5, 0.0, 3.8, 6.0, &grid);  // wall across the map
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {6.0, 3.0, 0.0});
  scene.velocity = {0.3, 0.0};  // already driving at it
  auto planner = Planner();
  double min_clearance = 1e9;
  for (int step = 0; step < 200; ++step) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    scene.Step(result->command, 0.1);
    min_clearance = std::min(min_clearance, 3.5 - scene.pose.x - 0.3);
  }
  EXPECT_GT(min_clearance, 0.0);                // never touched the wall
  EXPECT_LT(std::abs(scene.velocity.v), 0.05);  // and came to rest
  EXPECT_GT(scene.pose.x, 2.0);                 // close to it, not scared off
}

TEST_P(MpcObjectiveTest, ReachesGoalAroundABlock) {
  OccupancyGrid grid = MakeEmptyGrid(80, 60, 0.1, true);
  AddBox(3.5, 2.2, 4.0, 3.6, &grid);
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {7.0, 3.0, 0.0});
  scene.path = {{1.0, 3.0, 0}, {3.0, 4.5, 0}, {4.5, 4.5, 0}, {7.0, 3.0, 0}};
  scene.UpdateSubgoal();
  auto planner = Planner();
  double min_clearance = 1e9;
  int steps = 0;
  for (; steps < 500 && Distance(scene.pose, scene.goal) > 0.2; ++steps) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    scene.Step(result->command, 0.1);
    min_clearance =
        std::min(min_clearance,
                 scene.costmap->DistanceAt(scene.pose.x, scene.pose.y) - 0.3);
  }
  EXPECT_LE(Distance(scene.pose, scene.goal), 0.2) << "after " << steps;
  EXPECT_GT(min_clearance, 0.05);
}

// A 0.9 m gap in a wall across the path: narrower than the footprint plus
// twice min_obstacle_dist_m (1.2 m). The solutions stall in front of it;
// squeezing (static clearance cut to squeeze_min_obstacle_dist_m) gets the
// robot through without touching the wall; without squeezing it stays.
struct GapRun {
  double goal_distance_m = 0.0;
  double min_clearance_m = 1e9;
};
GapRun DriveThroughNarrowGap(const proto::LocalPlannerConfig& config) {
  OccupancyGrid grid = MakeEmptyGrid(80, 60, 0.1, true);
  AddBox(3.5, 0.0, 3.8, 2.55, &grid);
  AddBox(3.5, 3.45, 3.8, 6.0, &grid);
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {6.5, 3.0, 0.0});
  auto planner = MakeMpc(config);
  GapRun run;
  for (int step = 0; step < 600 && Distance(scene.pose, scene.goal) > 0.2;
       ++step) {
    auto result = planner->Plan(scene.Input());
    EXPECT_TRUE(result.ok());
    if (!result.ok()) break;
    scene.Step(result->command, 0.1);
    run.min_clearance_m =
        std::min(run.min_clearance_m,
                 scene.costmap->DistanceAt(scene.pose.x, scene.pose.y) - 0.3);
  }
  run.goal_distance_m = Distance(scene.pose, scene.goal);
  return run;
}

TEST_P(MpcObjectiveTest, SqueezesThroughAGapNarrowerThanItsClearance) {
  const GapRun squeezed = DriveThroughNarrowGap(Config(GetParam()));
  EXPECT_LE(squeezed.goal_distance_m, 0.2);
  EXPECT_GT(squeezed.min_clearance_m, 0.0);
}

TEST(MpcPlannerTest, MinimumTimeStallsInFrontOfTheGapWithoutSqueezing) {
  // (QUADRATIC's tracking pull gets it through on its own.)
  proto::LocalPlannerConfig no_squeeze = Config(MpcConfig::MINIMUM_TIME);
  no_squeeze.mutable_mpc()->set_squeeze_min_obstacle_dist_m(
      no_squeeze.mpc().min_obstacle_dist_m());
  EXPECT_GT(DriveThroughNarrowGap(no_squeeze).goal_distance_m, 2.5);
}

// A person crossing the way, predicted by the social rollout (alone, they
// walk on at their velocity) or by their velocity: avoided either way.
void ExpectCrossingDiscAvoided(const proto::LocalPlannerConfig& config) {
  PlannerScene scene =
      Scene(MakeEmptyGrid(80, 80, 0.1, true), {1.0, 4.0, 0.0}, {7.0, 4.0, 0.0});
  DynamicObstacle disc;
  disc.position = Vec2(2.5, 2.5);
  disc.velocity = Vec2(0.0, 0.3);
  disc.radius = 0.3;
  scene.obstacles = {disc};
  scene.Rescan();
  auto planner = MakeMpc(config);
  double min_gap = 1e9;
  for (int step = 0; step < 200; ++step) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    scene.Step(result->command, 0.1);
    const DynamicObstacle& o = scene.obstacles[0];
    min_gap = std::min(
        min_gap, (o.position - scene.pose.position()).norm() - o.radius - 0.3);
  }
  EXPECT_GT(min_gap, 0.05);
  EXPECT_GT(scene.pose.x, 4.0);  // and got past it
}

TEST_P(MpcObjectiveTest, AvoidsACrossingDisc) { ExpectCrossingDiscAvoided(Config(GetParam())); }

TEST_P(MpcObjectiveTest, WithTheSocialPredictionAvoidsACrossingDisc) {
  proto::LocalPlannerConfig config = Config(GetParam());
  config.mutable_mpc()->mutable_evasion()->mutable_social_prediction();
  ExpectCrossingDiscAvoided(config);
}

TEST_P(MpcObjectiveTest, DetoursAroundObstacleSeenOnlyInTheScan) {
  // The box sits symmetrically across the path.
  auto planner = Planner();
  auto run = test_support::DriveAroundUnmappedBox(planner.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_LE(run->goal_distance_m, 0.3)
      << "after " << run->steps << " at " << run->final_pose.x << ", "
      << run->final_pose.y;
  EXPECT_GT(run->min_clearance_m, 0.0);
}

TEST_P(MpcObjectiveTest, WarmStartReducesIterations) {
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, true);
  AddBox(2.6, 2.4, 2.9, 2.8, &grid);
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.3}, {5.0, 3.0, 0.0});
  proto::LocalPlannerConfig config = Config(GetParam());
  config.mutable_mpc()->set_max_iterations(50);
  auto planner = MakeMpc(config);
  auto cold = planner->Plan(scene.Input());
  auto warm = planner->Plan(scene.Input());  // same time: no shift
  ASSERT_TRUE(cold.ok() && warm.ok());
  ASSERT_NE(cold->termination, PlanTermination::kInfeasible);
  EXPECT_LT(warm->iterations, cold->iterations);
  planner->Reset();
  auto reset = planner->Plan(scene.Input());
  ASSERT_TRUE(reset.ok());
  EXPECT_EQ(reset->iterations, cold->iterations);
}

INSTANTIATE_TEST_SUITE_P(Objectives, MpcObjectiveTest,
                         ::testing::Values(MpcConfig::MINIMUM_TIME,
                                           MpcConfig::QUADRATIC));

}  // namespace
}  // namespace aio
