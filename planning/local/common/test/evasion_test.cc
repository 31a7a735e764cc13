#include "planning/local/common/evasion.h"

#include <algorithm>
#include <cmath>

#include "gtest/gtest.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace {

using test_support::MakeEmptyGrid;
using test_support::MakeScene;
using test_support::PlannerScene;

// A robot at (5, 5) heading +x in an open 10 x 10 m room.
PlannerScene OpenRoom() {
  auto scene = MakeScene(MakeEmptyGrid(100, 100, 0.1, true), {5.0, 5.0, 0.0},
                         {9.0, 5.0, 0.0});
  EXPECT_TRUE(scene.ok());
  return *std::move(scene);
}

LocalObstacleSet Build(const PlannerScene& scene) {
  LocalObstacleSet set;
  set.Build(scene.Input(), LocalObstacleSet::Options());
  return set;
}

TEST(EvasionTest, NoThreatMeansNoEvasion) {
  PlannerScene scene = OpenRoom();
  // Walking away from the robot.
  scene.obstacles = {{{7.0, 5.0}, {1.0, 0.0}, 0.3}};
  scene.Rescan();
  EXPECT_FALSE(EvasiveCommand(scene.pose, scene.velocity, RobotModel(),
                              Build(scene), planning::EvasionConfig())
                   .has_value());
}

TEST(EvasionTest, DisabledMeansNoEvasion) {
  PlannerScene scene = OpenRoom();
  scene.obstacles = {{{7.0, 5.0}, {-1.0, 0.0}, 0.3}};
  scene.Rescan();
  planning::EvasionConfig config;
  config.set_enabled(false);
  EXPECT_FALSE(EvasiveCommand(scene.pose, scene.velocity, RobotModel(),
                              Build(scene), config)
                   .has_value());
}

TEST(EvasionTest, HeadOnPedestrianIsAvoidedBetterThanStanding) {
  PlannerScene scene = OpenRoom();
  // Straight at the robot at 1 m/s from 2 m ahead, slightly off-centre.
  scene.obstacles = {{{7.0, 5.1}, {-1.0, 0.0}, 0.3}};
  scene.Rescan();
  const RobotModel robot;
  const auto evasion = EvasiveCommand(scene.pose, scene.velocity, robot,
                                      Build(scene), planning::EvasionConfig());
  ASSERT_TRUE(evasion.has_value());
  EXPECT_LT(evasion->standing_clearance_m, 0.0);  // standing still is hit
  EXPECT_GT(evasion->clearance_m, evasion->standing_clearance_m + 0.1);
  // The command is within the limits and actually moves the robot.
  EXPECT_LE(evasion->command.v, robot.v_max_mps + 1e-9);
  EXPECT_GE(evasion->command.v, robot.v_min_mps - 1e-9);
  EXPECT_LE(std::abs(evasion->command.w), robot.w_max_radps + 1e-9);
  EXPECT_GT(std::abs(evasion->command.v) + std::abs(evasion->command.w), 0.1);
}

TEST(EvasionTest, PedestrianFromBehindIsOutrunOrDodged) {
  PlannerScene scene = OpenRoom();
  scene.obstacles = {{{3.6, 5.0}, {0.8, 0.0}, 0.3}};
  scene.Rescan();
  const auto evasion = EvasiveCommand(scene.pose, scene.velocity, RobotModel(),
                                      Build(scene), planning::EvasionConfig());
  ASSERT_TRUE(evasion.has_value());
  EXPECT_GT(evasion->clearance_m, evasion->standing_clearance_m + 0.05);
}

// Min footprint clearance from the scene's discs.
double DiscClearance(const PlannerScene& scene, const RobotModel& robot) {
  double c = 1e9;
  for (const DynamicObstacle& o : scene.obstacles) {
    c = std::min(c, (o.position - scene.pose.position()).norm() - o.radius -
                        robot.radius_m);
  }
  return c;
}

// A pedestrian crossing from the left at 1 m/s meets a robot that holds
// 0.3 m/s straight ahead about 2 s from now.
PlannerScene CrossingFromTheLeft() {
  PlannerScene scene = OpenRoom();
  scene.velocity = Twist{0.3, 0.0};
  scene.obstacles = {{{5.7, 7.0}, {0.0, -1.0}, 0.3}};
  scene.Rescan();
  return scene;
}

TEST(GuardTest, SafePlanIsKept) {
  PlannerScene scene = OpenRoom();
  scene.velocity = Twist{0.3, 0.0};
  scene.obstacles = {{{5.0, 7.0}, {1.0, 0.0}, 0.3}};  // parallel, 2 m aside
  scene.Rescan();
  EXPECT_FALSE(GuardCommand(scene.pose, scene.velocity, RobotModel(),
                            Build(scene), planning::EvasionConfig(),
                            Twist{0.3, 0.0})
                   .has_value());
}

// A standing pedestrian is the planner's business (it plans around it;
// holding its current command would not): no override.
TEST(GuardTest, StandingPedestrianDoesNotTrigger) {
  PlannerScene scene = OpenRoom();
  scene.velocity = Twist{0.3, 0.0};
  scene.obstacles = {{{6.0, 5.0}, {0.01, 0.0}, 0.3}};
  scene.Rescan();
  EXPECT_FALSE(GuardCommand(scene.pose, scene.velocity, RobotModel(),
                            Build(scene), planning::EvasionConfig(),
                            Twist{0.3, 0.0})
                   .has_value());
  planning::EvasionConfig every;
  every.set_guard_min_obstacle_speed_mps(0.0);
  EXPECT_TRUE(GuardCommand(scene.pose, scene.velocity, RobotModel(),
                           Build(scene), every, Twist{0.3, 0.0})
                  .has_value());
}

TEST(GuardTest, PlanIntoACrossingPedestrianIsReplaced) {
  const PlannerScene scene = CrossingFromTheLeft();
  const RobotModel robot;
  const auto guarded = GuardCommand(scene.pose, scene.velocity, robot,
                                    Build(scene), planning::EvasionConfig(),
                                    Twist{0.3, 0.0});
  ASSERT_TRUE(guarded.has_value());
  EXPECT_GT(guarded->clearance_m, 0.0);
  EXPECT_GT(std::abs(guarded->command.v - 0.3) + std::abs(guarded->command.w),
            0.05);

  planning::EvasionConfig off;
  off.set_guard_plan(false);
  EXPECT_FALSE(GuardCommand(scene.pose, scene.velocity, robot, Build(scene),
                            off, Twist{0.3, 0.0})
                   .has_value());
}

// Closed loop: a "planner" that always drives straight at 0.3 m/s is hit
// by the crossing pedestrian; guarded, it is not.
TEST(GuardTest, GuardedStraightDriverIsNotHit) {
  const RobotModel robot;
  for (const bool guard : {false, true}) {
    PlannerScene scene = CrossingFromTheLeft();
    planning::EvasionConfig config;
    config.set_guard_plan(guard);
    double worst = DiscClearance(scene, robot);
    for (int k = 0; k < 50; ++k) {
      const Twist planned{0.3, 0.0};
      const auto guarded = GuardCommand(scene.pose, scene.velocity, robot,
                                        Build(scene), config, planned);
      scene.Step(guarded ? guarded->command : planned, 0.1);
      worst = std::min(worst, DiscClearance(scene, robot));
    }
    if (guard) {
      EXPECT_GT(worst, 0.0);
    } else {
      EXPECT_LT(worst, 0.0);
    }
  }
}

TEST(EvasionTest, BadConfigIsNamed) {
  planning::EvasionConfig config;
  EXPECT_TRUE(CheckEvasionConfig("teb", config).ok());
  config.set_horizon_s(0.0);
  EXPECT_NE(CheckEvasionConfig("teb", config).message().find("evasion.horizon_s"),
            std::string::npos);
  config.set_horizon_s(2.0);
  config.set_angular_samples(0);
  EXPECT_NE(CheckEvasionConfig("teb", config).message().find("angular_samples"),
            std::string::npos);
  config.set_angular_samples(11);
  config.set_heading_samples(-1);
  EXPECT_NE(CheckEvasionConfig("teb", config).message().find("heading_samples = -1"),
            std::string::npos);
  config.set_heading_samples(16);
  config.mutable_social_prediction()->set_relaxation_s(0.0);
  EXPECT_NE(CheckEvasionConfig("mpc", config)
                .message()
                .find("mpc.evasion.social_prediction.relaxation_s = 0"),
            std::string::npos);
}

}  // namespace
}  // namespace aio
