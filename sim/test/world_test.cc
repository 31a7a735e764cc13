#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/map_generator.h"
#include "sim/test/sim_test_util.h"

namespace aio {
namespace {

using testing::BoxedGrid;
using testing::GridFromAscii;

class WorldTest : public testing::NoMujocoWarnings {
 protected:
  proto::ExperimentSpec spec_;
};

EpisodeLayout StartAt(double x, double y, double theta) {
  EpisodeLayout l;
  l.robot_start = Pose2{x, y, theta};
  return l;
}

// The robot at (5, 5) heading +x and one 0.3 m pedestrian walking at 1 m/s
// from `from` to `to`.
EpisodeLayout RobotAndPedestrian(const Vec2& from, const Vec2& to) {
  EpisodeLayout l = StartAt(5.0, 5.0, 0.0);
  ObstacleLayout ped;
  ped.position = from;
  ped.radius_m = 0.3;
  ped.speed_mps = 1.0;
  ped.motion_model = proto::WAYPOINTS;
  ped.waypoints = {to};
  l.obstacles.push_back(ped);
  return l;
}

// 4 m x 5 m of free space, a wall from x = 4 on.
OccupancyGrid WallFromX4() {
  const std::vector<std::string> rows(
      40, std::string(40, '.') + std::string(10, '#'));
  return GridFromAscii(rows, 0.1);
}

TEST_F(WorldTest, StraightLineDistanceMatchesCommandedSpeed) {
  const OccupancyGrid map = BoxedGrid(200, 200, 0.1);  // 20 m square
  auto world = World::Create(spec_, map, StartAt(5.0, 10.0, 0.0), 1);
  ASSERT_TRUE(world.ok()) << world.status();
  World& w = **world;
  for (int i = 0; i < 5; ++i) w.Step({0.3, 0.0});  // actuator settles
  const Pose2 p0 = w.robot_pose();
  EXPECT_NEAR(w.robot_velocity().v, 0.3, 1e-3);
  for (int i = 0; i < 100; ++i) w.Step({0.3, 0.0});
  const Pose2 p1 = w.robot_pose();
  EXPECT_NEAR(p1.x - p0.x, 0.3 * 10.0, 0.01);
  EXPECT_NEAR(p1.y, 10.0, 1e-6);
  EXPECT_NEAR(w.time_s(), 10.5, 1e-9);
  EXPECT_TRUE(w.status().ok()) << w.status();
  EXPECT_EQ(w.collision_count(), 0);
}

TEST_F(WorldTest, TurnRateAndArcMatchCommand) {
  const OccupancyGrid map = BoxedGrid(200, 200, 0.1);
  auto world = World::Create(spec_, map, StartAt(10.0, 10.0, 0.0), 1);
  ASSERT_TRUE(world.ok()) << world.status();
  World& w = **world;
  for (int i = 0; i < 10; ++i) w.Step({0.2, 0.5});
  EXPECT_NEAR(w.robot_velocity().w, 0.5, 1e-3);
  EXPECT_NEAR(w.robot_velocity().v, 0.2, 1e-3);
  const double th0 = w.robot_pose().theta;
  for (int i = 0; i < 20; ++i) w.Step({0.2, 0.5});
  EXPECT_NEAR(WrapAngle(w.robot_pose().theta - th0), 0.5 * 2.0, 0.01);
  // A circle of radius v / w = 0.4 m: the centre stays put.
  const Pose2 p = w.robot_pose();
  const Vec2 centre(p.x - 0.4 * std::sin(p.theta),
                    p.y + 0.4 * std::cos(p.theta));
  for (int i = 0; i < 40; ++i) w.Step({0.2, 0.5});
  const Pose2 q = w.robot_pose();
  const Vec2 centre2(q.x - 0.4 * std::sin(q.theta),
                     q.y + 0.4 * std::cos(q.theta));
  EXPECT_LT((centre - centre2).norm(), 0.01);
}

TEST_F(WorldTest, WallSlotsKeepTheRobotOutOfEveryWallInAMaze) {
  proto::IndoorMapSpec indoor;
  auto map = GenerateIndoorMap(indoor, 1.0, 17);
  ASSERT_TRUE(map.ok());
  const DistanceField field(*map);
  // Start in the first free cell with room for the robot.
  EpisodeLayout layout;
  for (int i = 0; i < map->width * map->height; ++i) {
    const Vec2 c = map->CellCenter(i % map->width, i / map->width);
    if (field.Clearance(c) >= 0.4) {
      layout.robot_start = Pose2{c.x(), c.y(), 0.0};
      break;
    }
  }
  auto world = World::Create(spec_, *map, layout, 1);
  ASSERT_TRUE(world.ok()) << world.status();
  World& w = **world;
  EXPECT_GT(w.num_wall_boxes(), 3 * w.num_wall_slots());
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> turn(-2.7, 2.7);
  double min_clearance = 1e9;
  for (int k = 0; k < 3000; ++k) {
    w.Step({0.3, (k / 10) % 3 == 0 ? turn(rng) : 0.0});
    min_clearance =
        std::min(min_clearance, field.Clearance(w.robot_pose().position()));
  }
  ASSERT_TRUE(w.status().ok()) << w.status();
  EXPECT_GT(w.collision_count(), 3);     // it did drive into walls...
  EXPECT_GT(min_clearance, 0.3 - 0.03);  // ...and never through them
  const Pose2 p = w.robot_pose();
  EXPECT_TRUE(p.x > 0 && p.y > 0 && p.x < map->width_m() &&
              p.y < map->height_m());
}

TEST(WallBoxesReachTest, SlotBoundCoversBruteForce) {
  proto::OutdoorMapSpec outdoor;
  auto map = GenerateOutdoorMap(outdoor, 1.0, 5);
  ASSERT_TRUE(map.ok());
  const std::vector<WallBox> boxes = MergeOccupiedCells(*map);
  const double reach = 0.8;
  const int bound = MaxBoxesWithinReach(*map, boxes, reach);
  int brute = 0;
  for (int y = 0; y < map->height; y += 3) {
    for (int x = 0; x < map->width; x += 3) {
      const Vec2 p = map->CellCenter(x, y);
      int n = 0;
      for (const WallBox& b : boxes)
        n += DistanceToBox(b, p.x(), p.y()) <= reach;
      brute = std::max(brute, n);
    }
  }
  EXPECT_GE(bound, brute);
  EXPECT_LE(bound, brute + 8);  // and not wildly loose
}

TEST_F(WorldTest, CommandsAreClampedToLimits) {
  const OccupancyGrid map = BoxedGrid(200, 200, 0.1);
  auto world = World::Create(spec_, map, StartAt(10.0, 10.0, 0.0), 1);
  ASSERT_TRUE(world.ok());
  for (int i = 0; i < 10; ++i) (*world)->Step({5.0, -10.0});
  EXPECT_NEAR((*world)->robot_velocity().v, spec_.robot().v_max_mps(), 1e-3);
  EXPECT_NEAR((*world)->robot_velocity().w, -spec_.robot().w_max_radps(), 1e-3);
  for (int i = 0; i < 10; ++i) (*world)->Step({-5.0, 0.0});
  EXPECT_NEAR((*world)->robot_velocity().v, spec_.robot().v_min_mps(), 1e-3);
}

TEST_F(WorldTest, LidarReadsAnalyticDistanceToWallAndDisc) {
  // Wall face at x = 4.0 (cells with x >= 4.0 occupied).
  const OccupancyGrid map = WallFromX4();
  EpisodeLayout layout = StartAt(2.0, 2.0, 0.0);
  ObstacleLayout disc;
  disc.position = Vec2(2.0, 3.5);
  disc.radius_m = 0.25;
  disc.speed_mps = 0.0;
  layout.obstacles.push_back(disc);
  auto world = World::Create(spec_, map, layout, 1);
  ASSERT_TRUE(world.ok()) << world.status();
  const Scan& s = (*world)->scan();
  ASSERT_EQ(s.size(), 360);
  EXPECT_NEAR(s.ranges[0], 2.0, 1e-5);  // straight at wall
  EXPECT_NEAR(s.ranges[30], 2.0 / std::cos(M_PI / 6), 1e-4);  // 30 degrees
  EXPECT_NEAR(s.ranges[90], 1.5 - 0.25, 1e-5);                // disc above
  EXPECT_FLOAT_EQ(s.ranges[180], 3.5f);  // nothing: range_max
  // Seen from a rotated robot, beam indices shift with the heading.
  ASSERT_TRUE((*world)->Reset(StartAt(2.0, 2.0, M_PI / 2), 1).ok() == false);
  layout.robot_start.theta = M_PI / 2;
  ASSERT_TRUE((*world)->Reset(layout, 1).ok());
  EXPECT_NEAR((*world)->scan().ranges[270], 2.0, 1e-5);
  EXPECT_NEAR((*world)->scan().ranges[0], 1.25, 1e-5);
}

TEST_F(WorldTest, CollisionsAreCountedOnRisingEdges) {
  const OccupancyGrid map = WallFromX4();
  auto world = World::Create(spec_, map, StartAt(3.0, 2.0, 0.0), 1);
  ASSERT_TRUE(world.ok());
  World& w = **world;
  EXPECT_FALSE(w.in_collision());
  int steps = 0;
  while (!w.in_collision() && steps < 100) {
    w.Step({0.3, 0.0});
    ++steps;
  }
  ASSERT_TRUE(w.in_collision());
  EXPECT_NEAR(w.robot_pose().x, 4.0 - 0.3, 0.05);   // stopped by the wall
  for (int i = 0; i < 10; ++i) w.Step({0.3, 0.0});  // pushing: still one
  EXPECT_TRUE(w.in_collision());
  EXPECT_LT(w.robot_pose().x, 4.0 - 0.25);
  EXPECT_EQ(w.collision_count(), 1);
  for (int i = 0; i < 10; ++i) w.Step({-0.15, 0.0});
  EXPECT_FALSE(w.in_collision());
  for (int i = 0; i < 30; ++i) w.Step({0.3, 0.0});
  EXPECT_EQ(w.collision_count(), 2);
  EXPECT_TRUE(w.status().ok()) << w.status();
}

// Driving at a wall at x = 4: with episode.collision_scan_range_m the
// collision is counted when the scan first reads within range, before any
// contact; without it only at contact.
double XAtFirstCollision(proto::ExperimentSpec spec, double scan_range_m) {
  spec.mutable_episode()->set_collision_scan_range_m(scan_range_m);
  const OccupancyGrid map = WallFromX4();
  auto world = World::Create(spec, map, StartAt(3.0, 2.0, 0.0), 1);
  EXPECT_TRUE(world.ok()) << world.status();
  World& w = **world;
  for (int i = 0; i < 100 && w.collision_count() == 0; ++i) w.Step({0.3, 0.0});
  EXPECT_EQ(w.collision_count(), 1);
  const double x = w.robot_pose().x;
  for (int i = 0; i < 20; ++i) w.Step({0.3, 0.0});  // pushing on: still one
  EXPECT_EQ(w.collision_count(), 1);
  EXPECT_EQ(w.static_collision_count(), 1);  // it reached the wall
  return x;
}

TEST_F(WorldTest, ScanRangeCountsNearMissesAsCollisions) {
  const double contact_x = XAtFirstCollision(spec_, 0.0);
  const double scan_x = XAtFirstCollision(spec_, 0.355);
  EXPECT_NEAR(contact_x, 4.0 - 0.3, 0.05);
  // Counted at the end of the first control step (0.03 m at 0.3 m/s) that
  // ends within 0.355 m of the wall, before contact.
  EXPECT_GE(scan_x, 4.0 - 0.355 - 1e-6);
  EXPECT_LE(scan_x, 4.0 - 0.355 + 0.035);
  EXPECT_LT(scan_x, contact_x - 0.01);
}

TEST_F(WorldTest, ScanRangeNearMissesCountOnRisingEdgesWithoutContact) {
  // Stop 0.33 m from the wall (inside the 0.355 m scan range, no contact),
  // back off, come back: two collisions, no wall contact.
  spec_.mutable_episode()->set_collision_scan_range_m(0.355);
  const OccupancyGrid map = WallFromX4();
  auto world = World::Create(spec_, map, StartAt(3.0, 2.0, 0.0), 1);
  ASSERT_TRUE(world.ok());
  World& w = **world;
  while (w.collision_count() == 0 && w.time_s() < 10.0) w.Step({0.3, 0.0});
  for (int i = 0; i < 10; ++i) w.Step({0.0, 0.0});
  EXPECT_TRUE(w.in_collision());
  EXPECT_LT(w.robot_pose().x, 4.0 - 0.3 - 0.005);  // no contact
  for (int i = 0; i < 20; ++i) w.Step({-0.15, 0.0});
  EXPECT_FALSE(w.in_collision());
  while (w.collision_count() == 1 && w.time_s() < 30.0) w.Step({0.3, 0.0});
  EXPECT_EQ(w.collision_count(), 2);
  EXPECT_EQ(w.static_collision_count(), 0);
}

TEST_F(WorldTest, ObstacleAccelerationIsTheVelocityChangeOverTheStep) {
  // A pedestrian walking to a waypoint 1 m away: it starts, walks and
  // stops there; every step reports (v_now - v_before) / control period.
  const OccupancyGrid map = BoxedGrid(100, 100, 0.1);
  const EpisodeLayout layout = RobotAndPedestrian(Vec2(2.0, 2.0), Vec2(3.0, 2.0));
  auto world = World::Create(spec_, map, layout, 1);
  ASSERT_TRUE(world.ok()) << world.status();
  Vec2 before = (*world)->obstacles()[0].velocity;
  EXPECT_EQ((*world)->obstacles()[0].acceleration, Vec2::Zero());
  double max_accel = 0.0;
  for (int i = 0; i < 30; ++i) {
    (*world)->Step({0.0, 0.0});
    const DynamicObstacle o = (*world)->obstacles()[0];
    EXPECT_LT((o.acceleration - (o.velocity - before) / 0.1).norm(), 1e-9);
    max_accel = std::max(max_accel, o.acceleration.norm());
    before = o.velocity;
  }
  EXPECT_GT(max_accel, 1.0);  // it did start or stop
}

TEST_F(WorldTest, PedestrianContactCountsAsCollision) {
  const OccupancyGrid map = BoxedGrid(100, 100, 0.1);
  const EpisodeLayout layout = RobotAndPedestrian(Vec2(7.0, 5.0), Vec2(2.0, 5.0));
  auto world = World::Create(spec_, map, layout, 1);
  ASSERT_TRUE(world.ok()) << world.status();
  for (int i = 0; i < 20; ++i) (*world)->Step({0.0, 0.0});
  EXPECT_GE((*world)->collision_count(), 1);
  EXPECT_TRUE((*world)->status().ok()) << (*world)->status();
}

// A pedestrian walks straight through a standing robot.
struct PassResult {
  int collisions = 0;
  double robot_displacement_m = 0.0;
};
PassResult WalkThroughRobot(proto::ExperimentSpec spec, bool push_robot) {
  spec.mutable_obstacles()->set_push_robot(push_robot);
  const OccupancyGrid map = BoxedGrid(100, 100, 0.1);
  const EpisodeLayout layout = RobotAndPedestrian(Vec2(7.0, 5.0), Vec2(2.0, 5.0));
  auto world = World::Create(spec, map, layout, 1);
  EXPECT_TRUE(world.ok()) << world.status();
  for (int i = 0; i < 40; ++i) (*world)->Step({0.0, 0.0});
  EXPECT_TRUE((*world)->status().ok()) << (*world)->status();
  return {(*world)->collision_count(),
          ((*world)->robot_pose().position() - Vec2(5.0, 5.0)).norm()};
}

TEST_F(WorldTest, WallCollisionIsCountedAsStatic) {
  const OccupancyGrid map = BoxedGrid(100, 100, 0.1);
  const EpisodeLayout layout = RobotAndPedestrian(Vec2(7.0, 5.0), Vec2(7.0, 5.0));
  auto world = World::Create(spec_, map, layout, 1);
  ASSERT_TRUE(world.ok()) << world.status();
  // Reverse away from the standing pedestrian into the west wall.
  for (int i = 0; i < 400 && (*world)->static_collision_count() == 0; ++i) {
    (*world)->Step({-0.15, 0.0});
  }
  EXPECT_EQ((*world)->static_collision_count(), 1);
  EXPECT_EQ((*world)->collision_count(), 1);
}

TEST_F(WorldTest, PassThroughPedestrianCountsOnceAndDoesNotPush) {
  const PassResult solid = WalkThroughRobot(spec_, true);
  const PassResult ghost = WalkThroughRobot(spec_, false);
  EXPECT_GT(solid.robot_displacement_m, 0.2);  // shoved along
  EXPECT_LT(ghost.robot_displacement_m, 1e-6);
  EXPECT_EQ(ghost.collisions, 1);  // one overlap, one rising edge
}

TEST_F(WorldTest, PedestrianCollisionIsNotAWallCollision) {
  spec_.mutable_obstacles()->set_push_robot(true);
  const OccupancyGrid map = BoxedGrid(100, 100, 0.1);
  const EpisodeLayout layout = RobotAndPedestrian(Vec2(6.0, 5.0), Vec2(2.0, 5.0));
  auto world = World::Create(spec_, map, layout, 1);
  ASSERT_TRUE(world.ok()) << world.status();
  for (int i = 0; i < 5; ++i) (*world)->Step({0.0, 0.0});
  EXPECT_GE((*world)->collision_count(), 1);
  EXPECT_EQ((*world)->static_collision_count(), 0);
}

TEST_F(WorldTest, ResetWithOtherObstacleCountIsRejected) {
  const OccupancyGrid map = BoxedGrid(50, 50, 0.1);
  EpisodeLayout layout = StartAt(2.5, 2.5, 0.0);
  auto world = World::Create(spec_, map, layout, 1);
  ASSERT_TRUE(world.ok());
  layout.obstacles.resize(1);
  layout.obstacles[0].position = Vec2(1.0, 1.0);
  const absl::Status s = (*world)->Reset(layout, 2);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("create a new World"), std::string::npos);
}

TEST_F(WorldTest, TimingMustDivide) {
  spec_.mutable_timing()->set_physics_dt_s(0.03);
  const absl::Status s =
      World::Create(spec_, BoxedGrid(20, 20, 0.1), StartAt(1, 1, 0), 1)
          .status();
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(s.message().find("timing.control_period_s"), std::string::npos);
}

TEST_F(WorldTest, DivergenceBecomesStatusNotCrash) {
  const OccupancyGrid map = BoxedGrid(50, 50, 0.1);
  auto world = World::Create(spec_, map, StartAt(2.5, 2.5, 0.0), 1);
  ASSERT_TRUE(world.ok());
  const int64_t before = TotalMujocoWarnings();
  (*world)->mj_data()->qvel[0] = std::nan("");
  (*world)->Step({0.1, 0.0});
  EXPECT_FALSE((*world)->status().ok());
  EXPECT_NE((*world)->status().message().find("MuJoCo"), std::string::npos)
      << (*world)->status();
  const double t = (*world)->time_s();
  (*world)->Step({0.1, 0.0});  // ignored after an error
  EXPECT_EQ((*world)->time_s(), t);
  EXPECT_GT(TotalMujocoWarnings(), before);
  AcceptWarningsSoFar();  // this one was deliberate
  ASSERT_TRUE((*world)->Reset(StartAt(2.5, 2.5, 0.0), 1).ok());
  (*world)->Step({0.1, 0.0});
  EXPECT_TRUE((*world)->status().ok());
}

TEST_F(WorldTest, MujocoErrorInsideGuardBecomesStatus) {
  MujocoGuard guard;
  if (AIO_MUJOCO_SETJMP(guard) == 0) {
    mju_error("deliberate test error");
    ADD_FAILURE() << "mju_error returned";
  }
  EXPECT_EQ(guard.status().code(), absl::StatusCode::kInternal);
  EXPECT_NE(guard.status().message().find("deliberate"), std::string::npos);
}

}  // namespace
}  // namespace aio
