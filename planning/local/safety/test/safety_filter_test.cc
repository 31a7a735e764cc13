#include "planning/local/safety/safety_filter.h"

#include <algorithm>
#include <memory>

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_scene.h"
#include "proto/local_planner_config.pb.h"

namespace aio {
namespace {

using test_support::AddBox;
using test_support::MakeEmptyGrid;
using test_support::MakeScene;
using test_support::PlannerScene;

double MinRange(const Scan& scan) {
  return *std::min_element(scan.ranges.begin(), scan.ranges.end());
}

// A 10 x 6 m room (0.05 m cells) with a box across the straight path from
// (1.5, 3) to (8.5, 3), the box's near face at x = 4.
PlannerScene BoxRoom() {
  OccupancyGrid grid = MakeEmptyGrid(200, 120, 0.05, true);
  AddBox(4.0, 2.0, 4.6, 4.0, &grid);
  absl::StatusOr<PlannerScene> scene =
      MakeScene(grid, Pose2{1.5, 3.0, 0.0}, Pose2{8.5, 3.0, 0.0});
  EXPECT_TRUE(scene.ok()) << scene.status();
  return *std::move(scene);
}

std::unique_ptr<LocalPlanner> StraightLine(bool safety, bool dodge = false,
                                           bool cross_behind = false) {
  proto::LocalPlannerConfig config;
  config.mutable_straight_line();
  if (safety) config.mutable_safety();
  if (dodge) config.mutable_safety()->mutable_dodge();
  if (cross_behind) config.mutable_safety()->mutable_cross_behind();
  absl::StatusOr<std::unique_ptr<LocalPlanner>> planner =
      CreateLocalPlanner(config, RobotModel{});
  EXPECT_TRUE(planner.ok()) << planner.status();
  return *std::move(planner);
}

// Drives `planner` for 30 s of 0.1 s steps; returns the smallest range seen.
double DriveAtBox(LocalPlanner* planner, int* filtered_calls = nullptr) {
  PlannerScene scene = BoxRoom();
  double closest = MinRange(scene.scan);
  for (int step = 0; step < 300; ++step) {
    absl::StatusOr<LocalPlanResult> result = planner->Plan(scene.Input());
    EXPECT_TRUE(result.ok()) << result.status();
    if (filtered_calls != nullptr) {
      *filtered_calls += result->termination == PlanTermination::kFiltered;
    }
    scene.Step(result->command, 0.1);
    closest = std::min(closest, MinRange(scene.scan));
  }
  return closest;
}

TEST(SafetyFilterTest, ClearCommandPassesUnchanged) {
  PlannerScene scene = BoxRoom();  // box 2.5 m ahead: 1 s at 0.3 m/s is clear
  const SafetyDecision d = FilterCommand(planning::SafetyFilterConfig(), RobotModel{},
                                         scene.pose, scene.scan, {}, Twist{0.3, 0.1});
  EXPECT_FALSE(d.intervened);
  EXPECT_DOUBLE_EQ(d.command.v, 0.3);
  EXPECT_DOUBLE_EQ(d.command.w, 0.1);
  EXPECT_GT(d.clearance_m, 2.0);
}

TEST(SafetyFilterTest, SlowsDownBeforeAWall) {
  PlannerScene scene = BoxRoom();
  scene.pose = Pose2{3.5, 3.0, 0.0};  // 0.5 m from the box
  scene.Rescan();
  const planning::SafetyFilterConfig config;
  const SafetyDecision d =
      FilterCommand(config, RobotModel{}, scene.pose, scene.scan, {}, Twist{0.3, 0.0});
  EXPECT_TRUE(d.intervened);
  EXPECT_LT(d.command.v, 0.3);
  EXPECT_GE(d.command.v, 0.0);
  EXPECT_GE(d.clearance_m, config.min_clearance_m() - 1e-3);
}

TEST(SafetyFilterTest, BacksAwayFromAPedestrianWalkingIntoTheRobot) {
  PlannerScene scene = BoxRoom();
  scene.pose = Pose2{2.0, 3.0, 0.0};
  // Head-on at 0.5 m/s, 0.9 m from the robot's centre to its surface.
  std::vector<DynamicObstacle> people(1);
  people[0].position = Vec2(3.2, 3.0);
  people[0].velocity = Vec2(-0.5, 0.0);
  people[0].radius = 0.3;
  scene.obstacles = people;
  scene.Rescan();
  const SafetyDecision stay = FilterCommand(planning::SafetyFilterConfig(), RobotModel{},
                                            scene.pose, scene.scan, people, Twist{0.0, 0.0});
  EXPECT_TRUE(stay.intervened);
  EXPECT_LT(stay.command.v, 0.0);  // backs up: the least bad of what it tried

  planning::SafetyFilterConfig blind;
  blind.set_predict_obstacles(false);  // the person as a static return
  const SafetyDecision static_view =
      FilterCommand(blind, RobotModel{}, scene.pose, scene.scan, people, Twist{0.0, 0.0});
  EXPECT_FALSE(static_view.intervened);
}

TEST(SafetyFilterTest, ClosedLoopKeepsClearWhereTheBarePlannerHitsTheBox) {
  std::unique_ptr<LocalPlanner> bare = StraightLine(false);
  std::unique_ptr<LocalPlanner> filtered = StraightLine(true);
  EXPECT_LT(DriveAtBox(bare.get()), 0.2);  // drives into the box
  // Never closer than the static margin (0.37), less a cell of scan error.
  int filtered_calls = 0;
  EXPECT_GE(DriveAtBox(filtered.get(), &filtered_calls), 0.36);
  auto* f = dynamic_cast<SafetyFilteredPlanner*>(filtered.get());
  ASSERT_NE(f, nullptr);
  EXPECT_GT(f->interventions(), 0);
  EXPECT_EQ(f->interventions(), filtered_calls);  // each reported as kFiltered
  EXPECT_EQ(filtered->name(), "straight_line");  // the label is the planner's

  // A clone carries on from the same state.
  std::unique_ptr<LocalPlanner> copy = filtered->Clone();
  EXPECT_EQ(dynamic_cast<SafetyFilteredPlanner*>(copy.get())->interventions(),
            f->interventions());
}

// A person at 1 m/s walks the robot's line from behind, ignoring it. The
// one-second filter cannot get a 0.3 m/s robot out of the way (it is hit);
// with the dodge it turns off the line in time, lets the person pass and
// drives on to the goal.
TEST(SafetyFilterTest, DodgeStepsOutOfTheWayOfAPersonFromBehind) {
  std::unique_ptr<LocalPlanner> filtered = StraightLine(true);
  absl::StatusOr<test_support::OvertakingRun> hit =
      test_support::OvertakenByPedestrian(filtered.get());
  ASSERT_TRUE(hit.ok()) << hit.status();
  // Footprint to the person's surface: 0.055 m is the evaluation's
  // collision range (0.355 m from the centre).
  EXPECT_LT(hit->min_clearance_m, 0.055);

  std::unique_ptr<LocalPlanner> dodging = StraightLine(true, true);
  absl::StatusOr<test_support::OvertakingRun> dodged =
      test_support::OvertakenByPedestrian(dodging.get());
  ASSERT_TRUE(dodged.ok()) << dodged.status();
  EXPECT_GT(dodged->min_clearance_m, 0.055);
  EXPECT_LT(dodged->goal_distance_m, 0.3);  // and goes on to the goal
}

// Someone standing is not walking into the robot: the dodge leaves the
// command to the one-second filter (slowing down before them).
TEST(SafetyFilterTest, DodgeIgnoresAStandingPerson) {
  PlannerScene scene = BoxRoom();
  scene.pose = Pose2{2.0, 3.0, 0.0};
  std::vector<DynamicObstacle> people(1);
  people[0].position = Vec2(2.9, 3.0);  // 0.6 m to their surface
  people[0].velocity = Vec2(0.0, 0.0);
  people[0].radius = 0.3;
  scene.obstacles = people;
  scene.Rescan();
  planning::SafetyFilterConfig plain, dodge;
  dodge.mutable_dodge();
  const Twist ahead{0.3, 0.0};
  const SafetyDecision a = FilterCommand(plain, RobotModel{}, scene.pose, scene.scan, people, ahead);
  const SafetyDecision b = FilterCommand(dodge, RobotModel{}, scene.pose, scene.scan, people, ahead);
  EXPECT_TRUE(a.intervened);
  EXPECT_EQ(a.command.v, b.command.v);
  EXPECT_EQ(a.command.w, b.command.w);
}

// A person at 1 m/s crosses the robot's line where the two would meet.
// Behind the one-second filter the robot drives on until the person is
// upon it (the robot standing still is not in the person's way, so the
// dodge starts only once it is); crossing behind, it waits short of the
// crossing with the filter's full margin (0.45 m from its centre to the
// person: 0.15 m footprint to surface), lets the person pass and drives on
// to the goal.
TEST(SafetyFilterTest, CrossBehindLetsAPersonPassInFront) {
  std::unique_ptr<LocalPlanner> plain = StraightLine(true);
  absl::StatusOr<test_support::OvertakingRun> caught =
      test_support::CrossedByPedestrian(plain.get());
  ASSERT_TRUE(caught.ok()) << caught.status();
  EXPECT_LT(caught->min_clearance_m, 0.1);
  for (bool dodge : {false, true}) {
    std::unique_ptr<LocalPlanner> waiting = StraightLine(true, dodge, true);
    absl::StatusOr<test_support::OvertakingRun> run =
        test_support::CrossedByPedestrian(waiting.get());
    ASSERT_TRUE(run.ok()) << run.status();
    EXPECT_GT(run->min_clearance_m, 0.14) << "dodge " << dodge;
    EXPECT_LT(run->goal_distance_m, 0.3) << "dodge " << dodge;
    EXPECT_GT(dynamic_cast<SafetyFilteredPlanner*>(waiting.get())->interventions(), 0);
  }
}

// Waiting has a limit: someone standing in the way is left to the
// one-second check, and after max_wait_s of waiting the robot goes on.
TEST(SafetyFilterTest, CrossBehindWaitsOnlyForMovingPeopleAndNotForever) {
  PlannerScene scene = BoxRoom();
  scene.pose = Pose2{1.5, 3.0, 0.0};
  scene.Rescan();
  planning::SafetyFilterConfig config;
  config.mutable_cross_behind();
  std::vector<DynamicObstacle> people(1);
  people[0].position = Vec2(2.5, 1.5);  // crossing 1 m ahead at 1 m/s
  people[0].velocity = Vec2(0.0, 1.0);
  people[0].radius = 0.3;
  const Twist ahead{0.3, 0.0};
  const SafetyDecision crossing =
      FilterCommand(config, RobotModel{}, scene.pose, scene.scan, people, ahead);
  EXPECT_TRUE(crossing.waited);
  EXPECT_TRUE(crossing.intervened);
  EXPECT_LT(crossing.command.v, 0.3);

  people[0].velocity = Vec2(0.0, 0.0);  // standing 1.5 m off the line
  const SafetyDecision standing =
      FilterCommand(config, RobotModel{}, scene.pose, scene.scan, people, ahead);
  EXPECT_FALSE(standing.waited);
  EXPECT_FALSE(standing.intervened);

  // Closed loop with the person crossing forever (re-placed each call): the
  // robot waits max_wait_s, then goes on without waiting for as long.
  proto::LocalPlannerConfig pc;
  pc.mutable_straight_line();
  pc.mutable_safety()->mutable_cross_behind()->set_max_wait_s(2.0);
  absl::StatusOr<std::unique_ptr<LocalPlanner>> planner = CreateLocalPlanner(pc, RobotModel{});
  ASSERT_TRUE(planner.ok()) << planner.status();
  int waited = 0, first_go = -1;
  for (int step = 0; step < 40; ++step) {
    scene.obstacles = {{{scene.pose.x + 1.0, 1.5}, {0.0, 1.0}, 0.3}};
    scene.time_s = 0.1 * step;
    absl::StatusOr<LocalPlanResult> result = (*planner)->Plan(scene.Input());
    ASSERT_TRUE(result.ok()) << result.status();
    if (result->command.v < 0.2) {
      ++waited;
    } else if (first_go < 0) {
      first_go = step;
    }
    scene.pose.x += 0.1 * result->command.v;
    scene.Rescan();
  }
  EXPECT_GE(first_go, 19);  // 2 s of waiting at 10 Hz
  EXPECT_LE(first_go, 22);
  EXPECT_EQ(waited, first_go);  // then it went on, for the rest
}

// A person at 1 m/s walks head-on at a robot driving 0.45 m from a wall
// (centre to face), their line `person_offset_m` off the robot's on the
// open side, ignoring it; 10 s of 0.1 s steps.
struct WallRun {
  double min_wall_m = 1e9;    // robot centre to the wall's face
  double min_person_m = 1e9;  // robot centre to the person's surface
};
WallRun DodgeBesideAWall(bool keep_wall_margin, double person_offset_m) {
  proto::LocalPlannerConfig pc;
  pc.mutable_straight_line();
  pc.mutable_safety()->mutable_dodge();
  pc.mutable_safety()->set_keep_wall_margin(keep_wall_margin);
  absl::StatusOr<std::unique_ptr<LocalPlanner>> planner = CreateLocalPlanner(pc, RobotModel{});
  EXPECT_TRUE(planner.ok()) << planner.status();
  // 16 x 6 m at 0.05 m cells; the border wall's face at y = 0.05.
  const double wall_y = 0.05, robot_y = wall_y + 0.45;
  absl::StatusOr<PlannerScene> made = MakeScene(MakeEmptyGrid(320, 120, 0.05, true),
                                                Pose2{3.0, robot_y, 0.0}, Pose2{14.0, robot_y, 0.0});
  EXPECT_TRUE(made.ok()) << made.status();
  PlannerScene scene = *std::move(made);
  scene.obstacles = {{{9.0, robot_y + person_offset_m}, {-1.0, 0.0}, 0.3}};
  scene.Rescan();
  WallRun run;
  for (int step = 0; step < 100; ++step) {
    absl::StatusOr<LocalPlanResult> result = (*planner)->Plan(scene.Input());
    EXPECT_TRUE(result.ok()) << result.status();
    scene.Step(result->command, 0.1);
    const DynamicObstacle& o = scene.obstacles[0];
    run.min_wall_m = std::min(run.min_wall_m, scene.pose.y - wall_y);
    run.min_person_m =
        std::min(run.min_person_m, (o.position - scene.pose.position()).norm() - o.radius);
  }
  return run;
}

// The evaluation's collision: a return within 0.355 m of the robot's centre.
constexpr double kCollisionRangeM = 0.355;

// On the one pedestrian-scale threshold the dodge, with the person 0.4 m
// off the line, turns into the wall: its fallback accepts a wall at 0.28 m,
// and the person's own returns lower the wall margin to their distance.
// Judged apart (keep_wall_margin), the robot keeps min_static_clearance_m
// (0.37) to the wall, less a step of slack; where there is room (0.6 m
// off) both ways keep clear of wall and person alike.
TEST(SafetyFilterTest, KeepWallMarginKeepsTheWallWhileDodging) {
  const WallRun one = DodgeBesideAWall(false, 0.4);
  EXPECT_LT(one.min_wall_m, kCollisionRangeM - 0.05);
  const WallRun apart = DodgeBesideAWall(true, 0.4);
  EXPECT_GT(apart.min_wall_m, 0.365);
  for (bool keep : {false, true}) {
    const WallRun roomy = DodgeBesideAWall(keep, 0.6);
    EXPECT_GT(roomy.min_wall_m, kCollisionRangeM) << "keep_wall_margin " << keep;
    EXPECT_GT(roomy.min_person_m, kCollisionRangeM) << "keep_wall_margin " << keep;
  }
}

TEST(SafetyFilterTest, BadConfigNamesTheField) {
  proto::LocalPlannerConfig config;
  config.mutable_straight_line();
  config.mutable_safety()->set_horizon_s(-1.0);
  absl::StatusOr<std::unique_ptr<LocalPlanner>> planner =
      CreateLocalPlanner(config, RobotModel{});
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.status().message().find("safety.horizon_s = -1"), std::string::npos)
      << planner.status();
  config.mutable_safety()->set_horizon_s(1.0);
  config.mutable_safety()->add_speed_scales(1.5);
  EXPECT_NE(CreateLocalPlanner(config, RobotModel{}).status().message().find("speed_scales"),
            std::string::npos);
  config.mutable_safety()->clear_speed_scales();
  config.mutable_safety()->mutable_dodge()->set_headings(2);
  EXPECT_NE(CreateLocalPlanner(config, RobotModel{}).status().message().find(
                "safety.dodge.headings = 2"),
            std::string::npos);
  config.mutable_safety()->clear_dodge();
  config.mutable_safety()->mutable_cross_behind()->set_max_wait_s(0.0);
  EXPECT_NE(CreateLocalPlanner(config, RobotModel{}).status().message().find(
                "safety.cross_behind.max_wait_s = 0"),
            std::string::npos);
}

}  // namespace
}  // namespace aio
