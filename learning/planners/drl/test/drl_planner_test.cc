// The DRL planner with a hand-built exported policy (no torch, no training).
#include "learning/planners/drl/drl_planner.h"

#include <cmath>
#include <random>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "learning/planners/common/test_support.h"
#include "learning/ppo/ppo_state.pb.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

void AddTensor(learning::ExportedPolicy* p, const std::string& name,
               std::vector<int64_t> shape, std::mt19937* rng, float scale) {
  auto* t = p->add_parameters();
  t->set_name(name);
  int64_t n = 1;
  for (int64_t d : shape) t->add_shape(d), n *= d;
  std::normal_distribution<float> g(0.0f, scale);
  for (int64_t i = 0; i < n; ++i) t->add_values(g(*rng));
}

// An MLP-only policy over [360 beams | subgoal | last command]; the output
// bias pushes v forward so the test can check the mapping.
learning::ExportedPolicy MakePolicy(learning::ActionSpace::Kind kind) {
  learning::ExportedPolicy p;
  p.set_format_version(1);
  p.mutable_observation()->add_scan_sizes(360);
  p.mutable_observation()->set_feature_size(4);
  p.mutable_action()->set_kind(kind);
  p.mutable_action()->set_size(2);
  p.mutable_network()->add_policy_hidden(8);
  p.mutable_observation_spec()->set_kind(
      learning::ObservationSpec::LOCAL_PLANNER);
  p.mutable_observation_spec()->set_include_last_action(true);
  auto* n = p.mutable_normalizer();
  n->set_count(1);
  n->set_clip(10);
  for (int i = 0; i < 364; ++i) n->add_mean(0.0), n->add_var(1.0);
  std::mt19937 rng(1);
  AddTensor(&p, "policy_mlp.0.weight", {8, 364}, &rng, 0.05f);
  AddTensor(&p, "policy_mlp.0.bias", {8}, &rng, 0.1f);
  AddTensor(&p, "policy_out.weight", {2, 8}, &rng, 0.0f);
  auto* b = p.add_parameters();
  b->set_name("policy_out.bias");
  b->add_shape(2);
  b->add_values(0.5f);   // v = 0.5 * v_max
  b->add_values(-0.2f);  // w = -0.2 * w_max
  return p;
}

proto::LocalPlannerConfig Config(const std::string& path) {
  proto::LocalPlannerConfig c;
  c.mutable_drl()->set_model_path(path);
  return c;
}

TEST(DrlPlannerTest, RegisteredAndMapsPolicyOutputToCommand) {
  const std::string path =
      test_support::WritePolicyToTestDir(MakePolicy(learning::ActionSpace::GAUSSIAN), "p.pb");
  RobotModel robot;
  auto planner = CreateLocalPlanner(Config(path), robot);
  ASSERT_TRUE(planner.ok()) << planner.status();
  EXPECT_EQ((*planner)->name(), "drl");
  Scan scan;
  scan.angle_increment_rad = 2 * M_PI / 360;
  scan.ranges.assign(360, 3.5f);
  Path2 path2;
  std::vector<DynamicObstacle> none;
  LocalPlanInput in;
  in.scan = &scan;
  in.global_path = &path2;
  in.obstacles = &none;
  in.subgoal = {2.0, 0.0, 0.0};
  in.goal = {5.0, 0.0, 0.0};
  // A costmap is required by Plan(); the DRL planner ignores it.
  OccupancyGrid grid;
  grid.width = grid.height = 4;
  grid.resolution_m = 1.0;
  grid.occupied.assign(16, 0);
  auto costmap = Costmap::Create(grid, perception::PerceptionConfig());
  ASSERT_TRUE(costmap.ok());
  in.costmap = &*costmap;
  auto r = (*planner)->Plan(in);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_NEAR(r->command.v, 0.15, 1e-5);
  EXPECT_NEAR(r->command.w, -0.54, 1e-5);
  EXPECT_EQ(r->trajectory.size(), 11u);
  EXPECT_EQ(r->termination, PlanTermination::kOk);
  // A scan the model cannot pool: infeasible, stop.
  scan.ranges.assign(100, 3.5f);
  r = (*planner)->Plan(in);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->termination, PlanTermination::kInfeasible);
  EXPECT_EQ(r->command.v, 0.0);
}

TEST(DrlPlannerTest, RejectsMissingAndWrongModels) {
  RobotModel robot;
  auto missing = CreateLocalPlanner(Config("/nonexistent/model.pb"), robot);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("drl.model_path"),
            std::string::npos);
  const std::string cat =
      test_support::WritePolicyToTestDir(MakePolicy(learning::ActionSpace::CATEGORICAL), "cat.pb");
  auto wrong = CreateLocalPlanner(Config(cat), robot);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("not a local-planner policy"),
            std::string::npos)
      << wrong.status();
  // A CADRL model (agents, no scan) is a local-planner policy too, but not
  // one this planner can feed.
  auto cadrl =
      CreateLocalPlanner(Config("learning/models/cadrl/cadrl_policy.pb"), robot);
  ASSERT_FALSE(cadrl.ok());
  EXPECT_NE(cadrl.status().message().find("use the rlca or cadrl planner"),
            std::string::npos)
      << cadrl.status();
  const std::string junk = std::string(std::getenv("TEST_TMPDIR")) + "/junk.pb";
  ASSERT_TRUE(WriteFileAtomic(junk, "\xff\xff garbage").ok());
  EXPECT_FALSE(CreateLocalPlanner(Config(junk), robot).ok());
}

}  // namespace
}  // namespace aio

namespace aio {
namespace {

// After Reset (an episode's start, or a switching planner handing it the
// robot) the last command the policy sees is the robot's measured velocity:
// taking over a robot that drives at full speed differs from starting one
// at rest, and nothing from before the pause is left.
TEST(DrlPlannerTest, AfterResetTheLastCommandIsTheMeasuredVelocity) {
  // A policy whose output depends on every input, the last command too.
  learning::ExportedPolicy policy = MakePolicy(learning::ActionSpace::GAUSSIAN);
  std::mt19937 rng(2);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (auto& t : *policy.mutable_parameters()) {
    if (t.name() != "policy_out.weight") continue;
    for (int i = 0; i < t.values_size(); ++i) t.set_values(i, 0.1f * g(rng));
  }
  const std::string path = test_support::WritePolicyToTestDir(policy, "last.pb");
  auto at_rest = CreateLocalPlanner(Config(path), RobotModel());
  auto moving = CreateLocalPlanner(Config(path), RobotModel());
  auto used = CreateLocalPlanner(Config(path), RobotModel());
  ASSERT_TRUE(at_rest.ok() && moving.ok() && used.ok()) << at_rest.status();
  test_support::LearnedPlannerInput rest_input, moving_input, turning;
  moving_input.in.velocity = Twist{0.3, -1.5};
  turning.in.subgoal = Pose2{0.0, 2.0, 0.0};
  for (int n = 0; n < 5; ++n) ASSERT_TRUE((*used)->Plan(turning.in).ok());
  (*used)->Reset();
  auto r = (*at_rest)->Plan(rest_input.in);
  auto m = (*moving)->Plan(moving_input.in);
  auto u = (*used)->Plan(moving_input.in);
  ASSERT_TRUE(r.ok() && m.ok() && u.ok());
  // The measured velocity entered as the last command...
  EXPECT_NE(r->command.w, m->command.w);
  // ...and nothing from before the Reset did.
  EXPECT_DOUBLE_EQ(m->command.v, u->command.v);
  EXPECT_DOUBLE_EQ(m->command.w, u->command.w);
}

}  // namespace
}  // namespace aio
