#include "planning/local/teb/teb_optimizer.h"

#include <cmath>

#include "gtest/gtest.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace {

using test_support::MakeEmptyGrid;
using test_support::MakeScene;
using test_support::PlannerScene;

// Smallest distance between the band's poses and a disc's predicted
// position at each pose's time, minus radii (footprint 0.3).
double MinPredictedClearance(const TimedElasticBand& band,
                             const DynamicObstacle& o) {
  double best = 1e9;
  for (int i = 0; i < band.size(); ++i) {
    const Vec2 p(band.pose(i)[0], band.pose(i)[1]);
    const Vec2 q = o.position + band.TimeAt(i) * o.velocity;
    best = std::min(best, (p - q).norm() - o.radius - 0.3);
  }
  return best;
}

TimedElasticBand OptimizeWith(const planning::TebConfig& config,
                              const PlannerScene& scene,
                              LocalObstacleSet::Options options = {}) {
  LocalObstacleSet obstacles;
  options.include_dynamic_obstacles = config.include_dynamic_obstacles();
  obstacles.Build(scene.Input(), options);
  TimedElasticBand band;
  band.InitAlongPolyline(scene.pose, {scene.goal.position()}, 0.0, 0.09, 0.3,
                         2.7, 0.01, 3);
  TebProblem problem;
  problem.obstacles = &obstacles;
  problem.zero_goal_velocity = true;
  TebOptimizer optimizer(config, RobotModel());
  for (int call = 0; call < 3; ++call) {
    const TebSolveStats stats = optimizer.Optimize(problem, &band);
    EXPECT_TRUE(stats.usable);
  }
  return band;
}

TEST(TebOptimizerTest, AvoidsPredictedPositionsOfCrossingDisc) {
  // The disc crosses the straight line exactly when the robot would be
  // there (both reach (1.9, 4) after ~3 s, within the prediction horizon).
  auto scene = MakeScene(MakeEmptyGrid(80, 80, 0.1, true), {1.0, 4.0, 0.0},
                         {4.0, 4.0, 0.0});
  ASSERT_TRUE(scene.ok());
  DynamicObstacle disc;
  disc.position = Vec2(1.9, 3.1);
  disc.velocity = Vec2(0.0, 0.3);
  disc.radius = 0.3;
  scene->obstacles = {disc};
  scene->Rescan();
  planning::TebConfig config;
  const TimedElasticBand aware = OptimizeWith(config, *scene);
  config.set_include_dynamic_obstacles(false);
  const TimedElasticBand blind = OptimizeWith(config, *scene);
  EXPECT_LT(MinPredictedClearance(blind, disc), 0.0);
  EXPECT_GT(MinPredictedClearance(aware, disc), 0.1);
}

// The pose-obstacle edges take the people where the obstacle set's
// CostPredicted puts them: with the social prediction two walkers who meet
// on the robot's way step round each other, and the band differs from the
// one shaped by constant velocity.
TEST(TebOptimizerTest, DynamicEdgesFollowTheSocialPrediction) {
  auto scene = MakeScene(MakeEmptyGrid(100, 100, 0.1, true), {5.0, 3.2, 1.5708},
                         {5.0, 7.0, 0.0});
  ASSERT_TRUE(scene.ok());
  scene->obstacles = test_support::WalkersHeadOn(5.0, 0.1);
  scene->Rescan();
  const planning::TebConfig config;
  const TimedElasticBand held = OptimizeWith(config, *scene);
  LocalObstacleSet::Options social;
  social.social = planning::SocialPrediction();
  const TimedElasticBand stepped = OptimizeWith(config, *scene, social);
  bool same = held.size() == stepped.size();
  for (int i = 0; same && i < held.size(); ++i) {
    same = std::abs(held.pose(i)[0] - stepped.pose(i)[0]) +
               std::abs(held.pose(i)[1] - stepped.pose(i)[1]) < 1e-6;
  }
  EXPECT_FALSE(same);
}

TEST(TebOptimizerTest, RespectsVelocityLimitsAndKinematicsInOpenSpace) {
  auto scene = MakeScene(MakeEmptyGrid(80, 80, 0.1, true), {1.0, 1.0, 0.0},
                         {3.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok());
  planning::TebConfig config;
  const TimedElasticBand band = OptimizeWith(config, *scene);
  ASSERT_GE(band.size(), 10);
  for (int i = 0; i + 1 < band.size(); ++i) {
    const auto& a = band.pose(i);
    const auto& b = band.pose(i + 1);
    const double dist = std::hypot(b[0] - a[0], b[1] - a[1]);
    // Soft limits with weights 2 and 1: allow a small overshoot.
    EXPECT_LT(dist / band.dt(i), 0.3 + 0.05) << i;
    EXPECT_LT(std::abs(WrapAngle(b[2] - a[2])) / band.dt(i), 2.7 + 0.1) << i;
    // Non-holonomic: the chord's direction is the mean heading.
    const double chord = std::atan2(b[1] - a[1], b[0] - a[0]);
    if (dist > 0.02) {
      EXPECT_NEAR(WrapAngle(chord - AverageAngle(a[2], b[2])), 0.0, 0.05) << i;
    }
    EXPECT_GT(band.dt(i), 0.0);
  }
  // Time-optimal: the band is not slower than ~1.5x the straight line at
  // full speed (it has to turn first).
  EXPECT_LT(band.TotalTime(), 1.5 * std::hypot(2.0, 2.0) / 0.3 + 1.0);
}

}  // namespace
}  // namespace aio
