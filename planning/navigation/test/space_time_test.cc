// SpaceTime (global_planner.space_time): the earliest way keeps clear of
// the walls and of every person where they are predicted at each step,
// waits for a person coming through a door rather than meeting them in it,
// and leads the local planner only with people near.

#include "planning/navigation/space_time.h"

#include <optional>
#include <vector>

#include "gtest/gtest.h"
#include "planning/navigation/test/two_rooms.h"

namespace aio {
namespace {

class SpaceTimeTest : public testing::Test {
 protected:
  void Make(double door) {
    auto costmap = Costmap::Create(TwoRooms(door), perception::PerceptionConfig());
    ASSERT_TRUE(costmap.ok()) << costmap.status();
    costmap_.emplace(*std::move(costmap));
    auto made = SpaceTime::Create(config_, &*costmap_);
    ASSERT_TRUE(made.ok()) << made.status();
    space_time_.emplace(*std::move(made));
  }
  double StepS() const { return config_.cell_m() / config_.speed_mps(); }
  // Every step of `way` clear of every person where they are predicted then.
  void ExpectClear(const std::vector<Vec2>& way, const std::vector<DynamicObstacle>& people) {
    for (size_t k = 0; k < way.size(); ++k) {
      const double t = k * StepS();
      EXPECT_GE(costmap_->DistanceAt(way[k].x(), way[k].y()),
                config_.wall_clearance_m() - 0.03)
          << "step " << k;
      for (const DynamicObstacle& p : people) {
        if (k == 0) continue;
        const Vec2 at = p.position + std::min(t, config_.prediction_s()) * p.velocity;
        EXPECT_GE((way[k] - at).norm(), p.radius + config_.person_clearance_m() - 1e-9)
            << "step " << k;
      }
    }
  }

  planning::SpaceTimeConfig config_;
  std::optional<Costmap> costmap_;
  std::optional<SpaceTime> space_time_;
};

TEST_F(SpaceTimeTest, AloneTheWayIsStraightAndAtSpeed) {
  Make(0.0);
  const std::vector<Vec2> way = space_time_->Search(Vec2(2.0, 4.0), Vec2(8.0, 4.0), {});
  ASSERT_GE(way.size(), 2u);
  EXPECT_LE((way.back() - Vec2(8.0, 4.0)).norm(), config_.target_radius_m() + 0.1);
  // 5.7-6 m at speed_mps: one cell per step.
  const double arrival = (way.size() - 1) * StepS();
  EXPECT_NEAR(arrival, (6.0 - config_.target_radius_m()) / config_.speed_mps(), 1.0);
  for (size_t k = 1; k < way.size(); ++k) {
    EXPECT_LE((way[k] - way[k - 1]).norm(), config_.cell_m() * std::sqrt(2.0) + 1e-9);
    EXPECT_NEAR(way[k].y(), 4.0, 0.2);
  }
}

TEST_F(SpaceTimeTest, KeepsClearOfAPersonCrossingTheWay) {
  Make(0.0);
  const std::vector<DynamicObstacle> people = {Person(5.0, 1.0, 0.0, 0.5)};
  const std::vector<Vec2> way = space_time_->Search(Vec2(2.0, 4.0), Vec2(8.0, 4.0), people);
  ASSERT_GE(way.size(), 2u);
  ExpectClear(way, people);
}

TEST_F(SpaceTimeTest, WaitsForAPersonComingThroughTheDoor) {
  Make(0.9);
  const std::vector<Vec2> alone = space_time_->Search(Vec2(4.5, 3.0), Vec2(8.0, 4.0), {});
  // Someone walking through the door towards the robot, then on past it.
  const std::vector<DynamicObstacle> people = {Person(8.0, 4.0, -0.6)};
  const std::vector<Vec2> way = space_time_->Search(Vec2(4.5, 3.0), Vec2(8.0, 4.0), people);
  ASSERT_GE(alone.size(), 2u);
  ASSERT_GE(way.size(), 2u);
  ExpectClear(way, people);
  EXPECT_GT(way.size(), alone.size() + 5);  // later: it let them through first
  // While they are in the door (x 5.5-6.5), the robot is not.
  for (size_t k = 0; k < way.size(); ++k) {
    const double person_x = 8.0 - 0.6 * std::min(k * StepS(), config_.prediction_s());
    if (std::abs(person_x - 6.0) < 0.5) {
      EXPECT_GT(std::abs(way[k].x() - 6.0), 0.5) << k;
    }
  }
}

TEST_F(SpaceTimeTest, LeadsOnlyWithPeopleNear) {
  Make(0.0);
  Path2 path;
  for (double x = 2.0; x <= 10.0 + 1e-9; x += 0.1) path.push_back({x, 4.0, 0.0});
  const Pose2 robot{2.0, 4.0, 0.0};
  EXPECT_EQ(space_time_->Update(0.0, robot, path, {}), nullptr);
  EXPECT_EQ(space_time_->Update(0.0, robot, path, {Person(9.0, 7.0, 0.0)}), nullptr);  // far
  const Path2* way = space_time_->Update(0.0, robot, path, {Person(4.0, 2.5, 0.0, 0.4)});
  ASSERT_NE(way, nullptr);
  EXPECT_TRUE(space_time_->leading());
  EXPECT_EQ(space_time_->num_led(), 1);
  EXPECT_NEAR(way->front().x, robot.x, 1e-9);
  // At most lead_s of way at speed_mps (plus the diagonal's share).
  EXPECT_LE((way->back().position() - robot.position()).norm(),
            config_.lead_s() * config_.speed_mps() * std::sqrt(2.0) + 0.1);
  // Near the goal it leaves the local planner alone.
  EXPECT_EQ(space_time_->Update(0.0, {9.5, 4.0, 0.0}, path, {Person(9.0, 3.0, 0.0)}), nullptr);
}

TEST_F(SpaceTimeTest, RemembersTurnsUntilReset) {
  Make(0.0);
  const Path2 path = {{1.0, 4.0, 0.0}, {9.0, 4.0, 0.0}};
  space_time_->Update(0.0, {1.0, 4.0, 0.0}, path, {Person(8.9, 4.0, 0.5)});
  space_time_->Update(0.1, {1.0, 4.0, 0.0}, path, {Person(9.0, 4.0, -0.5)});
  ASSERT_EQ(space_time_->prediction().turns(0).size(), 1u);
  space_time_->Reset();
  EXPECT_TRUE(space_time_->prediction().turns(0).empty());
}

TEST(SpaceTimeConfigTest, BadFieldNamed) {
  planning::SpaceTimeConfig c;
  c.set_speed_mps(0.0);
  const absl::Status s = CheckSpaceTimeConfig(c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("global_planner.space_time.speed_mps"), std::string::npos);
}

}  // namespace
}  // namespace aio
