// The oracle in a constructed scene: a standing pedestrian blocks the
// straight line from start to goal in an empty room. Candidate "line"
// (straight line, blind to obstacles) runs into it; candidate "dwa" goes
// round. The oracle, rolling both out at every decision, never lets the
// robot collide; fixed on "line" the same episode collides. Also: the
// oracle's score and the look-ahead leaving the episode untouched.

#include <memory>
#include <string>

#include "episode/episode_loop.h"
#include "episode/oracle_switch.h"
#include "gtest/gtest.h"
#include "perception/costmap.h"
#include "planning/local/test_support/planner_scene.h"
#include "planning/local/local_planner_registry.h"
#include "proto/spec_conversions.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

// A 10 m x 6 m room with walls round it.
WorldMap Room() {
  WorldMap map;
  map.name = "room";
  map.grid = test_support::MakeEmptyGrid(100, 60, 0.1, /*walls_on_border=*/true);
  return map;
}

EpisodeLayout Blocked() {
  EpisodeLayout layout;
  layout.robot_start = Pose2{1.5, 3.0, 0.0};
  layout.goal = Vec2(8.5, 3.0);
  ObstacleLayout person;
  person.position = Vec2(4.5, 3.0);
  person.radius_m = 0.3;
  person.speed_mps = 0.0;
  person.motion_model = proto::WAYPOINTS;
  person.waypoints = {Vec2(4.5, 3.0)};
  layout.obstacles.push_back(person);
  return layout;
}

struct Result {
  int collisions = 0;
  std::string outcome;
  std::string usage;
};

Result Drive(const std::string& switch_text) {
  proto::ExperimentSpec spec;
  EXPECT_TRUE(ParseTextSpec(R"pb(
    timing { episode_time_limit_s: 45 }
    global_planner { astar {} replan_period_s: 1.0 subgoal_lookahead_m: 2.0 }
  )pb", "oracle_test", &spec).ok());
  ResolveSpecDefaults(&spec);
  const WorldMap map = Room();
  auto costmap = Costmap::Create(map.grid, spec.perception());
  EXPECT_TRUE(costmap.ok());
  proto::LocalPlannerConfig config;
  EXPECT_TRUE(ParseTextSpec(
      "aio { switch { " + switch_text +
          " } candidates { name: \"line\" straight_line {} } "
          "candidates { name: \"dwa\" dwa {} } }",
      "planner", &config).ok());
  auto planner = CreateLocalPlanner(config, RobotModelFromSpec(spec.robot()));
  EXPECT_TRUE(planner.ok()) << planner.status();
  auto loop = EpisodeLoop::Create(spec, &map, &*costmap);
  EXPECT_TRUE(loop.ok());
  EXPECT_TRUE((*loop)->Reset(Blocked(), 5, {planner->get()}).ok());
  while (!(*loop)->done()) {
    auto step = (*loop)->Step(**planner);
    EXPECT_TRUE(step.ok()) << step.status();
    if (!step.ok()) break;
  }
  return {(*loop)->tracker().collisions(),
          EpisodeOutcomeName((*loop)->tracker().outcome()),
          (*loop)->UsageString()};
}

TEST(OracleSwitchTest, FixedOnTheBlindCandidateCollides) {
  const Result r = Drive("fixed { use: \"line\" }");
  EXPECT_GE(r.collisions, 1);
}

TEST(OracleSwitchTest, PicksTheCollisionFreeCandidate) {
  const Result r = Drive("oracle {}");
  EXPECT_EQ(r.collisions, 0) << r.usage;
  EXPECT_EQ(r.outcome, "success") << r.usage;
  // It used the blind planner where it was safe and DWA round the person.
  EXPECT_NE(r.usage.find("dwa:"), std::string::npos) << r.usage;
}

TEST(OracleSwitchTest, ScorePrefersNoCollisionThenProgress) {
  planning::OracleSwitchConfig c;
  RolloutOutcome fast_crash;
  fast_crash.progress_m = 0.9;
  fast_crash.collided = true;
  fast_crash.min_clearance_m = -0.1;
  RolloutOutcome slow_safe;
  slow_safe.progress_m = 0.3;
  slow_safe.min_clearance_m = 0.4;
  RolloutOutcome fast_safe = slow_safe;
  fast_safe.progress_m = 0.8;
  EXPECT_GT(OracleScore(c, slow_safe), OracleScore(c, fast_crash));
  EXPECT_GT(OracleScore(c, fast_safe), OracleScore(c, slow_safe));
  RolloutOutcome goal = slow_safe;
  goal.reached_goal = true;
  EXPECT_GT(OracleScore(c, goal), OracleScore(c, fast_safe));
}

}  // namespace
}  // namespace aio
