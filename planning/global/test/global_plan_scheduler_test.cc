#include "planning/global/global_plan_scheduler.h"

#include "gtest/gtest.h"
#include "planning/global/test/test_maps.h"

namespace aio {
namespace {

using testing_maps::Empty;
using testing_maps::FillBox;
using testing_maps::MakeCostmap;
using testing_maps::Ring;

GlobalPlanScheduler Make(double period, double retry = 0.0) {
  planning::GlobalPlannerConfig config;
  config.mutable_astar();
  config.set_replan_period_s(period);
  config.set_no_path_retry_period_s(retry);
  config.set_subgoal_lookahead_m(2.0);
  auto s = GlobalPlanScheduler::Create(config);
  EXPECT_TRUE(s.ok()) << s.status();
  return *std::move(s);
}

TEST(GlobalPlanSchedulerTest, ReplansEveryPeriodOfSimTime) {
  const Costmap map = MakeCostmap(Empty(50, 50, 0.1), 0.2, 0.2);
  GlobalPlanScheduler s = Make(1.0);
  const Pose2 goal{4.5, 4.5, 0};
  int runs = 0;
  for (int step = 0; step <= 30; ++step) {  // 3 s at 10 Hz
    runs += s.Update(0.1 * step, map, Pose2{0.5 + 0.05 * step, 0.5, 0}, goal);
  }
  EXPECT_EQ(runs, 4);  // t = 0, 1, 2, 3
  EXPECT_EQ(s.num_plans(), 4);
  ASSERT_TRUE(s.has_path());
  // The path starts where the robot was at the last replan (t = 3 s).
  EXPECT_NEAR(s.path().front().x, 0.5 + 0.05 * 30, 1e-9);
}

TEST(GlobalPlanSchedulerTest, KeepsTheLastGoodPathWhenPlanningFails) {
  OccupancyGrid g = Empty(50, 50, 0.1);
  const Costmap open = MakeCostmap(g, 0.2, 0.2);
  Ring(&g, 30, 30, 45, 45);  // the goal becomes enclosed
  const Costmap closed = MakeCostmap(g, 0.2, 0.2);
  GlobalPlanScheduler s = Make(1.0);
  const Pose2 goal{3.75, 3.75, 0};
  EXPECT_TRUE(s.Update(0.0, open, Pose2{0.5, 0.5, 0}, goal));
  ASSERT_TRUE(s.has_path());
  const Path2 good = s.path();
  EXPECT_FALSE(s.Update(0.5, closed, Pose2{0.5, 0.5, 0}, goal));
  EXPECT_TRUE(s.Update(1.0, closed, Pose2{0.5, 0.5, 0}, goal));
  EXPECT_EQ(s.last_result().status, GlobalPlanStatus::kNoPath);
  ASSERT_EQ(s.path().size(), good.size());
  EXPECT_EQ(s.path().back().x, good.back().x);
  EXPECT_EQ(s.num_failures(), 1);
  // The subgoal still comes from the kept path.
  const Pose2 sg = s.Subgoal(Pose2{0.5, 0.5, 0}, goal);
  EXPECT_NEAR(ArclengthOfNearestPoint(good, sg.position()), 2.0, 0.15);
}

TEST(GlobalPlanSchedulerTest, RetriesAtOnceWhileThereIsNoPath) {
  OccupancyGrid g = Empty(50, 50, 0.1);
  Ring(&g, 30, 30, 45, 45);
  const Costmap closed = MakeCostmap(g, 0.2, 0.2);
  GlobalPlanScheduler every = Make(1.0, 0.0);
  GlobalPlanScheduler slow = Make(1.0, 0.5);
  const Pose2 goal{3.75, 3.75, 0};
  int a = 0, b = 0;
  for (int step = 0; step < 10; ++step) {
    a += every.Update(0.1 * step, closed, Pose2{0.5, 0.5, 0}, goal);
    b += slow.Update(0.1 * step, closed, Pose2{0.5, 0.5, 0}, goal);
  }
  EXPECT_EQ(a, 10);
  EXPECT_EQ(b, 2);  // t = 0 and 0.5
  EXPECT_FALSE(every.has_path());
  // Without a path the subgoal is the goal.
  EXPECT_EQ(every.Subgoal(Pose2{0.5, 0.5, 0}, goal).x, goal.x);
}

TEST(GlobalPlanSchedulerTest, NewGoalOrEpisodeReplansImmediately) {
  const Costmap map = MakeCostmap(Empty(50, 50, 0.1), 0.2, 0.2);
  GlobalPlanScheduler s = Make(1.0);
  EXPECT_TRUE(s.Update(0.0, map, Pose2{0.5, 0.5, 0}, Pose2{4, 4, 0}));
  EXPECT_TRUE(s.Update(0.1, map, Pose2{0.5, 0.5, 0}, Pose2{4, 1, 0}));
  EXPECT_NEAR(s.path().back().y, 1.0, 1e-12);
  EXPECT_FALSE(s.Update(0.2, map, Pose2{0.5, 0.5, 0}, Pose2{4, 1, 0}));
  EXPECT_TRUE(s.Update(0.0, map, Pose2{0.5, 0.5, 0}, Pose2{4, 1, 0}));
  s.Reset();
  EXPECT_FALSE(s.has_path());
  EXPECT_TRUE(s.Update(5.0, map, Pose2{0.5, 0.5, 0}, Pose2{4, 1, 0}));
}

TEST(GlobalPlanSchedulerTest, RejectsBadPeriods) {
  planning::GlobalPlannerConfig config;
  config.mutable_astar();
  config.set_replan_period_s(-1);
  EXPECT_FALSE(GlobalPlanScheduler::Create(config).ok());
  config.set_replan_period_s(1);
  config.set_no_path_retry_period_s(-1);
  EXPECT_FALSE(GlobalPlanScheduler::Create(config).ok());
  config.set_no_path_retry_period_s(0);
  config.clear_astar();
  EXPECT_FALSE(GlobalPlanScheduler::Create(config).ok());
}

}  // namespace
}  // namespace aio
