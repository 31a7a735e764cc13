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
  SwitchObservation in;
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

Scan Uniform(float r) {
  Scan s;
  s.angle_increment_rad = 2 * M_PI / 360;
  s.range_max_m = 3.5;
  s.ranges.assign(360, r);
  return s;
}

TEST(AgentIoTest, StackedScanLayoutAndHistoryOrder) {
  learning::ObservationSpec spec;
  spec.set_scan_beams(90);
  spec.set_scan_history_frames(3);
  spec.set_include_velocity(true);
  spec.set_include_goal(true);
  auto layout = MakeObservationLayout(spec, 360);
  ASSERT_TRUE(layout.ok()) << layout.status();
  ASSERT_EQ(layout->scan_sizes_size(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(layout->scan_sizes(k), 90);
  EXPECT_EQ(layout->feature_size(), 6);  // subgoal, velocity, goal
  ScanHistory history(3, 90);
  Scan a = Uniform(1.0f), b = Uniform(2.0f), c = Uniform(3.0f);
  a.ranges[9] = 0.4f;  // beam 2 of the pooled frame (beams 8..11)
  history.Push(a);     // first push: every frame is `a`
  EXPECT_FLOAT_EQ(history.frame(2)[2], 0.4f);
  history.Push(b);
  history.Push(c);
  LocalObservationInput in;
  in.scan = &c;
  in.scan_history = &history;
  in.subgoal = Vec2(0.0, 2.0);  // robot at origin facing +x: to the left
  in.goal = Vec2(-3.0, 0.0);
  in.velocity = {0.3, -2.7};
  std::vector<float> obs(276);
  BuildLocalObservation(spec, *layout, RobotModel(), in, obs.data());
  EXPECT_FLOAT_EQ(obs[0], 3.0f);  // newest first
  EXPECT_FLOAT_EQ(obs[90], 2.0f);
  EXPECT_FLOAT_EQ(obs[180], 1.0f);      // oldest
  EXPECT_FLOAT_EQ(obs[180 + 2], 0.4f);  // min-pooled
  EXPECT_FLOAT_EQ(obs[270], 2.0f);
  EXPECT_NEAR(obs[271], M_PI / 2, 1e-6);
  EXPECT_FLOAT_EQ(obs[272], 1.0f);   // v / v_max
  EXPECT_FLOAT_EQ(obs[273], -1.0f);  // w / w_max
  EXPECT_FLOAT_EQ(obs[274], 3.0f);
  EXPECT_NEAR(std::abs(obs[275]), M_PI, 1e-6);
  // A fourth scan drops the oldest.
  history.Push(a);
  EXPECT_FLOAT_EQ(history.frame(0)[2], 0.4f);
  EXPECT_FLOAT_EQ(history.frame(1)[0], 3.0f);
  EXPECT_FLOAT_EQ(history.frame(2)[0], 2.0f);
  // Without a history every frame is the current scan.
  in.scan_history = nullptr;
  BuildLocalObservation(spec, *layout, RobotModel(), in, obs.data());
  EXPECT_FLOAT_EQ(obs[0], 3.0f);
  EXPECT_FLOAT_EQ(obs[180], 3.0f);
}

TEST(AgentIoTest, NearestAgentsInRobotFrameSortedAndPadded) {
  learning::ObservationSpec spec;
  spec.set_scan_history_frames(0);
  spec.set_include_velocity(true);
  spec.set_include_robot_shape(true);
  spec.set_nearest_agents(4);
  spec.set_agent_range_m(5.0);
  auto layout = MakeObservationLayout(spec, 360);
  ASSERT_TRUE(layout.ok()) << layout.status();
  EXPECT_EQ(layout->scan_sizes_size(), 0);
  EXPECT_EQ(layout->feature_size(), 6 + 4 * kAgentFeatures);
  RobotModel robot;  // radius 0.3, v_max 0.3
  std::vector<DynamicObstacle> agents(3);
  // Robot at (1, 1) facing +y. Agent 0: straight ahead at 2 m, walking
  // towards the robot at 1 m/s.
  agents[0].position = Vec2(1.0, 3.0);
  agents[0].velocity = Vec2(0.0, -1.0);
  agents[0].radius = 0.25;
  // Agent 1: 1 m to the robot's left (world -x), standing: nearest.
  agents[1].position = Vec2(0.0, 1.0);
  agents[1].radius = 0.2;
  // Agent 2: 6 m away, beyond agent_range_m.
  agents[2].position = Vec2(7.0, 1.0);
  LocalObservationInput in;
  in.pose = {1.0, 1.0, M_PI / 2};
  in.subgoal = Vec2(1.0, 4.0);
  in.velocity = {0.3, 0.0};
  in.agents = &agents;
  std::vector<float> obs(34, -7.0f);
  BuildLocalObservation(spec, *layout, robot, in, obs.data());
  EXPECT_FLOAT_EQ(obs[0], 3.0f);  // subgoal ahead at 3 m
  EXPECT_NEAR(obs[1], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(obs[4], 0.3f);  // radius
  EXPECT_FLOAT_EQ(obs[5], 0.3f);  // preferred speed
  const float* a = obs.data() + 6;
  // First: agent 1 at (0, 1), standing, so relative velocity -(v, 0).
  EXPECT_NEAR(a[0], 0.0, 1e-6);
  EXPECT_NEAR(a[1], 1.0, 1e-6);
  EXPECT_NEAR(a[2], -0.3, 1e-6);
  EXPECT_NEAR(a[3], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(a[4], 0.2f);
  EXPECT_NEAR(a[5], 0.5, 1e-6);  // 1 - 0.3 - 0.2
  EXPECT_FLOAT_EQ(a[6], 1.0f);
  // Second: agent 0 straight ahead at (2, 0), closing at 1.3 m/s.
  a += kAgentFeatures;
  EXPECT_NEAR(a[0], 2.0, 1e-6);
  EXPECT_NEAR(a[1], 0.0, 1e-6);
  EXPECT_NEAR(a[2], -1.3, 1e-6);
  EXPECT_NEAR(a[3], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(a[4], 0.25f);
  EXPECT_NEAR(a[5], 1.45, 1e-6);
  EXPECT_FLOAT_EQ(a[6], 1.0f);
  // Agent 2 is out of range; slots 2 and 3 are zero padding.
  for (int i = 6 + 2 * kAgentFeatures; i < 34; ++i) EXPECT_EQ(obs[i], 0.0f);
  // No agent list at all: all padding.
  in.agents = nullptr;
  BuildLocalObservation(spec, *layout, robot, in, obs.data());
  for (int i = 6; i < 34; ++i) EXPECT_EQ(obs[i], 0.0f);
}

TEST(AgentIoTest, RejectsBadHistoryAndAgentFields) {
  learning::ObservationSpec spec;
  spec.set_scan_history_frames(-1);
  auto bad = MakeObservationLayout(spec, 360);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("scan_history_frames = -1"),
            std::string::npos);
  spec.set_scan_history_frames(1);
  spec.set_nearest_agents(100);
  EXPECT_FALSE(MakeObservationLayout(spec, 360).ok());
  spec.set_nearest_agents(0);
  spec.set_kind(learning::ObservationSpec::SWITCH);
  spec.set_scan_history_frames(3);
  EXPECT_FALSE(MakeObservationLayout(spec, 360).ok());
}

TEST(AgentIoTest, CheckModelLayoutComparesScansAndFeatures) {
  learning::ObservationSpec spec;
  spec.set_scan_history_frames(3);
  spec.set_include_velocity(true);
  learning::ObservationLayout layout;
  for (int k = 0; k < 3; ++k) layout.add_scan_sizes(180);
  layout.set_feature_size(4);
  EXPECT_TRUE(CheckModelLayout(spec, layout).ok());
  layout.set_feature_size(6);
  EXPECT_FALSE(CheckModelLayout(spec, layout).ok());
  layout.set_feature_size(4);
  layout.add_scan_sizes(180);  // 4 scans for a 3-frame spec
  EXPECT_FALSE(CheckModelLayout(spec, layout).ok());
}

TEST(AgentIoTest, PredictConstantTwist) {
  auto t = PredictConstantTwist({0, 0, 0}, {0.3, 0.0}, 1.0);
  ASSERT_EQ(t.size(), 11u);
  EXPECT_NEAR(t.back().x, 0.3, 1e-9);
}

}  // namespace
}  // namespace aio
