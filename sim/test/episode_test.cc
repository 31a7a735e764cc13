#include "sim/episode.h"

#include <gtest/gtest.h>

namespace aio {
namespace {

TEST(EpisodeTrackerTest, SuccessWithinGoalRadiusAndPathLength) {
  proto::ExperimentSpec spec;
  EpisodeTracker t(spec, Pose2{0, 0, 0}, Vec2(2.0, 0.0));
  EXPECT_EQ(t.Update(Pose2{1.0, 0, 0}, 0.1, 0), EpisodeOutcome::kRunning);
  EXPECT_EQ(t.Update(Pose2{1.0, 1.0, 0}, 0.2, 0), EpisodeOutcome::kRunning);
  EXPECT_EQ(t.Update(Pose2{1.6, 0.1, 0}, 0.3, 0), EpisodeOutcome::kSuccess);
  EXPECT_TRUE(t.done());
  EXPECT_NEAR(t.path_length_m(), 1.0 + 1.0 + std::hypot(0.6, 0.9), 1e-12);
  // Decided: later updates change nothing.
  EXPECT_EQ(t.Update(Pose2{9, 9, 0}, 0.4, 3), EpisodeOutcome::kSuccess);
  EXPECT_EQ(t.steps(), 3);
  EXPECT_EQ(t.collisions(), 0);
}

TEST(EpisodeTrackerTest, CollisionsCountOrEndPerSpec) {
  proto::ExperimentSpec spec;
  EpisodeTracker counting(spec, Pose2{}, Vec2(10, 0));
  EXPECT_EQ(counting.Update(Pose2{}, 0.1, 1), EpisodeOutcome::kRunning);
  EXPECT_EQ(counting.Update(Pose2{}, 0.2, 2), EpisodeOutcome::kRunning);
  EXPECT_EQ(counting.collisions(), 2);
  spec.mutable_episode()->set_collision_ends_episode(true);
  EpisodeTracker ending(spec, Pose2{}, Vec2(10, 0));
  EXPECT_EQ(ending.Update(Pose2{}, 0.1, 0), EpisodeOutcome::kRunning);
  EXPECT_EQ(ending.Update(Pose2{}, 0.2, 1), EpisodeOutcome::kCollision);
}

TEST(EpisodeTrackerTest, TimeoutAtLimit) {
  proto::ExperimentSpec spec;
  spec.mutable_timing()->set_episode_time_limit_s(1.0);
  EpisodeTracker t(spec, Pose2{}, Vec2(10, 0));
  EpisodeOutcome o = EpisodeOutcome::kRunning;
  int steps = 0;
  while (o == EpisodeOutcome::kRunning && steps < 100) {
    ++steps;
    o = t.Update(Pose2{}, 0.1 * steps, 0);
  }
  EXPECT_EQ(o, EpisodeOutcome::kTimeout);
  EXPECT_EQ(steps, 10);
  EXPECT_STREQ(EpisodeOutcomeName(o), "timeout");
}

}  // namespace
}  // namespace aio
