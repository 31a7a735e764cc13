#include "planning/global/subgoal_sampler.h"

#include "gtest/gtest.h"

namespace aio {
namespace {

SubgoalSampler Make(double lookahead) {
  planning::GlobalPlannerConfig config;
  config.set_subgoal_lookahead_m(lookahead);
  return *SubgoalSampler::Create(config);
}

// Points every 0.5 m along x from 0 to 10 m, then up to y = 5 m.
Path2 LPath() {
  Path2 path;
  for (int i = 0; i <= 20; ++i) path.push_back(Pose2{0.5 * i, 0.0, 0.0});
  for (int i = 1; i <= 10; ++i) path.push_back(Pose2{10.0, 0.5 * i, M_PI / 2});
  return path;
}

TEST(SubgoalSamplerTest, FirstPointAtLeastLookaheadAhead) {
  const SubgoalSampler sampler = Make(3.5);
  const Pose2 goal{10.0, 5.0, 0.0};
  // Robot beside the path at x = 1.2: projection s = 1.2, target 4.7,
  // first point at or beyond: x = 5.0.
  Pose2 sg = sampler.Sample(LPath(), Pose2{1.2, 0.4, 2.0}, goal);
  EXPECT_DOUBLE_EQ(sg.x, 5.0);
  EXPECT_DOUBLE_EQ(sg.y, 0.0);
  // Exactly on a point: s = 2.0, target 5.5 is a path point.
  sg = sampler.Sample(LPath(), Pose2{2.0, 0.0, 0.0}, goal);
  EXPECT_DOUBLE_EQ(sg.x, 5.5);
  // Around the corner: robot at x = 8, target s = 11.5 -> (10, 1.5).
  sg = sampler.Sample(LPath(), Pose2{8.0, -0.3, 0.0}, goal);
  EXPECT_DOUBLE_EQ(sg.x, 10.0);
  EXPECT_DOUBLE_EQ(sg.y, 1.5);
  EXPECT_DOUBLE_EQ(sg.theta, M_PI / 2);
}

TEST(SubgoalSamplerTest, GoalWhenThePathEndsSooner) {
  const SubgoalSampler sampler = Make(3.5);
  const Pose2 goal{10.0, 5.0, 1.0};
  const Pose2 sg = sampler.Sample(LPath(), Pose2{10.2, 2.5, 0.0}, goal);
  EXPECT_EQ(sg.x, goal.x);
  EXPECT_EQ(sg.y, goal.y);
  EXPECT_EQ(sg.theta, goal.theta);
  EXPECT_EQ(sampler.Sample(Path2{}, Pose2{}, goal).y, goal.y);
  EXPECT_EQ(sampler.Sample(Path2{Pose2{1, 1, 0}}, Pose2{}, goal).x, goal.x);
}

TEST(SubgoalSamplerTest, ArclengthOfNearestPointProjectsOntoSegments) {
  EXPECT_NEAR(ArclengthOfNearestPoint(LPath(), Vec2(3.3, 1.0)), 3.3, 1e-12);
  EXPECT_NEAR(ArclengthOfNearestPoint(LPath(), Vec2(11.0, 2.2)), 12.2, 1e-12);
  EXPECT_NEAR(ArclengthOfNearestPoint(LPath(), Vec2(-3.0, 0.0)), 0.0, 1e-12);
}

TEST(SubgoalSamplerTest, RejectsNegativeLookahead) {
  planning::GlobalPlannerConfig config;
  config.set_subgoal_lookahead_m(-1.0);
  auto s = SubgoalSampler::Create(config);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("subgoal_lookahead_m"),
            std::string::npos);
}

}  // namespace
}  // namespace aio
