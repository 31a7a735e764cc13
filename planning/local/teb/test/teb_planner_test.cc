#include "planning/local/teb/teb_planner.h"

#include <cmath>
#include <memory>

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace {

using test_support::AddBox;
using test_support::MakeEmptyGrid;
using test_support::MakeScene;
using test_support::PlannerScene;

proto::LocalPlannerConfig TebConfig() {
  proto::LocalPlannerConfig config;
  config.mutable_teb();
  return config;
}

std::unique_ptr<LocalPlanner> MakeTeb(
    const proto::LocalPlannerConfig& config = TebConfig()) {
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

// Smallest clearance between the footprint at any trajectory pose and the
// static map (costmap distance field, obstacle edges).
double MinStaticClearance(const PlannerScene& scene,
                          const std::vector<Pose2>& trajectory) {
  double best = 1e9;
  for (const Pose2& p : trajectory) {
    best = std::min(best, scene.costmap->DistanceAt(p.x, p.y) - 0.3);
  }
  return best;
}

TEST(TebPlannerTest, RejectsBadConfigNamingTheField) {
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_dt_ref_s(-1.0);
  auto planner = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(planner.ok());
  EXPECT_EQ(planner.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(planner.status().message().find("teb.dt_ref_s"), std::string::npos);
  config = TebConfig();
  config.mutable_teb()->set_weight_obstacle(-2.0);
  EXPECT_FALSE(CreateLocalPlanner(config, RobotModel()).ok());
}

TEST(TebPlannerTest, RegisteredAsTeb) {
  auto planner = MakeTeb();
  EXPECT_EQ(planner->name(), "teb");
}

TEST(TebPlannerTest, OpenSpaceDrivesStraightToSubgoal) {
  PlannerScene scene =
      Scene(MakeEmptyGrid(60, 60, 0.1, true), {1.0, 3.0, 0.0}, {4.0, 3.0, 0.0});
  auto planner = MakeTeb();
  auto result = planner->Plan(scene.Input());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_NE(result->termination, PlanTermination::kInfeasible);
  EXPECT_GT(result->command.v, 0.0);
  EXPECT_NEAR(result->command.w, 0.0, 0.05);
  ASSERT_GE(result->trajectory.size(), 10u);
  EXPECT_NEAR(result->trajectory.back().x, 4.0, 1e-9);
  EXPECT_NEAR(result->trajectory.back().y, 3.0, 1e-9);
  for (const Pose2& p : result->trajectory) EXPECT_NEAR(p.y, 3.0, 0.02);
}

TEST(TebPlannerTest, TurnsTowardsGoalBehind) {
  PlannerScene scene =
      Scene(MakeEmptyGrid(60, 60, 0.1, true), {3.0, 3.0, 0.0}, {1.0, 3.0, 0.0});
  auto planner = MakeTeb();
  auto result = planner->Plan(scene.Input());
  ASSERT_TRUE(result.ok());
  EXPECT_NE(result->termination, PlanTermination::kInfeasible);
  EXPECT_GT(std::abs(result->command.w), 0.1);
  // A heavy forward-drive weight forbids backing up towards the goal.
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_weight_kinematics_forward_drive(1000.0);
  auto forward = MakeTeb(config)->Plan(scene.Input());
  ASSERT_TRUE(forward.ok());
  EXPECT_GT(forward->command.v, -0.05);
  EXPECT_LT(result->command.v, forward->command.v);
  EXPECT_GT(std::abs(forward->command.w), 0.1);
}

TEST(TebPlannerTest, BandKeepsMinDistanceFromPointObstacle) {
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, true);
  AddBox(2.5, 3.0, 2.6, 3.1, &grid);  // one cell (2.55, 3.05), left of the line
  PlannerScene scene = Scene(grid, {1.0, 2.98, 0.0}, {4.0, 2.98, 0.0});
  scene.path.clear();  // no guidance: the obstacle alone shapes the band
  auto planner = MakeTeb();
  auto result = planner->Plan(scene.Input());
  ASSERT_TRUE(result.ok());
  ASSERT_NE(result->termination, PlanTermination::kInfeasible);
  // Footprint radius 0.3 + min_obstacle_dist 0.3 from the cell (radius
  // 0.05), soft: allow a few cm.
  const Vec2 cell(2.55, 3.05);
  double closest = 1e9;
  for (const Pose2& p : result->trajectory) {
    closest = std::min(closest, (p.position() - cell).norm() - 0.05);
  }
  EXPECT_GT(closest, 0.3 + 0.3 - 0.05);
  // It passes below (the side away from the cell) and still reaches the end.
  EXPECT_NEAR(result->trajectory.back().x, 4.0, 1e-9);
}

TEST(TebPlannerTest, BandThroughGapBetweenTwoObstacles) {
  OccupancyGrid grid = MakeEmptyGrid(80, 80, 0.1, true);
  AddBox(3.5, 0.0, 3.8, 3.0, &grid);  // lower block
  AddBox(3.5, 4.6, 3.8, 8.0, &grid);  // upper block: gap y in (3.0, 4.6)
  // Start and goal are off-centre; the straight line would graze the lower
  // block, the band must pass through the middle of the gap.
  PlannerScene scene = Scene(grid, {1.5, 2.6, 0.0}, {5.8, 2.6, 0.0});
  scene.path = {{1.5, 2.6, 0}, {3.0, 3.8, 0}, {4.3, 3.8, 0}, {5.8, 2.6, 0}};
  scene.subgoal = scene.goal;
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_max_lookahead_dist_m(6.0);
  config.mutable_teb()->set_max_band_radius_m(8.0);
  auto planner = MakeTeb(config);
  LocalPlanResult result;
  for (int i = 0; i < 3; ++i) {  // let warm starts settle the band
    auto r = planner->Plan(scene.Input());
    ASSERT_TRUE(r.ok());
    result = *r;
  }
  ASSERT_NE(result.termination, PlanTermination::kInfeasible);
  EXPECT_GT(MinStaticClearance(scene, result.trajectory), 0.15);
  bool crossed = false;
  for (size_t i = 0; i + 1 < result.trajectory.size(); ++i) {
    const Pose2& a = result.trajectory[i];
    const Pose2& b = result.trajectory[i + 1];
    if (a.x < 3.65 && b.x >= 3.65) {
      crossed = true;
      EXPECT_GT(a.y, 3.3);
      EXPECT_LT(a.y, 4.3);
    }
  }
  EXPECT_TRUE(crossed);
}

TEST(TebPlannerTest, WarmStartReducesIterations) {
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, true);
  AddBox(2.4, 2.6, 2.7, 3.1, &grid);
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {4.5, 3.0, 0.0});
  scene.path = {{1.0, 3.0, 0}, {2.2, 3.6, 0}, {2.9, 3.6, 0}, {4.5, 3.0, 0}};
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_inner_iterations(20);
  config.mutable_teb()->set_function_tolerance(1e-3);  // stop when converged
  auto planner = MakeTeb(config);
  auto cold = planner->Plan(scene.Input());
  ASSERT_TRUE(cold.ok());
  auto warm = planner->Plan(scene.Input());
  ASSERT_TRUE(warm.ok());
  ASSERT_NE(cold->termination, PlanTermination::kInfeasible);
  EXPECT_LT(warm->iterations, cold->iterations);
  planner->Reset();
  auto reset = planner->Plan(scene.Input());
  ASSERT_TRUE(reset.ok());
  EXPECT_EQ(reset->iterations, cold->iterations);
}

class TebHomotopyTest : public ::testing::TestWithParam<bool> {};

TEST_P(TebHomotopyTest, ClosedLoopReachesGoalAroundBlock) {
  OccupancyGrid grid = MakeEmptyGrid(80, 60, 0.1, true);
  AddBox(3.5, 2.2, 4.0, 3.6, &grid);
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {7.0, 3.0, 0.0});
  // Global path around the block (as a costmap planner would give).
  scene.path = {{1.0, 3.0, 0}, {3.0, 4.5, 0}, {4.5, 4.5, 0}, {7.0, 3.0, 0}};
  scene.UpdateSubgoal();
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_enable_homotopy_class_planning(GetParam());
  auto planner = MakeTeb(config);
  double min_clearance = 1e9;
  int steps = 0;
  for (; steps < 400 && Distance(scene.pose, scene.goal) > 0.15; ++steps) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    EXPECT_LE(result->command.v, 0.3 + 1e-9);
    EXPECT_GE(result->command.v, -0.15 - 1e-9);
    EXPECT_LE(std::abs(result->command.w), 2.7 + 1e-9);
    scene.Step(result->command, 0.1);
    min_clearance =
        std::min(min_clearance,
                 scene.costmap->DistanceAt(scene.pose.x, scene.pose.y) - 0.3);
  }
  EXPECT_LE(Distance(scene.pose, scene.goal), 0.15) << "after " << steps;
  EXPECT_GT(min_clearance, 0.05);
}

INSTANTIATE_TEST_SUITE_P(HomotopyOffOn, TebHomotopyTest, ::testing::Bool());

TEST(TebPlannerTest, HomotopyOptimisesAlternativesNearObstacles) {
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, true);
  AddBox(2.4, 2.2, 2.8, 2.6, &grid);  // right of the line, not on it
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {4.5, 3.0, 0.0});
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_explore_detours_when_blocked(false);
  auto single = MakeTeb(config)->Plan(scene.Input());
  config.mutable_teb()->set_enable_homotopy_class_planning(true);
  auto explored = MakeTeb(config)->Plan(scene.Input());
  ASSERT_TRUE(single.ok() && explored.ok());
  ASSERT_NE(explored->termination, PlanTermination::kInfeasible);
  // Up to max_number_classes bands were optimised instead of one.
  EXPECT_GT(explored->iterations, single->iterations);
  // The kept band is at least as clear of the box as the single one.
  auto clearance = [&](const std::vector<Pose2>& t) {
    double best = 1e9;
    for (const Pose2& p : t) {
      const double dx = std::max({2.35 - p.x, 0.0, p.x - 2.85});
      const double dy = std::max({2.15 - p.y, 0.0, p.y - 2.65});
      best = std::min(best, std::hypot(dx, dy) - 0.3);
    }
    return best;
  };
  EXPECT_GE(clearance(explored->trajectory),
            clearance(single->trajectory) - 0.05);
}

TEST(TebPlannerTest, ClosedLoopReachesGoalBehindTheRobot) {
  PlannerScene scene = Scene(MakeEmptyGrid(100, 100, 0.1, true),
                             {2.0, 2.0, -2.4}, {7.5, 7.0, 0.0});
  auto planner = MakeTeb();
  int steps = 0;
  for (; steps < 600 && Distance(scene.pose, scene.goal) > 0.3; ++steps) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    scene.Step(result->command, 0.1);
  }
  EXPECT_LE(Distance(scene.pose, scene.goal), 0.3) << "after " << steps;
}

// Distance driven backwards / total, closed loop until the goal (or 600
// steps), starting with the goal straight behind the robot.
double ReversedShareGoalBehind(double reversing_band_fraction) {
  PlannerScene scene = Scene(MakeEmptyGrid(120, 60, 0.1, true),
                             {9.0, 3.0, 0.0}, {2.0, 3.0, 0.0});
  proto::LocalPlannerConfig config = TebConfig();
  config.mutable_teb()->set_reversing_band_fraction(reversing_band_fraction);
  auto planner = MakeTeb(config);
  double forward = 0.0, backward = 0.0;
  for (int steps = 0; steps < 600 && Distance(scene.pose, scene.goal) > 0.3;
       ++steps) {
    auto result = planner->Plan(scene.Input());
    EXPECT_TRUE(result.ok());
    scene.Step(result->command, 0.1);
    (result->command.v >= 0 ? forward : backward) +=
        std::abs(result->command.v) * 0.1;
  }
  EXPECT_LE(Distance(scene.pose, scene.goal), 0.3);
  return backward / std::max(forward + backward, 1e-9);
}

TEST(TebPlannerTest, TurnsAroundInsteadOfReversingAllTheWay) {
  // Backwards is allowed (0.15 m/s) but turning and driving forwards
  // (0.3 m/s) is faster over 7 m.
  EXPECT_LT(ReversedShareGoalBehind(0.3), 0.2);
}

TEST(TebPlannerTest, DetoursAroundObstacleSeenOnlyInTheScan) {
  auto planner = MakeTeb();
  auto run = test_support::DriveAroundUnmappedBox(planner.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_LE(run->goal_distance_m, 0.3) << "after " << run->steps;
  EXPECT_GT(run->min_clearance_m, 0.0);
}

TEST(TebPlannerTest, StopsSafelyWhenGoalIsWalledOff) {
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, true);
  AddBox(2.6, 0.0, 2.9, 6.0, &grid);  // a wall across the whole map
  PlannerScene scene = Scene(grid, {1.0, 3.0, 0.0}, {4.5, 3.0, 0.0});
  auto planner = MakeTeb();
  bool infeasible = false;
  double min_clearance = 1e9;
  for (int step = 0; step < 150; ++step) {
    auto result = planner->Plan(scene.Input());
    ASSERT_TRUE(result.ok());
    if (result->termination == PlanTermination::kInfeasible) {
      infeasible = true;
      EXPECT_LE(std::abs(result->command.v), std::abs(scene.velocity.v) + 1e-9);
    }
    scene.Step(result->command, 0.1);
    min_clearance =
        std::min(min_clearance,
                 scene.costmap->DistanceAt(scene.pose.x, scene.pose.y) - 0.3);
  }
  EXPECT_TRUE(infeasible);
  EXPECT_GT(min_clearance, 0.0);
  EXPECT_LT(scene.pose.x, 2.6 - 0.3);
}

}  // namespace
}  // namespace aio
