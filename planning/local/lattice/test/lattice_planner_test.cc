// LatticePlanner (planners { lattice {} }): reaches its goal, keeps clear
// of people who walk across or up behind it by timing its way round where
// they will be, passes a door twice its width, comes closer to someone
// standing in its way when held up (nudge_after_s), follows a path that
// ends short of the goal (a refuge to give way in), out of budget keeps to
// states that stay clear (fallback_survive_s), plans round the people's
// true future when told it (foresee_people), keeps off the line people
// walked (traffic_weight), predicts people from a social-force rollout
// (social_prediction), and is deterministic.

#include "planning/local/lattice/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "gtest/gtest.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/test_support/planner_scene.h"
#include "planning/switch/world_lookahead.h"

namespace aio {
namespace {

using test_support::PlannerScene;

std::unique_ptr<LocalPlanner> MakeLattice(
    const planning::LatticeConfig& lattice = planning::LatticeConfig()) {
  proto::LocalPlannerConfig config;
  *config.mutable_lattice() = lattice;
  auto planner = CreateLocalPlanner(config, RobotModel());
  EXPECT_TRUE(planner.ok()) << planner.status();
  return planner.ok() ? *std::move(planner) : nullptr;
}

struct Drive {
  double goal_distance_m = 0.0;
  double min_wall_m = 1e9;    // robot centre to the map's walls
  double min_person_m = 1e9;  // gap between the robot's and the first obstacle's discs
  double turned_rad = 0.0;    // heading changes, summed
  double driven_m = 0.0;
  int steps = 0;
};

// Closed loop at 10 Hz until within 0.3 m of the goal or max_steps.
Drive DriveToGoal(LocalPlanner* planner, PlannerScene* scene, int max_steps) {
  Drive d;
  for (; d.steps < max_steps; ++d.steps) {
    if (Distance(scene->pose, scene->goal) < 0.3) break;
    absl::StatusOr<LocalPlanResult> r = planner->Plan(scene->Input());
    EXPECT_TRUE(r.ok()) << r.status();
    if (!r.ok()) break;
    const Pose2 last = scene->pose;
    scene->Step(r->command, 0.1);
    d.min_wall_m = std::min(d.min_wall_m, scene->costmap->DistanceAt(scene->pose.x, scene->pose.y));
    d.turned_rad += std::abs(WrapAngle(scene->pose.theta - last.theta));
    d.driven_m += Distance(scene->pose, last);
    if (!scene->obstacles.empty()) {
      const DynamicObstacle& p = scene->obstacles[0];
      d.min_person_m = std::min(d.min_person_m, (scene->pose.position() - p.position).norm() -
                                                    p.radius - RobotModel().radius_m);
    }
  }
  d.goal_distance_m = Distance(scene->pose, scene->goal);
  return d;
}

TEST(LatticePlannerTest, DrivesToItsGoalAtFullSpeed) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(100, 60, 0.1, true);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {1.0, 3.0, 0.0}, {9.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok()) << scene.status();
  std::unique_ptr<LocalPlanner> lattice = MakeLattice();
  const Drive d = DriveToGoal(lattice.get(), &*scene, 400);
  EXPECT_LT(d.goal_distance_m, 0.3);
  // 7.7 m at 0.3 m/s is 26 s: the way is straight, at full speed.
  EXPECT_LT(d.steps, 280);
}

// Led elsewhere than to the goal (giving way: the navigation stack hands
// over the way to a refuge as the path, the goal unchanged), it drives to
// the path's end and stays there.
TEST(LatticePlannerTest, FollowsAPathThatEndsShortOfTheGoal) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(100, 60, 0.1, true);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {1.0, 3.0, 0.0}, {9.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok()) << scene.status();
  const Pose2 refuge{3.0, 4.5, 0.0};
  scene->path = test_support::StraightPath(scene->pose, refuge, 0.1);
  std::unique_ptr<LocalPlanner> lattice = MakeLattice();
  for (int step = 0; step < 200; ++step) {
    scene->UpdateSubgoal();
    absl::StatusOr<LocalPlanResult> r = lattice->Plan(scene->Input());
    ASSERT_TRUE(r.ok()) << r.status();
    scene->Step(r->command, 0.1);
  }
  // 2.5 m away, reached within 20 s; the goal 6.4 m on from it.
  EXPECT_LT(Distance(scene->pose, refuge), 0.4);
}

// A 0.9 m door (1.5x the robot's 0.6 m) in a wall across the way, off the
// straight line: the robot goes round to it and through, never nearer a
// wall than its radius.
TEST(LatticePlannerTest, PassesADoorOneAndAHalfTimesItsWidth) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(120, 80, 0.1, true);
  test_support::AddBox(5.9, 0.0, 6.1, 5.05, &grid);
  test_support::AddBox(5.9, 5.95, 6.1, 8.0, &grid);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {2.0, 3.0, 0.0}, {10.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok()) << scene.status();
  // The global path as a planner would give it: through the door.
  scene->path =
      test_support::StraightPath({2.0, 3.0, 0.0}, {6.0, 5.5, 0.0}, 0.1);
  const Path2 out =
      test_support::StraightPath({6.0, 5.5, 0.0}, {10.0, 3.0, 0.0}, 0.1);
  scene->path.insert(scene->path.end(), out.begin() + 1, out.end());
  scene->UpdateSubgoal();
  std::unique_ptr<LocalPlanner> lattice = MakeLattice();
  const Drive d = DriveToGoal(lattice.get(), &*scene, 600);
  EXPECT_LT(d.goal_distance_m, 0.3);
  EXPECT_GE(d.min_wall_m, RobotModel().radius_m);
}

// Someone walking across the way at 1 m/s (test_support: they meet it at
// full speed after 5 s): the robot lets them by and goes on.
TEST(LatticePlannerTest, LetsAPersonCrossingTheWayPass) {
  std::unique_ptr<LocalPlanner> lattice = MakeLattice();
  absl::StatusOr<test_support::OvertakingRun> run =
      test_support::CrossedByPedestrian(lattice.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_GT(run->min_clearance_m, 0.15);
  EXPECT_LT(run->goal_distance_m, 0.3);
}

// With a budget of 80 states every search runs out before the horizon:
// driving to the most promising state found walks the robot into the
// person crossing its way; fallback_survive_s 2 picks among the states
// that stay clear 2 s ahead, and it lets them by.
TEST(LatticePlannerTest, OutOfBudgetKeepsToStatesThatStayClear) {
  planning::LatticeConfig config;
  config.set_max_expansions(80);
  std::unique_ptr<LocalPlanner> promising = MakeLattice(config);
  absl::StatusOr<test_support::OvertakingRun> run =
      test_support::CrossedByPedestrian(promising.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_LT(run->min_clearance_m, 0.0);
  config.set_fallback_survive_s(2.0);
  std::unique_ptr<LocalPlanner> surviving = MakeLattice(config);
  run = test_support::CrossedByPedestrian(surviving.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_GT(run->min_clearance_m, 0.06);
  EXPECT_LT(run->goal_distance_m, 0.3);
}

// Someone coming up behind at 1 m/s on the robot's own line: it steps off
// the line before they reach it.
TEST(LatticePlannerTest, StepsAsideForAPersonFromBehind) {
  std::unique_ptr<LocalPlanner> lattice = MakeLattice();
  absl::StatusOr<test_support::OvertakingRun> run =
      test_support::OvertakenByPedestrian(lattice.get());
  ASSERT_TRUE(run.ok()) << run.status();
  // Beyond the episode's collision range (0.055 m from the footprint).
  EXPECT_GT(run->min_clearance_m, 0.06);
  EXPECT_LT(run->goal_distance_m, 0.3);
}

// Someone standing on the straight way: with the route round standing
// people and a cost on changing the command, the robot goes round one
// side without weaving (heading changes per metre driven bounded), clear
// of them.
TEST(LatticePlannerTest, GoesRoundSomeoneStandingWithoutWeaving) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(100, 60, 0.1, true);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {1.0, 3.0, 0.0}, {9.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok()) << scene.status();
  DynamicObstacle person;
  person.position = Vec2(5.0, 3.0);
  scene->obstacles = {person};
  planning::LatticeConfig config;
  config.set_switch_weight(0.5);
  config.set_route_around_standing(true);
  std::unique_ptr<LocalPlanner> lattice = MakeLattice(config);
  const Drive d = DriveToGoal(lattice.get(), &*scene, 500);
  EXPECT_LT(d.goal_distance_m, 0.3);
  EXPECT_GT(d.min_person_m, 0.06);
  EXPECT_LT(d.turned_rad / d.driven_m, 1.0)
      << d.turned_rad << " rad over " << d.driven_m << " m";
}

// Someone standing in the middle of a 1.6 m corridor, with no room to
// pass them: the robot keeps person_margin_m from them; held up
// (nudge_after_s), it comes closer -- to nudge_margin_m, never nearer --
// as to someone who stopped for it and would step aside.
double NearestToSomeoneStandingInACorridor(
    const planning::LatticeConfig& config) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(160, 44, 0.1, true);
  test_support::AddBox(0.0, 0.0, 16.0, 1.0, &grid);
  test_support::AddBox(0.0, 2.6, 16.0, 4.4, &grid);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {3.0, 1.8, 0.0}, {12.0, 1.8, 0.0});
  EXPECT_TRUE(scene.ok()) << scene.status();
  if (!scene.ok()) return 0.0;
  DynamicObstacle person;
  person.position = Vec2(6.0, 1.8);
  scene->obstacles = {person};
  std::unique_ptr<LocalPlanner> lattice = MakeLattice(config);
  return DriveToGoal(lattice.get(), &*scene, 200).min_person_m;
}

TEST(LatticePlannerTest, HeldUpComesCloserToSomeoneStanding) {
  planning::LatticeConfig config;
  const double kept = NearestToSomeoneStandingInACorridor(config);
  EXPECT_GE(kept, config.person_margin_m() - 0.01);
  config.set_nudge_after_s(3.0);
  const double nudged = NearestToSomeoneStandingInACorridor(config);
  EXPECT_LT(nudged, config.person_margin_m() - 0.02) << "kept " << kept;
  EXPECT_GE(nudged, config.nudge_margin_m() - 0.01);
}

// A 1.0 m door in a wall between two rooms, and someone pacing through it
// at 0.6 m/s, turning back at each room's far wall (the scene's discs
// reflect off walls) -- the stress suite's door scenes in small.
Drive ThroughAPacedDoor(LocalPlanner* planner) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(120, 80, 0.1, true);
  test_support::AddBox(5.9, 0.0, 6.1, 3.45, &grid);
  test_support::AddBox(5.9, 4.55, 6.1, 8.0, &grid);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {2.0, 2.0, 0.0}, {10.0, 6.0, 0.0});
  EXPECT_TRUE(scene.ok()) << scene.status();
  if (!scene.ok()) return Drive();
  scene->path =
      test_support::StraightPath({2.0, 2.0, 0.0}, {5.5, 4.0, 0.0}, 0.1);
  for (const Path2& leg :
       {test_support::StraightPath({5.5, 4.0, 0.0}, {6.5, 4.0, 0.0}, 0.1),
        test_support::StraightPath({6.5, 4.0, 0.0}, {10.0, 6.0, 0.0}, 0.1)}) {
    scene->path.insert(scene->path.end(), leg.begin() + 1, leg.end());
  }
  scene->UpdateSubgoal();
  DynamicObstacle person;
  person.position = Vec2(3.0, 4.0);
  person.velocity = Vec2(0.6, 0.0);
  scene->obstacles = {person};
  return DriveToGoal(planner, &*scene, 900);
}

TEST(LatticePlannerTest, TimesADoorSomeonePacesThrough) {
  std::unique_ptr<LocalPlanner> lattice = MakeLattice();
  const Drive d = ThroughAPacedDoor(lattice.get());
  EXPECT_LT(d.goal_distance_m, 0.3);
  // Beyond the episode's collision range (0.055 m from the footprint).
  EXPECT_GT(d.min_person_m, 0.06);
  // Driving straight through the door instead, the robot passes them
  // closer (measured: 0.14 m, the lattice 0.33 m).
  proto::LocalPlannerConfig straight;
  straight.mutable_straight_line();
  absl::StatusOr<std::unique_ptr<LocalPlanner>> blind =
      CreateLocalPlanner(straight, RobotModel());
  ASSERT_TRUE(blind.ok()) << blind.status();
  EXPECT_LT(ThroughAPacedDoor(blind->get()).min_person_m, d.min_person_m);
}

// An empty walled room of width x height 0.1 m cells with one person.
absl::StatusOr<PlannerScene> RoomWithAPerson(int width, int height,
                                             const Pose2& start,
                                             const Pose2& goal, const Vec2& at,
                                             const Vec2& velocity) {
  absl::StatusOr<PlannerScene> scene = test_support::MakeScene(
      test_support::MakeEmptyGrid(width, height, 0.1, true), start, goal);
  if (!scene.ok()) return scene;
  DynamicObstacle person;
  person.position = at;
  person.velocity = velocity;
  scene->obstacles = {person};
  return scene;
}

// Idle in a switch (Observe, while another planner drives), the lattice
// records the people's walks as when driving: handed the robot (TakeOver)
// it commands what one that planned all along commands.
TEST(LatticePlannerTest, WatchingWhileIdleRemembersAsDriving) {
  // Someone pacing the room's length at y = 4, across the robot's way.
  absl::StatusOr<PlannerScene> scene =
      RoomWithAPerson(120, 80, {6.0, 1.0, 1.57}, {6.0, 7.0, 0.0}, Vec2(2.0, 4.0), Vec2(0.8, 0.0));
  ASSERT_TRUE(scene.ok()) << scene.status();
  std::unique_ptr<LocalPlanner> driving = MakeLattice();
  std::unique_ptr<LocalPlanner> watching = MakeLattice();
  std::unique_ptr<LocalPlanner> fresh = MakeLattice();
  // The robot stands while the person walks to the far wall and back
  // twice (what the lattice commands meanwhile is not sent).
  for (int step = 0; step < 400; ++step) {
    ASSERT_TRUE(driving->Plan(scene->Input()).ok());
    watching->Observe(scene->Input());
    scene->Step(Twist{0.0, 0.0}, 0.1);
  }
  watching->TakeOver();
  absl::StatusOr<LocalPlanResult> a = driving->Plan(scene->Input());
  absl::StatusOr<LocalPlanResult> b = watching->Plan(scene->Input());
  absl::StatusOr<LocalPlanResult> c = fresh->Plan(scene->Input());
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  EXPECT_EQ(a->command.v, b->command.v);
  EXPECT_EQ(a->command.w, b->command.w);
  EXPECT_TRUE(test_support::SameTrajectory(a->trajectory, b->trajectory));
  // One that saw nothing before plans another way (it does not know where
  // the person turns).
  EXPECT_FALSE(test_support::SameTrajectory(a->trajectory, c->trajectory));
}

// traffic_weight: someone paced the room's length along the straight way
// for a minute and has left; the lattice that costs where people have been
// drives to the goal off their line, the one that does not drives on it.
TEST(LatticePlannerTest, TrafficCostKeepsOffTheLinePeopleWalked) {
  auto widest_off_line = [](const planning::LatticeConfig& config) {
    absl::StatusOr<PlannerScene> scene =
        RoomWithAPerson(120, 60, {1.0, 3.0, 0.0}, {11.0, 3.0, 0.0}, Vec2(5.0, 3.0),
                        Vec2(0.8, 0.0));
    EXPECT_TRUE(scene.ok()) << scene.status();
    if (!scene.ok()) return -1.0;
    std::unique_ptr<LocalPlanner> lattice = MakeLattice(config);
    for (int step = 0; step < 600; ++step) {
      lattice->Observe(scene->Input());
      scene->Step(Twist{0.0, 0.0}, 0.1);
    }
    scene->obstacles.clear();
    double widest = 0.0;
    for (int step = 0; step < 450 && Distance(scene->pose, scene->goal) >= 0.3; ++step) {
      absl::StatusOr<LocalPlanResult> r = lattice->Plan(scene->Input());
      EXPECT_TRUE(r.ok()) << r.status();
      if (!r.ok()) return -1.0;
      scene->Step(r->command, 0.1);
      widest = std::max(widest, std::abs(scene->pose.y - 3.0));
    }
    EXPECT_LT(Distance(scene->pose, scene->goal), 0.3);
    return widest;
  };
  planning::LatticeConfig config;
  EXPECT_LT(widest_off_line(config), 0.1);
  config.set_traffic_weight(5.0);
  // Off the pacing person's band (0.3 m + the robot's 0.3 + 0.15 margin).
  EXPECT_GT(widest_off_line(config), 0.6);
}

// A world that foresees one person stepping out of the way, sideways at
// 1 m/s, from where they stand now.
class SteppingAside : public WorldLookahead {
 public:
  explicit SteppingAside(Vec2 from) : from_(from) {}
  absl::StatusOr<RolloutOutcome> RollOut(LocalPlanner*, double) override {
    return absl::UnimplementedError("not here");
  }
  absl::StatusOr<ForeseenPeople> ForeseePeople(double horizon_s) override {
    ForeseenPeople f;
    f.period_s = 0.1;
    for (int k = 0; k * f.period_s <= horizon_s + 1e-9; ++k) {
      f.at.push_back({from_ + Vec2(0.0, std::min(3.0, k * f.period_s))});
    }
    return f;
  }

 private:
  Vec2 from_;
};

// Someone standing 0.8 m ahead on the straight way: predicted to stand on,
// the robot does not drive straight at them; told they are about to step
// aside (foresee_people), it drives on at full speed.
TEST(LatticePlannerTest, ForeseeingPeopleDrivesOnWhereTheyWillHaveGone) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(100, 60, 0.1, true);
  absl::StatusOr<PlannerScene> scene =
      test_support::MakeScene(grid, {1.0, 3.0, 0.0}, {9.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok()) << scene.status();
  scene->velocity = {RobotModel().v_max_mps, 0.0};
  DynamicObstacle person;
  person.position = Vec2(1.8, 3.0);
  person.radius = 0.3;
  scene->obstacles = {person};
  scene->Rescan();
  SteppingAside world(person.position);
  LocalPlanInput input = scene->Input();
  input.lookahead = &world;

  std::unique_ptr<LocalPlanner> predicting = MakeLattice();
  absl::StatusOr<LocalPlanResult> r = predicting->Plan(input);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->command.v > 0.9 * RobotModel().v_max_mps &&
               std::abs(r->command.w) < 1e-6)
      << r->command.v << " " << r->command.w;

  planning::LatticeConfig config;
  config.set_foresee_people(true);
  std::unique_ptr<LocalPlanner> foreseeing = MakeLattice(config);
  r = foreseeing->Plan(input);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_NEAR(r->command.v, RobotModel().v_max_mps, 1e-9);
  EXPECT_NEAR(r->command.w, 0.0, 1e-9);
  // Without a world to ask, it predicts as before.
  input.lookahead = nullptr;
  r = MakeLattice(config)->Plan(input);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->command.v > 0.9 * RobotModel().v_max_mps &&
               std::abs(r->command.w) < 1e-6);
}

// With the people's walks from the social-force rollout (someone alone
// walks on as they walk there), the closed loop still lets a person
// crossing the way pass and steps aside for one from behind.
TEST(LatticePlannerTest, WithTheSocialPredictionLetsPeoplePassAndStepsAside) {
  planning::LatticeConfig config;
  config.mutable_social_prediction();
  std::unique_ptr<LocalPlanner> lattice = MakeLattice(config);
  absl::StatusOr<test_support::OvertakingRun> run =
      test_support::CrossedByPedestrian(lattice.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_GT(run->min_clearance_m, 0.15);
  EXPECT_LT(run->goal_distance_m, 0.3);
  lattice = MakeLattice(config);
  run = test_support::OvertakenByPedestrian(lattice.get());
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_GT(run->min_clearance_m, 0.06);
  EXPECT_LT(run->goal_distance_m, 0.3);
}

TEST(LatticePlannerTest, SameInputSameCommandAndCopiesAgree) {
  absl::StatusOr<PlannerScene> scene =
      RoomWithAPerson(100, 60, {1.0, 3.0, 0.0}, {9.0, 3.0, 0.0}, Vec2(4.0, 1.0), Vec2(0.0, 0.6));
  ASSERT_TRUE(scene.ok()) << scene.status();
  std::unique_ptr<LocalPlanner> a = MakeLattice();
  std::unique_ptr<LocalPlanner> b = a->Clone();
  absl::StatusOr<LocalPlanResult> ra = a->Plan(scene->Input());
  absl::StatusOr<LocalPlanResult> rb = b->Plan(scene->Input());
  ASSERT_TRUE(ra.ok() && rb.ok());
  EXPECT_EQ(ra->command.v, rb->command.v);
  EXPECT_EQ(ra->command.w, rb->command.w);
  EXPECT_GT(ra->trajectory.size(), 2u);
  EXPECT_GT(ra->iterations, 0);
}

TEST(LatticePlannerTest, BadFieldIsNamed) {
  planning::LatticeConfig bad;
  bad.set_step_s(0.0);
  proto::LocalPlannerConfig config;
  *config.mutable_lattice() = bad;
  absl::StatusOr<std::unique_ptr<LocalPlanner>> planner = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.status().message().find("lattice.step_s = 0"), std::string::npos)
      << planner.status();
  planning::LatticeConfig social;
  social.mutable_social_prediction()->set_relaxation_s(0.0);
  *config.mutable_lattice() = social;
  planner = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(planner.ok());
  EXPECT_NE(planner.status().message().find("lattice.social_prediction.relaxation_s = 0"),
            std::string::npos)
      << planner.status();
}

}  // namespace
}  // namespace aio
