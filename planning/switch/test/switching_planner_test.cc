// SwitchingPlanner: idle candidates are shown every input (Observe), so a
// lattice handed the robot by the rule switch commands what a lattice that
// had planned on every input all along commands.

#include <cmath>
#include <memory>
#include <string>

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_scene.h"
#include "proto/text_spec.h"

namespace aio {
namespace {

using test_support::PlannerScene;

std::unique_ptr<LocalPlanner> Make(const std::string& text) {
  proto::LocalPlannerConfig config;
  EXPECT_TRUE(ParseTextSpec(text, "switching_planner_test", &config).ok()) << text;
  auto planner = CreateLocalPlanner(config, RobotModel());
  EXPECT_TRUE(planner.ok()) << planner.status();
  return planner.ok() ? *std::move(planner) : nullptr;
}

// Someone pacing x = 12.5 between y = 3 and 7 at 0.8 m/s: turning in the
// middle of the room, where only having watched them tells.
DynamicObstacle Pacer(double t) {
  const double u = std::fmod(t, 10.0);
  DynamicObstacle p;
  p.position = Vec2(12.5, u < 5.0 ? 3.0 + 0.8 * u : 7.0 - 0.8 * (u - 5.0));
  p.velocity = Vec2(0.0, u < 5.0 ? 0.8 : -0.8);
  return p;
}

TEST(SwitchingPlannerTest, IdleCandidatesWatchTheScene) {
  // Straight on towards the goal while it is further than 3 m, then the
  // lattice; someone paces across the way meanwhile.
  std::unique_ptr<LocalPlanner> aio = Make(R"pb(
    aio {
      switch { rule {
        rules { all_of { feature: GOAL_DISTANCE_M op: LESS_EQUAL threshold: 3.0 } use: "lattice" }
        otherwise: "straight_line"
      } }
      candidates { straight_line {} }
      candidates { lattice {} }
    })pb");
  std::unique_ptr<LocalPlanner> alone = Make("lattice {}");
  std::unique_ptr<LocalPlanner> fresh = Make("lattice {}");
  ASSERT_TRUE(aio && alone && fresh);
  OccupancyGrid grid = test_support::MakeEmptyGrid(160, 80, 0.1, true);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {1.0, 2.0, 0.0}, {15.0, 2.0, 0.0});
  ASSERT_TRUE(scene.ok()) << scene.status();
  scene->obstacles = {Pacer(scene->time_s)};
  int step = 0;
  absl::StatusOr<LocalPlanResult> result;
  for (; step < 600; ++step) {
    result = aio->Plan(scene->Input());
    ASSERT_TRUE(result.ok()) << result.status();
    if (result->driven_by == "lattice") break;
    ASSERT_TRUE(alone->Plan(scene->Input()).ok());
    scene->Step(result->command, 0.1);
    scene->obstacles = {Pacer(scene->time_s)};
  }
  ASSERT_LT(step, 600) << "the lattice never took over";
  EXPECT_GT(step, 100);  // after the person had turned back a few times
  absl::StatusOr<LocalPlanResult> watched = alone->Plan(scene->Input());
  absl::StatusOr<LocalPlanResult> blind = fresh->Plan(scene->Input());
  ASSERT_TRUE(watched.ok() && blind.ok());
  EXPECT_EQ(result->command.v, watched->command.v);
  EXPECT_EQ(result->command.w, watched->command.w);
  EXPECT_TRUE(test_support::SameTrajectory(result->trajectory, watched->trajectory));
  // Without the watching it would have planned as one that saw nothing.
  EXPECT_FALSE(test_support::SameTrajectory(result->trajectory, blind->trajectory));
}

}  // namespace
}  // namespace aio
