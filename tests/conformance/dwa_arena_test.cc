// DWA driven by the A* scheduler on the arena evaluation maps, closed-loop
// without a simulator (static map only): from each scenario's
// robot_position to its robot_goal without touching a wall.
#include <string>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "formats/arena_scenario.h"
#include "formats/ros_map.h"
#include "planning/local/local_planner_registry.h"
#include "tests/conformance/local_planner_conformance.h"

namespace aio {
namespace {

class DwaArenaTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DwaArenaTest, ReachesTheScenarioGoal) {
  const std::string map = GetParam();
  auto grid = LoadRosMap(
      ResolveInputPath("data/arena_eval/maps/" + map + "/map.yaml"));
  ASSERT_TRUE(grid.ok()) << grid.status();
  auto sg = LoadArenaScenario(
      ResolveInputPath("data/arena_eval/scenarios/" + map + "_obs05.json"), "");
  ASSERT_TRUE(sg.ok()) << sg.status();
  ConformanceScenario s;
  s.known = s.truth = *grid;
  s.start = Pose2{sg->robot_position.x(), sg->robot_position.y(), 0.0};
  s.goal = Pose2{sg->robot_goal.x(), sg->robot_goal.y(), 0.0};
  planning::GlobalPlannerConfig global;
  global.mutable_astar();
  s.global_planner = global;
  s.duration_s = 300.0;
  proto::LocalPlannerConfig config;
  config.mutable_dwa();
  auto planner = CreateLocalPlanner(config, RobotModel());
  ASSERT_TRUE(planner.ok()) << planner.status();
  const ConformanceTrace t =
      RunConformanceScenario(**planner, s, ConformanceOptions());
  EXPECT_TRUE(t.error.empty()) << t.error;
  EXPECT_FALSE(t.collided) << "at " << t.collision_pose.x << ", "
                           << t.collision_pose.y;
  EXPECT_TRUE(t.reached_goal)
      << "ended at " << t.poses.back().x << ", " << t.poses.back().y;
  EXPECT_GT(t.global_plans, 1);
  RecordProperty("travel_time_s", std::to_string(t.reached_time_s));
  std::printf("%s: reached %d in %.1f s, %d global plans\n", map.c_str(),
              t.reached_goal, t.reached_time_s, t.global_plans);
}

INSTANTIATE_TEST_SUITE_P(Maps, DwaArenaTest,
                         ::testing::Values("eval_indoor", "eval_outdoor"));

}  // namespace
}  // namespace aio
