#include <cstdio>
#include "gtest/gtest.h"
#include "planning/local/teb/teb_optimizer.h"
#include "planning/local/test_support/planner_scene.h"
namespace aio {
TEST(Scratch, Run) {
  auto scene = test_support::MakeBenchmarkScene({});
  ASSERT_TRUE(scene.ok());
  for (int variant = 0; variant < 4; ++variant) {
    LocalObstacleSet obstacles;
    LocalObstacleSet::Options options;
    options.include_dynamic_obstacles = variant != 1;
    options.search_radius_m = 5.0;
    auto input = scene->Input();
    obstacles.Build(input, options);
    TimedElasticBand band;
    band.InitAlongPolyline(scene->pose, {scene->subgoal.position()}, M_PI/2, 0.09, 0.3, 2.7, 0.01, 3);
    TebProblem problem;
    problem.obstacles = &obstacles;
    planning::TebConfig config;
    if (variant == 2) config.set_weight_obstacle(0), config.set_weight_inflation(0);
    if (variant == 3) config.set_free_goal_heading(false);
    config.set_outer_iterations(1);
    fprintf(stderr, "variant %d\n", variant);
    TebOptimizer(config, RobotModel()).Optimize(problem, &band);
  }
}
}
