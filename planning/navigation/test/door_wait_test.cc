// DoorWait (global_planner.door_wait): the robot waits beside a door, off
// their line, for a person about to come through it or to catch it up in
// it, follows a person going its way, and leaves the path alone when the
// door is free, when it is already in the door and in a corridor.

#include "planning/navigation/door_wait.h"

#include <optional>
#include <vector>

#include "gtest/gtest.h"
#include "planning/navigation/test/two_rooms.h"

namespace aio {
namespace {

// The global path: along y = 4 from x0 to x1.
Path2 Along(double x0, double x1) {
  Path2 path;
  for (double x = x0; x <= x1 + 1e-9; x += 0.1) path.push_back({x, 4.0, 0.0});
  return path;
}

class DoorWaitTest : public testing::Test {
 protected:
  void Make(double door, bool corridor = false) {
    auto costmap = Costmap::Create(TwoRooms(door, corridor), perception::PerceptionConfig());
    ASSERT_TRUE(costmap.ok()) << costmap.status();
    costmap_.emplace(*std::move(costmap));
    auto made = DoorWait::Create(config_, &*costmap_);
    ASSERT_TRUE(made.ok()) << made.status();
    door_wait_.emplace(*std::move(made));
  }

  planning::DoorWaitConfig config_;
  std::optional<Costmap> costmap_;
  std::optional<DoorWait> door_wait_;
};

TEST_F(DoorWaitTest, FindsTheDoorButNotACorridor) {
  Make(0.9);
  const Pose2 robot{3.5, 4.0, 0.0};
  const auto door = door_wait_->FindDoor(robot, Along(3.5, 10.0));
  ASSERT_TRUE(door.has_value());
  EXPECT_NEAR(door->middle.x(), 6.0, 0.15);
  EXPECT_NEAR(door->ahead_m, 2.4, 0.15);
  EXPECT_NEAR(door_wait_->Passage(Vec2(6.0, 4.0)), 0.9, 0.1);
  EXPECT_GE(door_wait_->Passage(Vec2(4.0, 4.0)), config_.door_width_m());
  // Beyond the lookahead: not yet.
  EXPECT_FALSE(door_wait_->FindDoor({1.0, 4.0, 0.0}, Along(1.0, 10.0)).has_value());
  Make(1.2, /*corridor=*/true);
  EXPECT_FALSE(door_wait_->FindDoor({2.5, 4.0, 0.0}, Along(2.5, 10.0)).has_value());
}

TEST_F(DoorWaitTest, WaitsOffTheLineOfAPersonComingThroughThenGoes) {
  Make(0.9);
  const Path2 path = Along(3.5, 10.0);
  Pose2 robot{3.5, 4.0, 0.0};
  const std::vector<DynamicObstacle> coming = {Person(8.0, 4.0, -0.7)};
  const Path2* way = door_wait_->Update(0.0, robot, path, coming);
  ASSERT_NE(way, nullptr);
  EXPECT_TRUE(door_wait_->waiting());
  EXPECT_EQ(door_wait_->num_waits(), 1);
  const Vec2 spot = door_wait_->spot();
  EXPECT_GE(std::abs(spot.y() - 4.0), config_.clear_offset_m() - 1e-9);  // off their line
  EXPECT_LT(spot.x(), 6.0 - 0.3);                                         // this side
  EXPECT_LT((spot - Vec2(6.0, 4.0)).norm(), 1.5);                         // beside the door
  EXPECT_NEAR(way->front().x, robot.x, 1e-9);
  EXPECT_NEAR(way->back().x, spot.x(), 1e-9);
  // The robot is at the spot; the person comes through the door: still waiting.
  robot = {spot.x(), spot.y(), 0.0};
  EXPECT_NE(door_wait_->Update(5.0, robot, Along(spot.x(), 10.0), {Person(5.0, 4.0, -0.7)}),
            nullptr);
  // Past the robot, but close enough to the door to turn back: waiting.
  EXPECT_NE(door_wait_->Update(8.0, robot, Along(spot.x(), 10.0), {Person(3.0, 4.0, -0.7)}),
            nullptr);
  // Past it and turn_back_distance_m off: it goes.
  EXPECT_EQ(door_wait_->Update(9.0, robot, Along(spot.x(), 10.0), {Person(1.5, 4.0, -0.7)}),
            nullptr);
  EXPECT_FALSE(door_wait_->waiting());
  EXPECT_EQ(door_wait_->num_waits(), 1);
}

TEST_F(DoorWaitTest, LetsAPersonGoingItsWayOvertakeThenFollows) {
  Make(1.0);
  const Pose2 robot{3.5, 4.0, 0.0};
  const Path2 path = Along(3.5, 10.0);
  // Behind the robot, walking to the door: they would catch it up in it.
  ASSERT_NE(door_wait_->Update(0.0, robot, path, {Person(1.5, 4.0, 0.7)}), nullptr);
  const Vec2 spot = door_wait_->spot();
  const Pose2 at_spot{spot.x(), spot.y(), 0.0};
  // Not yet level with the robot: still waiting.
  EXPECT_NE(door_wait_->Update(3.0, at_spot, path,
                               {Person(spot.x() + config_.follow_gap_m() - 0.2, 4.0, 0.7)}),
            nullptr);
  // Ahead of it by the follow gap: it follows.
  EXPECT_EQ(door_wait_->Update(4.0, at_spot, path,
                               {Person(spot.x() + config_.follow_gap_m() + 0.1, 4.0, 0.7)}),
            nullptr);
  EXPECT_FALSE(door_wait_->waiting());
  // On its way through, it does not stop again in front of that door, even
  // for someone coming back.
  EXPECT_EQ(door_wait_->Update(5.0, at_spot, path, {Person(8.5, 4.0, -0.7)}), nullptr);
  EXPECT_EQ(door_wait_->num_waits(), 1);
}

TEST_F(DoorWaitTest, OnceThroughLeavesTheLineOfThoseWhoUseTheDoor) {
  Make(0.9);
  const Path2 path = Along(5.6, 10.0);
  // In front of the door (committed), then through it, on the line of a
  // person coming back to the door.
  const std::vector<DynamicObstacle> coming = {Person(9.0, 4.0, -0.7)};
  EXPECT_EQ(door_wait_->Update(0.0, {5.6, 4.0, 0.0}, path, coming), nullptr);
  const Path2* way = door_wait_->Update(2.0, {6.4, 4.0, 0.0}, Along(6.4, 10.0), coming);
  ASSERT_NE(way, nullptr);
  EXPECT_TRUE(door_wait_->clearing());
  EXPECT_EQ(door_wait_->num_clears(), 1);
  const Vec2 spot = way->back().position();
  EXPECT_GE(std::abs(spot.y() - 4.0), config_.clear_offset_m() - 1e-9);
  EXPECT_GT(spot.x(), 6.0 + 0.3);
  // Off their line: done, and the path leads again.
  EXPECT_EQ(door_wait_->Update(4.0, {spot.x(), spot.y(), 0.0}, Along(spot.x(), 10.0), coming),
            nullptr);
  EXPECT_FALSE(door_wait_->clearing());
}

TEST_F(DoorWaitTest, LeavesThePathAloneWhenTheDoorIsFree) {
  Make(0.9);
  const Pose2 robot{3.5, 4.0, 0.0};
  const Path2 path = Along(3.5, 10.0);
  EXPECT_EQ(door_wait_->Update(0.0, robot, path, {}), nullptr);
  // Through the door ahead of the robot, walking away.
  EXPECT_EQ(door_wait_->Update(0.1, robot, path, {Person(7.0, 4.0, 0.7)}), nullptr);
  // Walking along the far room's wall, not through the door.
  EXPECT_EQ(door_wait_->Update(0.2, robot, path, {Person(9.5, 1.0, 0.0, 0.6)}), nullptr);
  // Coming, but too far off to reach the door within horizon_s.
  EXPECT_EQ(door_wait_->Update(0.3, robot, path, {Person(11.5, 4.0, -0.3)}), nullptr);
  // Standing in the door: blocked.
  EXPECT_NE(door_wait_->Update(0.4, robot, path, {Person(6.2, 4.0, 0.0)}), nullptr);
  EXPECT_EQ(door_wait_->num_waits(), 1);
}

TEST_F(DoorWaitTest, GoesOnOnceInTheDoor) {
  Make(0.9);
  // 0.3 m from the door, within commit_m: someone coming does not stop it.
  const Pose2 robot{5.6, 4.0, 0.0};
  EXPECT_EQ(door_wait_->Update(0.0, robot, Along(5.6, 10.0), {Person(8.0, 4.0, -0.7)}),
            nullptr);
  EXPECT_EQ(door_wait_->num_waits(), 0);
}

TEST(DoorWaitConfigTest, BadFieldNamed) {
  planning::DoorWaitConfig c;
  c.set_lane_width_m(-1.0);
  const absl::Status s = CheckDoorWaitConfig(c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("global_planner.door_wait.lane_width_m"), std::string::npos);
}

}  // namespace
}  // namespace aio
