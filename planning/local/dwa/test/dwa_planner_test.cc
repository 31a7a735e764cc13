#include "planning/local/dwa/dwa_planner.h"

#include <cmath>
#include <random>

#include "gtest/gtest.h"
#include "perception/static_scan_renderer.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

OccupancyGrid Open(int w, int h) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution_m = 0.1;
  g.occupied.assign(w * h, 0);
  return g;
}

void Box(OccupancyGrid* g, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) g->occupied[g->Index(x, y)] = 1;
  }
}

std::unique_ptr<LocalPlanner> MakeDwa(
    const planning::DwaConfig& dwa = planning::DwaConfig()) {
  proto::LocalPlannerConfig config;
  *config.mutable_dwa() = dwa;
  auto planner = CreateLocalPlanner(config, RobotModel());
  EXPECT_TRUE(planner.ok()) << planner.status();
  return *std::move(planner);
}

// One call's inputs, with the scan rendered from `truth`.
struct Fixture {
  Fixture(const OccupancyGrid& known, const OccupancyGrid& truth,
          const Pose2& pose, const Pose2& subgoal)
      : costmap(*Costmap::Create(known, perception::PerceptionConfig())) {
    const auto renderer = StaticScanRenderer::Create(
        truth, BeamLayout::FromSpan(360, -M_PI, 2 * M_PI, 3.5),
        perception::PerceptionConfig());
    scan = renderer->Render(pose);
    input.pose = pose;
    input.subgoal = subgoal;
    input.goal = subgoal;
    input.scan = &scan;
    input.costmap = &costmap;
    input.global_path = &path;
    input.obstacles = &obstacles;
  }
  Costmap costmap;
  Scan scan;
  Path2 path;
  std::vector<DynamicObstacle> obstacles;
  LocalPlanInput input;
};

TEST(DwaPlannerTest, CommandsStayInsideTheDynamicWindow) {
  const OccupancyGrid g = Open(80, 80);
  Fixture f(g, g, Pose2{4.0, 4.0, 0.3}, Pose2{7.0, 6.0, 0.0});
  auto dwa = MakeDwa();
  const RobotModel robot;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uv(-0.15, 0.3), uw(-2.7, 2.7);
  for (int i = 0; i < 50; ++i) {
    f.input.velocity = Twist{uv(rng), uw(rng)};
    auto r = dwa->Plan(f.input);
    ASSERT_TRUE(r.ok()) << r.status();
    const Twist& c = r->command;
    EXPECT_LE(std::abs(c.v - f.input.velocity.v),
              robot.acc_lin_mps2 * 0.1 + 1e-9);
    EXPECT_LE(std::abs(c.w - f.input.velocity.w),
              robot.acc_ang_radps2 * 0.1 + 1e-9);
    EXPECT_GE(c.v, robot.v_min_mps);
    EXPECT_LE(c.v, robot.v_max_mps);
    EXPECT_LE(std::abs(c.w), robot.w_max_radps);
    EXPECT_EQ(r->termination, PlanTermination::kOk);
    EXPECT_EQ(r->trajectory.size(), 18u);  // start + 1.7 s / 0.1 s
    EXPECT_GT(r->iterations, 11 * 21 - 1);
  }
}

TEST(DwaPlannerTest, TurnsTowardsTheSubgoal) {
  const OccupancyGrid g = Open(80, 80);
  auto dwa = MakeDwa();
  Fixture left(g, g, Pose2{4.0, 4.0, 0.0}, Pose2{4.0, 7.0, 0.0});
  auto r = dwa->Plan(left.input);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r->command.w, 0.2);
  Fixture right(g, g, Pose2{4.0, 4.0, 0.0}, Pose2{4.0, 1.0, 0.0});
  r = dwa->Plan(right.input);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->command.w, -0.2);
  // Straight ahead: full speed, no turn.
  Fixture ahead(g, g, Pose2{2.0, 4.0, 0.0}, Pose2{7.0, 4.0, 0.0});
  ahead.input.velocity = Twist{0.3, 0.0};
  r = dwa->Plan(ahead.input);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->command.v, 0.3, 1e-9);
  EXPECT_NEAR(r->command.w, 0.0, 1e-9);
}

TEST(DwaPlannerTest, AvoidsAnObstacleSeenOnlyInTheScan) {
  const OccupancyGrid known = Open(80, 80);
  OccupancyGrid truth = known;
  Box(&truth, 40, 36, 45, 43);  // [4.0, 4.6] x [3.6, 4.4], not in the map
  Fixture f(known, truth, Pose2{3.2, 4.0, 0.0}, Pose2{7.0, 4.0, 0.0});
  f.input.velocity = Twist{0.3, 0.0};
  auto r = MakeDwa()->Plan(f.input);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->termination, PlanTermination::kOk);
  for (const Pose2& p : r->trajectory) {
    const double dx = std::max({4.0 - p.x, 0.0, p.x - 4.6});
    const double dy = std::max({3.6 - p.y, 0.0, p.y - 4.4});
    EXPECT_GE(std::hypot(dx, dy), 0.3 + 0.05 - 1e-6) << p.x << "," << p.y;
  }
  // Ignoring the scan it would drive straight into the box.
  planning::DwaConfig blind;
  blind.set_use_scan(false);
  auto b = MakeDwa(blind)->Plan(f.input);
  ASSERT_TRUE(b.ok());
  EXPECT_NEAR(b->command.w, 0.0, 1e-9);
}

TEST(DwaPlannerTest, InfeasibleWhenEveryRolloutHitsAWallBrakesHard) {
  OccupancyGrid g = Open(80, 80);
  Box(&g, 40, 0, 42, 79);  // wall face at x = 4.0
  // Driving at full speed, clearance 0.06 m: any forward motion violates.
  Fixture f(g, g, Pose2{4.0 - 0.36, 4.0, 0.0}, Pose2{7.0, 4.0, 0.0});
  f.input.velocity = Twist{0.3, 0.0};
  auto r = MakeDwa()->Plan(f.input);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->termination, PlanTermination::kInfeasible);
  EXPECT_NEAR(r->command.v, 0.05, 1e-9);  // 0.3 - 2.5 m/s^2 * 0.1 s
  EXPECT_NEAR(r->command.w, 0.0, 1e-9);
  EXPECT_EQ(r->trajectory.size(), 1u);
  // At rest in the same spot it may stop, turn or back off.
  f.input.velocity = Twist{0.0, 0.0};
  r = MakeDwa()->Plan(f.input);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->termination, PlanTermination::kOk);
  EXPECT_LE(r->command.v, 1e-9);
}

TEST(DwaPlannerTest, PredictedObstaclesChangeTheChoice) {
  const OccupancyGrid g = Open(100, 80);
  Fixture f(g, g, Pose2{2.0, 4.0, 0.0}, Pose2{9.0, 4.0, 0.0});
  f.input.velocity = Twist{0.3, 0.0};
  DynamicObstacle ped;
  ped.position = Vec2(3.6, 4.0);
  ped.velocity = Vec2(-1.0, 0.0);  // head-on
  ped.radius = 0.3;
  f.obstacles = {ped};
  planning::DwaConfig blind;
  blind.set_use_obstacle_predictions(false);
  auto b = MakeDwa(blind)->Plan(f.input);
  ASSERT_TRUE(b.ok());
  EXPECT_NEAR(b->command.v, 0.3, 1e-9);
  EXPECT_NEAR(b->command.w, 0.0, 1e-9);
  auto r = MakeDwa()->Plan(f.input);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(std::abs(r->command.v - 0.3) < 1e-9 &&
               std::abs(r->command.w) < 1e-9);
  for (size_t k = 0; k < r->trajectory.size(); ++k) {
    const Vec2 c = ped.position + ped.velocity * (0.1 * k);
    EXPECT_GE((r->trajectory[k].position() - c).norm() - 0.6, 0.05 - 1e-6) << k;
  }
}

TEST(DwaPlannerTest, RejectsBadConfigs) {
  proto::LocalPlannerConfig config;
  config.mutable_dwa()->set_v_samples(0);
  auto r = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("dwa.v_samples"), std::string::npos);
  config.mutable_dwa()->set_v_samples(5);
  config.mutable_dwa()->set_sim_time_s(0.05);
  EXPECT_FALSE(CreateLocalPlanner(config, RobotModel()).ok());
  config.mutable_dwa()->set_sim_time_s(1.0);
  config.mutable_dwa()->set_clearance_weight(-1);
  r = CreateLocalPlanner(config, RobotModel());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("clearance_weight"), std::string::npos);
  config.mutable_dwa()->set_clearance_weight(1);
  r = CreateLocalPlanner(config, RobotModel());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ((*r)->name(), "dwa");
}

}  // namespace
}  // namespace aio
