#include "learning/env/agent_io.h"

#include <cmath>

#include "gtest/gtest.h"

namespace aio {
namespace {

TEST(AgentIoTest, LocalLayoutAndObservation) {
  learning::ObservationSpec spec;
  spec.set_scan_beams(90);
  spec.set_include_last_action(true);
  spec.set_max_goal_distance_m(5.0);
  auto layout = MakeObservationLayout(spec, 360);
  ASSERT_TRUE(layout.ok()) << layout.status();
  ASSERT_EQ(layout->scan_sizes_size(), 1);
  EXPECT_EQ(layout->scan_sizes(0), 90);
  EXPECT_EQ(layout->feature_size(), 4);
  Scan scan;
  scan.range_max_m = 3.5;
  scan.ranges.assign(360, 3.5f);
  scan.ranges[5] = 0.7f;  // pooled into beam 1 (beams 4..7)
  LocalObservationInput in;
  in.scan = &scan;
  in.pose = {1.0, 1.0, M_PI / 2};
  in.subgoal = Vec2(1.0, 11.0);  // straight ahead, 10 m: clipped to 5
  in.last_command = {0.15, -1.35};
  RobotModel robot;
  std::vector<float> obs(94);
  BuildLocalObservation(spec, *layout, robot, in, obs.data());
  EXPECT_FLOAT_EQ(obs[0], 3.5f);
  EXPECT_FLOAT_EQ(obs[1], 0.7f);
  EXPECT_FLOAT_EQ(obs[90], 5.0f);
  EXPECT_NEAR(obs[91], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(obs[92], 0.5f);   // 0.15 / 0.3
  EXPECT_FLOAT_EQ(obs[93], -0.5f);  // -1.35 / 2.7
  spec.set_scan_beams(7);
  EXPECT_FALSE(MakeObservationLayout(spec, 360).ok());
}

TEST(AgentIoTest, PolarIsInRobotFrame) {
  float p[2];
  PolarTo({0, 0, M_PI / 2}, Vec2(1.0, 0.0), 10.0, p);
  EXPECT_FLOAT_EQ(p[0], 1.0f);
  EXPECT_NEAR(p[1], -M_PI / 2, 1e-6);  // to the right
}

TEST(AgentIoTest, ActionToTwistScalesAndClips) {
  RobotModel robot;  // v in [-0.15, 0.3], w in [-2.7, 2.7]
  const float fwd[2] = {0.5f, 2.0f};
  Twist t = ActionToTwist(fwd, robot);
  EXPECT_NEAR(t.v, 0.15, 1e-6);
  EXPECT_NEAR(t.w, 2.7, 1e-6);
  const float back[2] = {-1.5f, -0.5f};
  t = ActionToTwist(back, robot);
  EXPECT_NEAR(t.v, -0.15, 1e-6);
  EXPECT_NEAR(t.w, -1.35, 1e-6);
}

TEST(AgentIoTest, SwitchObservationKeepsNearestDynamicReturn) {
  learning::ObservationSpec spec;
  spec.set_kind(learning::ObservationSpec::SWITCH);
  spec.set_scan_beams(180);
  auto layout = MakeObservationLayout(spec, 360);
  ASSERT_TRUE(layout.ok());
  EXPECT_EQ(layout->feature_size(), 4);
  Scan st, dyn;
  st.ranges.assign(360, 2.0f);
  dyn.ranges.assign(360, 4.5f);
  dyn.ranges[3] = 1.0f;
  SwitchObservationInput in;
  in.static_scan = &st;
  in.dynamic_scan = &dyn;
  in.goal = Vec2(3, 4);
  in.subgoal = Vec2(0, 1);
  std::vector<float> obs(364);
  BuildSwitchObservation(spec, *layout, RobotModel(), in, obs.data());
  EXPECT_FLOAT_EQ(obs[180 + 1], 1.0f);
  EXPECT_FLOAT_EQ(obs[180 + 0], 4.5f);
  EXPECT_FLOAT_EQ(obs[360], 5.0f);
  EXPECT_FLOAT_EQ(obs[362], 1.0f);
}

}  // namespace
}  // namespace aio
