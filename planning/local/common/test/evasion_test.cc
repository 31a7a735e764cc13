#include "planning/local/common/evasion.h"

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
}

}  // namespace
}  // namespace aio
