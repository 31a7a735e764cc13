// The CADRL planner: with a hand-built exported policy (it reads the agents
// of LocalPlanInput::obstacles in the robot frame, config errors) and with
// the shipped model.
#include "learning/planners/cadrl/cadrl_planner.h"

#include <cmath>
#include <cstdlib>
#include <optional>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "learning/planners/common/test_support.h"
#include "learning/ppo/ppo_state.pb.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

constexpr int kAgents = 2;
constexpr int kObs = 6 + 7 * kAgents;  // subgoal, v w, radius speed, agents

learning::ExportedTensor* Tensor(learning::ExportedPolicy* p,
                                 const std::string& name,
                                 std::vector<int64_t> shape) {
  auto* t = p->add_parameters();
  t->set_name(name);
  int64_t n = 1;
  for (int64_t d : shape) t->add_shape(d), n *= d;
  for (int64_t i = 0; i < n; ++i) t->add_values(0.0f);
  return t;
}

// MLP policy whose linear action is 0.1 * (nearest agent's forward offset,
// ReLU'd) and whose turn action is 0.5 * (its lateral offset, ReLU'd).
learning::ExportedPolicy MakePolicy() {
  learning::ExportedPolicy p;
  p.set_format_version(1);
  p.mutable_observation()->set_feature_size(kObs);
  p.mutable_action()->set_kind(learning::ActionSpace::GAUSSIAN);
  p.mutable_action()->set_size(2);
  p.mutable_network()->add_policy_hidden(2);
  auto* spec = p.mutable_observation_spec();
  spec->set_kind(learning::ObservationSpec::LOCAL_PLANNER);
  spec->set_scan_history_frames(0);
  spec->set_include_velocity(true);
  spec->set_include_robot_shape(true);
  spec->set_nearest_agents(kAgents);
  auto* n = p.mutable_normalizer();
  n->set_count(1);
  n->set_clip(10);
  for (int i = 0; i < kObs; ++i) n->add_mean(0.0), n->add_var(1.0);
  auto* w = Tensor(&p, "policy_mlp.0.weight", {2, kObs});
  w->set_values(0 * kObs + 6, 1.0f);  // hidden 0 <- agent 0 x
  w->set_values(1 * kObs + 7, 1.0f);  // hidden 1 <- agent 0 y
  Tensor(&p, "policy_mlp.0.bias", {2});
  auto* out = Tensor(&p, "policy_out.weight", {2, 2});
  out->set_values(0, 0.1f);  // a0 = 0.1 h0
  out->set_values(3, 0.5f);  // a1 = 0.5 h1
  Tensor(&p, "policy_out.bias", {2});
  return p;
}

proto::LocalPlannerConfig Config(const std::string& path) {
  proto::LocalPlannerConfig c;
  c.mutable_cadrl();
  if (!path.empty()) c.mutable_cadrl()->set_model_path(path);
  return c;
}

TEST(CadrlPlannerTest, ReadsTheNearestAgentInTheRobotFrame) {
  auto planner = CreateLocalPlanner(Config(test_support::WritePolicyToTestDir(MakePolicy(), "p.pb")),
                                    RobotModel());
  ASSERT_TRUE(planner.ok()) << planner.status();
  EXPECT_EQ((*planner)->name(), "cadrl");
  test_support::LearnedPlannerInput f;
  // Robot at (1, 1) facing +y; agent 2 m straight ahead, another farther.
  f.in.pose = {1.0, 1.0, M_PI / 2};
  f.agents.resize(2);
  f.agents[0].position = Vec2(-2.0, 1.0);  // 3 m to the left
  f.agents[1].position = Vec2(1.0, 3.0);   // 2 m ahead: nearest
  auto r = (*planner)->Plan(f.in);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_NEAR(r->command.v, 0.2 * 0.3, 1e-5);  // a0 = 0.1 * 2
  EXPECT_NEAR(r->command.w, 0.0, 1e-5);
  EXPECT_EQ(r->trajectory.size(), 11u);
  // Move the near one 0.5 m to the robot's left (world -x): it stays the
  // nearest; the turn action now reads its lateral offset.
  f.agents[1].position = Vec2(0.5, 3.0);
  r = (*planner)->Plan(f.in);
  EXPECT_NEAR(r->command.w, 0.25 * 2.7, 1e-4);
  // No agents: padding only, the policy sees zeros.
  f.agents.clear();
  r = (*planner)->Plan(f.in);
  EXPECT_NEAR(r->command.v, 0.0, 1e-6);
}

TEST(CadrlPlannerTest, ClearErrorsForBadConfigs) {
  auto missing =
      CreateLocalPlanner(Config("/nonexistent/cadrl_model.pb"), RobotModel());
  test_support::ExpectNamesMissingModel(missing.status(), "cadrl.model_path",
                                        "/nonexistent/cadrl_model.pb");
  // A scan-based (DRL / RLCA-like) model is not a CADRL policy.
  learning::ExportedPolicy scan = MakePolicy();
  scan.mutable_observation_spec()->set_scan_history_frames(1);
  auto wrong =
      CreateLocalPlanner(Config(test_support::WritePolicyToTestDir(scan, "scan.pb")), RobotModel());
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("not a policy for the cadrl planner"),
            std::string::npos)
      << wrong.status();
  // Spec and layout disagree (3 agents in the spec, 2 in the network).
  learning::ExportedPolicy mismatch = MakePolicy();
  mismatch.mutable_observation_spec()->set_nearest_agents(3);
  auto bad =
      CreateLocalPlanner(Config(test_support::WritePolicyToTestDir(mismatch, "mm.pb")), RobotModel());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("does not match"), std::string::npos)
      << bad.status();
}

TEST(CadrlPlannerTest, ShippedModelLoadsAndCommandsWithinLimits) {
  auto planner = CreateLocalPlanner(Config(""), RobotModel());
  ASSERT_TRUE(planner.ok()) << planner.status();
  test_support::LearnedPlannerInput f;
  const RobotModel robot;
  f.agents.resize(8);
  for (int k = 0; k < 30; ++k) {
    f.in.pose = {0.03 * k, 0.0, 0.02 * k};
    for (int i = 0; i < 8; ++i) {
      f.agents[i].position = Vec2(1.0 + 0.5 * i - 0.05 * k, 0.3 * (i - 4));
      f.agents[i].velocity = Vec2(-0.5, 0.1 * (i % 3));
    }
    auto r = (*planner)->Plan(f.in);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_GE(r->command.v, robot.v_min_mps - 1e-9);
    EXPECT_LE(r->command.v, robot.v_max_mps + 1e-9);
    EXPECT_LE(std::abs(r->command.w), robot.w_max_radps + 1e-9);
  }
}

}  // namespace
}  // namespace aio
