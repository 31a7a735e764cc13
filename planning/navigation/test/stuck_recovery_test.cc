// The navigation stack's stuck recovery (global_planner.recovery): a robot
// that does not move closes the path ahead of it for the global planner.

#include <cmath>
#include <memory>
#include <optional>

#include "gtest/gtest.h"
#include "planning/global/global_planner.h"
#include "planning/navigation/navigation_stack.h"
#include "planning/navigation/test/corridor_room.h"

namespace aio {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A sensor scan that sees nothing (every beam beyond range).
Scan EmptyScan() {
  Scan scan;
  scan.angle_min_rad = -kPi;
  scan.angle_increment_rad = 2 * kPi / 360;
  scan.range_max_m = 3.5;
  scan.ranges.assign(360, 3.5f);
  return scan;
}

class StuckRecoveryTest : public testing::Test {
 protected:
  void Make(bool closed_above, bool recovery) {
    auto made = Costmap::Create(CorridorRoom(closed_above), perception_);
    ASSERT_TRUE(made.ok()) << made.status();
    costmap_.emplace(*std::move(made));
    planning::GlobalPlannerConfig config;
    config.mutable_astar();
    if (recovery) config.mutable_recovery();  // defaults: 10 s, 0.3 m
    auto nav = NavigationStack::Create(&*costmap_, perception_, config,
                                       BeamLayout::FromSpan(360, -kPi, 2 * kPi, 3.5), 1);
    ASSERT_TRUE(nav.ok()) << nav.status();
    nav_ = *std::move(nav);
    nav_->Reset(goal_, 1);
  }

  // Holds the robot at `pose` for `seconds` (0.1 s steps); the path length
  // at the end.
  double HoldFor(const Pose2& pose, double seconds) {
    const Scan scan = EmptyScan();
    for (int k = 0; k <= std::lround(seconds / 0.1); ++k) {
      nav_->Update(t_, pose, Twist{}, scan, {});
      t_ += 0.1;
    }
    return PathLength(nav_->scheduler().path());
  }

  perception::PerceptionConfig perception_;
  std::optional<Costmap> costmap_;
  std::unique_ptr<NavigationStack> nav_;
  Pose2 goal_{12.5, 5.0, 0.0};
  double t_ = 0.0;
};

TEST_F(StuckRecoveryTest, AStuckRobotGetsAPlanRoundWhatHoldsItUp) {
  Make(/*closed_above=*/false, /*recovery=*/true);
  const Pose2 robot{5.5, 5.0, 0.0};  // in the corridor
  const double through = HoldFor(robot, 9.0);
  EXPECT_LT(through, 8.0);  // straight on through the corridor
  EXPECT_EQ(nav_->num_recoveries(), 0);
  const double round = HoldFor(robot, 3.0);  // past the 10 s window
  EXPECT_EQ(nav_->num_recoveries(), 1);
  EXPECT_EQ(nav_->blockage()->num_discs(), 1);
  // Back out of the corridor and over the block.
  EXPECT_GT(round, through + 6.0);
  EXPECT_TRUE(nav_->blockage()->costmap().LethalAt(6.3, 5.0));
  EXPECT_FALSE(nav_->costmap().LethalAt(6.3, 5.0));  // the map is untouched
  // The disc is forgotten after forget_s (60 s): the corridor again. A
  // robot that moves is never stuck.
  for (int k = 0; k < 650; ++k) {
    HoldFor(Pose2{k % 2 ? 2.0 : 2.5, 5.0, 0.0}, 0.0);
  }
  EXPECT_EQ(nav_->blockage()->num_discs(), 0);
  EXPECT_EQ(nav_->num_recoveries(), 1);
}

TEST_F(StuckRecoveryTest, ADiscThatLeavesNoWayIsDropped) {
  Make(/*closed_above=*/true, /*recovery=*/true);
  const Pose2 robot{5.5, 5.0, 0.0};
  HoldFor(robot, 12.0);
  EXPECT_EQ(nav_->num_recoveries(), 1);
  EXPECT_EQ(nav_->blockage()->num_discs(), 0);  // the corridor is the only way
  EXPECT_TRUE(nav_->frame().has_path);
  EXPECT_LT(PathLength(nav_->scheduler().path()), 8.0);
}

TEST_F(StuckRecoveryTest, OffByDefaultAndBadConfigNamesTheField) {
  Make(/*closed_above=*/false, /*recovery=*/false);
  HoldFor(Pose2{5.5, 5.0, 0.0}, 12.0);
  EXPECT_EQ(nav_->num_recoveries(), 0);
  EXPECT_EQ(nav_->blockage(), nullptr);
  planning::RecoveryConfig bad;
  bad.set_stuck_window_s(-1);
  EXPECT_NE(std::string(CheckRecoveryConfig(bad).message())
                .find("global_planner.recovery.stuck_window_s = -1"),
            std::string::npos);
}

}  // namespace
}  // namespace aio
