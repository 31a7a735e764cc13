#include "planning/navigation/blockage_memory.h"

#include <cmath>

#include "gtest/gtest.h"
#include "planning/global/global_planner.h"
#include "planning/navigation/test/corridor_room.h"

namespace aio {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A dynamic scan from `pose` with one return: the near side of a disc of
// radius 0.3 at `person` (every other beam beyond range_max).
Scan DynamicScanOf(const Pose2& pose, const Vec2& person) {
  Scan scan;
  scan.angle_min_rad = -kPi;
  scan.angle_increment_rad = 2 * kPi / 360;
  scan.range_max_m = 3.5;
  scan.ranges.assign(360, 4.5f);
  const Vec2 d = person - pose.position();
  const double bearing = std::atan2(d.y(), d.x()) - pose.theta;
  for (int k = -3; k <= 3; ++k) {  // a few beams across the disc
    int i = static_cast<int>(std::lround((bearing + kPi) / scan.angle_increment_rad)) + k;
    i = (i % 360 + 360) % 360;
    scan.ranges[i] = static_cast<float>(d.norm() - 0.3);
  }
  return scan;
}

class BlockageMemoryTest : public testing::Test {
 protected:
  void SetUp() override {
    auto made = Costmap::Create(CorridorRoom(), perception_);
    ASSERT_TRUE(made.ok()) << made.status();
    costmap_.emplace(*std::move(made));
    planning::GlobalPlannerConfig astar;
    astar.mutable_astar();
    auto planner = GlobalPlanner::Create(astar);
    ASSERT_TRUE(planner.ok());
    planner_ = *std::move(planner);
  }

  double PlanLength(const Costmap& costmap) {
    const GlobalPlanResult r = planner_->Plan(costmap, start_, goal_);
    EXPECT_TRUE(r.ok()) << r.detail;
    return PathLength(r.path);
  }

  perception::PerceptionConfig perception_;
  std::optional<Costmap> costmap_;
  std::unique_ptr<GlobalPlanner> planner_;
  Pose2 start_{1.5, 5.0, 0.0};
  Pose2 goal_{12.5, 5.0, 0.0};
  planning::BlockageConfig config_;  // defaults: 0.3 m cells, 4 s to block
};

TEST_F(BlockageMemoryTest, APersonStandingInTheCorridorTurnsThePlanRound) {
  BlockageMemory memory(config_, &*costmap_, perception_);
  memory.Reset(goal_.position());
  const double free_length = PlanLength(memory.costmap());
  EXPECT_LT(free_length, 11.5);  // straight through the corridor
  const Pose2 robot{5.5, 5.0, 0.0};
  const Vec2 person(7.0, 5.0);
  bool changed = false;
  for (int k = 0; k <= 45 && !changed; ++k) {  // 0.1 s steps
    changed = memory.Update(0.1 * k, robot, DynamicScanOf(robot, person));
    if (k < 40) {
      EXPECT_FALSE(changed) << "blocked after " << 0.1 * k << " s";
    }
  }
  ASSERT_TRUE(changed);
  EXPECT_GT(memory.num_blocked(), 0);
  EXPECT_TRUE(memory.costmap().LethalAt(6.75, 5.0));
  EXPECT_FALSE(costmap_->LethalAt(6.75, 5.0));  // the base is untouched
  // The corridor is closed: the plan goes over the block, ~6 m longer.
  EXPECT_GT(PlanLength(memory.costmap()), free_length + 4.0);
}

TEST_F(BlockageMemoryTest, PeopleWalkingByAreNeverBlocked) {
  BlockageMemory memory(config_, &*costmap_, perception_);
  memory.Reset(goal_.position());
  const Pose2 robot{2.0, 6.0, 0.0};
  for (int k = 0; k < 200; ++k) {  // 20 s, walking at 0.5 m/s
    const Vec2 person(2.0 + 0.05 * k * 0.5, 7.5);
    EXPECT_FALSE(memory.Update(0.1 * k, robot, DynamicScanOf(robot, person)));
  }
  EXPECT_EQ(memory.num_blocked(), 0);
  EXPECT_EQ(&memory.costmap(), &*costmap_);
}

TEST_F(BlockageMemoryTest, ForgetsWhatItNoLongerSeesAndKeepsTheGoalFree) {
  config_.set_forget_s(10.0);
  BlockageMemory memory(config_, &*costmap_, perception_);
  memory.Reset(goal_.position());
  const Pose2 robot{5.5, 5.0, 0.0};
  double t = 0.0;
  for (; t < 5.0; t += 0.1) memory.Update(t, robot, DynamicScanOf(robot, Vec2(7.0, 5.0)));
  ASSERT_GT(memory.num_blocked(), 0);
  Scan nothing = DynamicScanOf(robot, Vec2(7.0, 5.0));
  nothing.ranges.assign(360, 4.5f);
  bool forgot = false;
  for (; t < 16.0 && !forgot; t += 0.1) forgot = memory.Update(t, robot, nothing);
  EXPECT_TRUE(forgot);
  EXPECT_EQ(memory.num_blocked(), 0);

  // Someone standing on the goal never blocks it.
  const Pose2 near_goal{11.0, 5.0, 0.0};
  for (t = 0.0; t < 8.0; t += 0.1) {
    memory.Update(20.0 + t, near_goal, DynamicScanOf(near_goal, Vec2(12.6, 5.0)));
  }
  EXPECT_EQ(memory.num_blocked(), 0);
}

TEST(BlockageConfigTest, BadValuesNameTheField) {
  planning::BlockageConfig c;
  c.set_persist_s(0.0);
  EXPECT_NE(CheckBlockageConfig(c).message().find("global_planner.blockage.persist_s = 0"),
            std::string::npos);
  EXPECT_TRUE(CheckBlockageConfig(planning::BlockageConfig()).ok());
}

}  // namespace
}  // namespace aio
