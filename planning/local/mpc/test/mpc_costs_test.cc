#include "planning/local/mpc/mpc_costs.h"

#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace mpc {
namespace {

using planning::MpcConfig;

std::vector<double> RandomControls(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> v(-0.15, 0.3), w(-2.7, 2.7);
  std::vector<double> u(2 * n);
  for (int k = 0; k < n; ++k) u[2 * k] = v(rng), u[2 * k + 1] = w(rng);
  return u;
}

std::vector<const double*> Blocks(const std::vector<double>& u) {
  std::vector<const double*> b;
  for (size_t k = 0; k < u.size(); k += 2) b.push_back(&u[k]);
  return b;
}

// Compares the analytic Jacobian with central differences.
void ExpectJacobianMatches(const ceres::CostFunction& cost,
                           std::vector<double> u, double tol) {
  const int nr = cost.num_residuals();
  const int nb = static_cast<int>(u.size() / 2);
  std::vector<std::vector<double>> jac(nb, std::vector<double>(2 * nr));
  std::vector<double*> jp;
  for (auto& j : jac) jp.push_back(j.data());
  std::vector<double> r(nr), rp(nr), rm(nr);
  std::vector<const double*> blocks = Blocks(u);
  ASSERT_TRUE(cost.Evaluate(blocks.data(), r.data(), jp.data()));
  for (int b = 0; b < nb; ++b) {
    for (int c = 0; c < 2; ++c) {
      const double h = 1e-6, x = u[2 * b + c];
      u[2 * b + c] = x + h;
      cost.Evaluate(blocks.data(), rp.data(), nullptr);
      u[2 * b + c] = x - h;
      cost.Evaluate(blocks.data(), rm.data(), nullptr);
      u[2 * b + c] = x;
      for (int i = 0; i < nr; ++i) {
        const double numeric = (rp[i] - rm[i]) / (2 * h);
        ASSERT_NEAR(jac[b][2 * i + c], numeric, tol * (1 + std::abs(numeric)))
            << "block " << b << " coord " << c << " residual " << i;
      }
    }
  }
}

TEST(MpcRolloutTest, MatchesExactArcs) {
  const std::vector<double> u = RandomControls(20, 3);
  Rollout roll;
  const std::vector<const double*> blocks = Blocks(u);
  RollOut({1.0, 2.0, 0.5}, blocks.data(), 20, 0.3, &roll);
  Pose2 p{1.0, 2.0, 0.5};
  for (int k = 0; k < 20; ++k) {
    p = test_support::IntegrateUnicycle(p, {u[2 * k], u[2 * k + 1]}, 0.3);
    EXPECT_NEAR(roll.states[k + 1].x, p.x, 1e-9) << k;
    EXPECT_NEAR(roll.states[k + 1].y, p.y, 1e-9) << k;
    EXPECT_NEAR(WrapAngle(roll.states[k + 1].theta - p.theta), 0.0, 1e-9);
  }
}

TEST(MpcRolloutTest, SensitivitiesMatchFiniteDifferences) {
  std::vector<double> u = RandomControls(8, 5);
  const double dt = 0.3;
  Rollout roll;
  std::vector<const double*> blocks = Blocks(u);
  RollOut({0, 0, 0}, blocks.data(), 8, dt, &roll);
  for (int k = 0; k < 8; ++k) {
    for (int c = 0; c < 2; ++c) {
      const double h = 1e-6, x = u[2 * k + c];
      Rollout plus, minus;
      u[2 * k + c] = x + h;
      RollOut({0, 0, 0}, blocks.data(), 8, dt, &plus);
      u[2 * k + c] = x - h;
      RollOut({0, 0, 0}, blocks.data(), 8, dt, &minus);
      u[2 * k + c] = x;
      for (int i = k + 1; i <= 8; ++i) {
        const Vec2 numeric =
            (plus.states[i].position() - minus.states[i].position()) / (2 * h);
        const Vec2 analytic =
            c == 0 ? roll.a[k] : Vec2(roll.b[k] + dt * roll.prefix[i]);
        EXPECT_NEAR((numeric - analytic).norm(), 0.0, 1e-6)
            << "state " << i << " control " << k << " coord " << c;
      }
    }
  }
}

class MpcStateCostTest : public ::testing::TestWithParam<MpcConfig::Objective> {
};

TEST_P(MpcStateCostTest, JacobianMatchesNumeric) {
  OccupancyGrid grid = test_support::MakeEmptyGrid(80, 80, 0.1, true);
  test_support::AddBox(3.0, 3.4, 3.3, 4.0, &grid);
  auto scene = test_support::MakeScene(grid, {2.0, 2.5, 0.4}, {5.0, 4.0, 0.0});
  ASSERT_TRUE(scene.ok());
  DynamicObstacle disc;
  disc.position = Vec2(3.0, 2.2);
  disc.velocity = Vec2(-0.1, 0.2);
  scene->obstacles = {disc};
  scene->Rescan();
  LocalObstacleSet obstacles;
  obstacles.Build(scene->Input(), LocalObstacleSet::Options());
  const PathWindow path(scene->pose, scene->path, scene->subgoal, 4.0);
  StateTerms terms;
  terms.start = scene->pose;
  terms.steps = 12;
  terms.config.set_objective(GetParam());
  terms.obstacles = &obstacles;
  terms.path = &path;
  terms.goal = path.end();
  terms.v_ref = 0.27;
  const MpcStateCost cost(terms);
  ASSERT_EQ(cost.num_residuals(), 12 * cost.PerStep() + cost.Terminal());
  std::vector<double> u(24);
  for (int k = 0; k < 12; ++k)
    u[2 * k] = 0.25, u[2 * k + 1] = 0.1 * std::sin(k);
  ExpectJacobianMatches(cost, u, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Objectives, MpcStateCostTest,
                         ::testing::Values(MpcConfig::MINIMUM_TIME,
                                           MpcConfig::QUADRATIC));

// With the social prediction the dynamic terms are taken at the obstacle
// set's CostPredicted places: two people who would meet on the robot's way
// step round each other, so the residuals differ from the constant-velocity
// ones, and the Jacobian (the prediction does not depend on the controls)
// still matches.
TEST(MpcStateCostTest, DynamicTermsFollowTheSocialPrediction) {
  auto scene = test_support::MakeScene(test_support::MakeEmptyGrid(100, 100, 0.1, true),
                                       {4.0, 4.0, 1.2}, {5.5, 6.5, 0.0});
  ASSERT_TRUE(scene.ok());
  scene->obstacles = test_support::WalkersHeadOn(5.0, 0.1);
  scene->Rescan();
  const PathWindow path(scene->pose, scene->path, scene->subgoal, 4.0);
  std::vector<double> residuals[2];
  for (int social = 0; social < 2; ++social) {
    LocalObstacleSet obstacles;
    LocalObstacleSet::Options options;
    if (social) options.social = planning::SocialPrediction();
    obstacles.Build(scene->Input(), options);
    StateTerms terms;
    terms.start = scene->pose;
    terms.steps = 10;
    terms.obstacles = &obstacles;
    terms.path = &path;
    terms.goal = path.end();
    const MpcStateCost cost(terms);
    std::vector<double> u(20);
    for (int k = 0; k < 10; ++k) u[2 * k] = 0.25, u[2 * k + 1] = 0.05;
    residuals[social].resize(cost.num_residuals());
    const std::vector<const double*> blocks = Blocks(u);
    ASSERT_TRUE(cost.Evaluate(blocks.data(), residuals[social].data(), nullptr));
    if (social) ExpectJacobianMatches(cost, u, 1e-4);
  }
  double diff = 0.0;
  for (size_t i = 0; i < residuals[0].size(); ++i) {
    diff += std::abs(residuals[0][i] - residuals[1][i]);
  }
  EXPECT_GT(diff, 1e-3);
}

TEST(MpcControlCostTest, PenalisesAccelerationBeyondLimits) {
  MpcConfig config;
  config.set_objective(MpcConfig::QUADRATIC);
  const MpcControlCost cost(config, 0.3, 2.5, 3.2, 0.27, true, {});
  const std::vector<double> u = {0.0, 0.0, 0.3, 2.0};  // w: 0 -> 2 in 0.3 s
  std::vector<double> r(6);
  std::vector<const double*> blocks = Blocks(u);
  ASSERT_TRUE(cost.Evaluate(blocks.data(), r.data(), nullptr));
  EXPECT_EQ(r[2], 0.0);  // 1 m/s^2 < 2.5
  EXPECT_NEAR(r[3], std::sqrt(100.0) * (2.0 / 0.3 - 3.2), 1e-9);
  EXPECT_NEAR(r[4], std::sqrt(0.5) * (0.3 - 0.27), 1e-12);
  ExpectJacobianMatches(cost, u, 1e-6);
  // From the robot's current velocity (one block).
  const MpcControlCost first(config, 0.3, 2.5, 3.2, 0.27, false, {0.1, -1.0});
  ExpectJacobianMatches(first, {0.2, 0.5}, 1e-6);
}

}  // namespace
}  // namespace mpc
}  // namespace aio
