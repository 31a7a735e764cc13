// The RLCA planner: with a hand-built exported policy (scan history order,
// history reset, safety layer, config errors) and with the shipped model.
#include "learning/planners/rlca/rlca_planner.h"

#include <cmath>
#include <cstdlib>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "learning/planners/common/test_support.h"
#include "learning/ppo/ppo_state.pb.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

constexpr int kBeams = 90, kFrames = 3, kFeatures = 6;
constexpr int kObs = kBeams * kFrames + kFeatures;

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

// MLP-only policy over [3 x 90 beams | subgoal | velocity | goal] whose
// linear-velocity action is 0.1 * (beam 0 of the OLDEST frame) + v_bias and
// whose turn action is w_bias.
learning::ExportedPolicy MakePolicy(float v_bias, float w_bias) {
  learning::ExportedPolicy p;
  p.set_format_version(1);
  for (int k = 0; k < kFrames; ++k)
    p.mutable_observation()->add_scan_sizes(kBeams);
  p.mutable_observation()->set_feature_size(kFeatures);
  p.mutable_action()->set_kind(learning::ActionSpace::GAUSSIAN);
  p.mutable_action()->set_size(2);
  p.mutable_network()->add_policy_hidden(1);
  auto* spec = p.mutable_observation_spec();
  spec->set_kind(learning::ObservationSpec::LOCAL_PLANNER);
  spec->set_scan_beams(kBeams);
  spec->set_scan_history_frames(kFrames);
  spec->set_include_velocity(true);
  spec->set_include_goal(true);
  auto* n = p.mutable_normalizer();
  n->set_count(1);
  n->set_clip(10);
  for (int i = 0; i < kObs; ++i) n->add_mean(0.0), n->add_var(1.0);
  Tensor(&p, "policy_mlp.0.weight", {1, kObs})
      ->set_values((kFrames - 1) * kBeams, 1.0f);
  Tensor(&p, "policy_mlp.0.bias", {1});
  Tensor(&p, "policy_out.weight", {2, 1})->set_values(0, 0.1f);
  auto* b = Tensor(&p, "policy_out.bias", {2});
  b->set_values(0, v_bias);
  b->set_values(1, w_bias);
  return p;
}

proto::LocalPlannerConfig Config(const std::string& path) {
  proto::LocalPlannerConfig c;
  if (!path.empty())
    c.mutable_rlca()->set_model_path(path);
  else
    c.mutable_rlca();
  return c;
}

TEST(RlcaPlannerTest, StacksTheLastScansAndResetsAfterAGap) {
  const std::string path = test_support::WritePolicyToTestDir(MakePolicy(0.0f, 0.0f), "hist.pb");
  auto planner = CreateLocalPlanner(Config(path), RobotModel());
  ASSERT_TRUE(planner.ok()) << planner.status();
  EXPECT_EQ((*planner)->name(), "rlca");
  test_support::LearnedPlannerInput f;
  // v = 0.1 * oldest frame's range * v_max (0.3).
  const float ranges[] = {1.0f, 2.0f, 3.0f, 3.0f, 3.0f};
  const double expect_v[] = {0.03, 0.03, 0.03, 0.06, 0.09};
  for (int k = 0; k < 5; ++k) {
    f.scan = test_support::UniformScan(ranges[k]);
    f.in.time_s = 0.1 * k;
    auto r = (*planner)->Plan(f.in);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_NEAR(r->command.v, expect_v[k], 1e-5) << "call " << k;
  }
  // 5 s later (not called meanwhile): the history restarts.
  f.scan = test_support::UniformScan(1.0f);
  f.in.time_s = 5.0;
  auto r = (*planner)->Plan(f.in);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->command.v, 0.03, 1e-5);
  // Reset() too.
  f.scan = test_support::UniformScan(3.0f);
  f.in.time_s = 5.1;
  (*planner)->Reset();
  r = (*planner)->Plan(f.in);
  EXPECT_NEAR(r->command.v, 0.09, 1e-5);
}

TEST(RlcaPlannerTest, SafetyLayerSlowsAndStopsNearObstacles) {
  // Policy: v = 0.1 * 3.5 + 0.65 = 1.0 -> v_max; w = -0.2 * w_max.
  const std::string path = test_support::WritePolicyToTestDir(MakePolicy(0.65f, -0.2f), "safe.pb");
  auto planner = CreateLocalPlanner(Config(path), RobotModel());
  ASSERT_TRUE(planner.ok()) << planner.status();
  test_support::LearnedPlannerInput f;
  auto r = (*planner)->Plan(f.in);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->command.v, 0.3, 1e-5);
  EXPECT_NEAR(r->command.w, -0.54, 1e-5);
  EXPECT_EQ(r->trajectory.size(), 11u);
  // A wall 0.215 m (clearance) ahead: half speed.
  f.scan.ranges[0] = 0.515f;
  r = (*planner)->Plan(f.in);
  EXPECT_NEAR(r->command.v, 0.15, 1e-5);
  // 0.05 m ahead, slightly left: stop and turn right at >= 1 rad/s.
  f.scan.ranges[0] = 3.5f;
  f.scan.ranges[5] = 0.35f;
  r = (*planner)->Plan(f.in);
  EXPECT_EQ(r->command.v, 0.0);
  EXPECT_NEAR(r->command.w, -1.0, 1e-9);
  // Safety off: the raw policy command.
  proto::LocalPlannerConfig off = Config(path);
  off.mutable_rlca()->mutable_safety()->set_enabled(false);
  auto raw = CreateLocalPlanner(off, RobotModel());
  ASSERT_TRUE(raw.ok());
  r = (*raw)->Plan(f.in);
  EXPECT_NEAR(r->command.v, 0.3, 1e-5);
}

TEST(RlcaPlannerTest, ClearErrorsForBadConfigs) {
  auto missing =
      CreateLocalPlanner(Config("/nonexistent/rlca_model.pb"), RobotModel());
  test_support::ExpectNamesMissingModel(missing.status(), "rlca.model_path",
                                        "/nonexistent/rlca_model.pb");
  learning::ExportedPolicy no_scan = MakePolicy(0, 0);
  no_scan.mutable_observation_spec()->set_scan_history_frames(0);
  auto wrong =
      CreateLocalPlanner(Config(test_support::WritePolicyToTestDir(no_scan, "ns.pb")), RobotModel());
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("not a policy for the rlca planner"),
            std::string::npos)
      << wrong.status();
  learning::ExportedPolicy two = MakePolicy(0, 0);
  two.mutable_observation_spec()->set_scan_history_frames(2);
  EXPECT_FALSE(
      CreateLocalPlanner(Config(test_support::WritePolicyToTestDir(two, "two.pb")), RobotModel())
          .ok());
  proto::LocalPlannerConfig bad = Config(test_support::WritePolicyToTestDir(MakePolicy(0, 0), "b.pb"));
  bad.mutable_rlca()->mutable_safety()->set_stop_clearance_m(1.0);
  auto s = CreateLocalPlanner(bad, RobotModel());
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("rlca.safety"), std::string::npos);
}

// Both shipped models: `rlca {}` (rlca_policy.pb) and the crowd fine-tune.
class ShippedRlcaModelTest : public testing::TestWithParam<const char*> {};

TEST_P(ShippedRlcaModelTest, LoadsAndCommandsWithinLimits) {
  auto planner = CreateLocalPlanner(Config(GetParam()), RobotModel());
  ASSERT_TRUE(planner.ok()) << planner.status();
  test_support::LearnedPlannerInput f;
  const RobotModel robot;
  for (int k = 0; k < 20; ++k) {
    f.in.time_s = 0.1 * k;
    f.in.pose = {0.02 * k, 0.0, 0.05 * k};
    f.scan = test_support::UniformScan(3.5f);
    for (int i = 100; i < 130; ++i) f.scan.ranges[i] = 0.8f + 0.01f * k;
    auto r = (*planner)->Plan(f.in);
    ASSERT_TRUE(r.ok()) << r.status();
    EXPECT_EQ(r->termination, PlanTermination::kOk);
    EXPECT_GE(r->command.v, robot.v_min_mps - 1e-9);
    EXPECT_LE(r->command.v, robot.v_max_mps + 1e-9);
    EXPECT_LE(std::abs(r->command.w), robot.w_max_radps + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedRlcaModelTest,
                         testing::Values("", "learning/models/rlca/rlca_crowd_policy.pb"));

}  // namespace
}  // namespace aio
