#include "planning/local/common/local_obstacles.h"

#include <cmath>

#include "gtest/gtest.h"
#include "planning/local/test_support/planner_scene.h"

namespace aio {
namespace {

using test_support::AddBox;
using test_support::MakeEmptyGrid;
using test_support::MakeScene;

TEST(LocalObstacleSetTest, NearestMatchesBruteForce) {
  OccupancyGrid grid = MakeEmptyGrid(80, 80, 0.1, true);
  AddBox(3.0, 3.0, 3.5, 5.0, &grid);
  AddBox(5.0, 1.0, 6.0, 1.5, &grid);
  auto scene = MakeScene(grid, {4.0, 2.5, 0.3}, {6.0, 6.0, 0.0});
  ASSERT_TRUE(scene.ok());
  LocalObstacleSet set;
  LocalObstacleSet::Options options;
  options.search_radius_m = 4.0;
  options.bucket_size_m = 0.3;
  set.Build(scene->Input(), options);
  ASSERT_GT(set.size(), 50);
  for (double x = 2.5; x < 6.0; x += 0.37) {
    for (double y = 1.0; y < 5.0; y += 0.41) {
      const Vec2 q(x, y);
      double brute = 1e9;
      for (int i = 0; i < set.size(); ++i) {
        brute = std::min(brute, (set.point(i) - q).norm() - set.radius(i));
      }
      double d;
      const int k = set.Nearest(q, 1.5, &d);
      if (brute < 1.5) {
        ASSERT_GE(k, 0);
        EXPECT_NEAR(d, brute, 1e-12);
      } else {
        EXPECT_EQ(k, -1);
      }
    }
  }
}

TEST(LocalObstacleSetTest, QueriesOutsideTheGridFindNothing) {
  OccupancyGrid grid = MakeEmptyGrid(80, 80, 0.1, true);
  AddBox(4.5, 3.5, 5.0, 4.5, &grid);
  auto scene = MakeScene(grid, {4.0, 4.0, 0.0}, {6.0, 6.0, 0.0});
  ASSERT_TRUE(scene.ok());
  LocalObstacleSet set;
  LocalObstacleSet::Options options;
  options.search_radius_m = 2.0;
  set.Build(scene->Input(), options);
  ASSERT_GT(set.size(), 0);
  EXPECT_GE(set.Nearest(Vec2(4.2, 4.0), 0.5, nullptr), 0);
  const double nan = std::nan("");
  for (const Vec2& q : {Vec2(nan, 4.0), Vec2(4.0, nan), Vec2(1e12, 4.0),
                        Vec2(4.0, -1e12), Vec2(40.0, 4.0)}) {
    double d = 0.0;
    EXPECT_EQ(set.Nearest(q, 0.5, &d), -1) << q.transpose();
    EXPECT_TRUE(std::isinf(d));
  }
}

TEST(LocalObstacleSetTest, PredictionWithAccelerationCapsSpeed) {
  auto scene = MakeScene(MakeEmptyGrid(40, 40, 0.1, true), {1.0, 1.0, 0.0},
                         {3.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok());
  DynamicObstacle o;
  o.position = Vec2(2.0, 2.0);
  o.velocity = Vec2(-0.5, 0.0);      // walking -x, turning around
  o.acceleration = Vec2(2.0, 0.0);
  scene->obstacles = {o};
  LocalObstacleSet set;
  LocalObstacleSet::Options options;
  set.Build(scene->Input(), options);
  // Constant velocity by default: the acceleration is ignored.
  EXPECT_TRUE(set.Predicted(0, 2.0).isApprox(Vec2(1.0, 2.0)));
  options.acceleration_horizon_s = 1.0;
  options.max_predicted_speed_mps = 1.2;
  set.Build(scene->Input(), options);
  // 0.5 s: v goes -0.5 -> +0.5, net displacement 0.
  EXPECT_TRUE(set.Predicted(0, 0.5).isApprox(Vec2(2.0, 2.0)));
  // After 1 s the velocity would be +1.5: capped at 1.2; the ramp averages
  // (-0.5 + 1.2) / 2 = 0.35 m/s over the first second, then 1.2 m/s.
  EXPECT_TRUE(set.Predicted(0, 2.0)
                  .isApprox(Vec2(2.0 + 0.35 + 1.2, 2.0), 1e-12));
  // Clearance uses the same prediction.
  EXPECT_NEAR(set.DynamicClearance(Vec2(3.55, 2.0), 2.0, 0.3), -0.6, 1e-9);
}

TEST(LocalObstacleSetTest, LeftRightSplitsByHeading) {
  OccupancyGrid grid = MakeEmptyGrid(60, 60, 0.1, false);
  AddBox(2.0, 3.5, 2.1, 3.6, &grid);  // above the robot's line
  AddBox(2.0, 2.4, 2.1, 2.5, &grid);  // below
  auto scene = MakeScene(grid, {1.0, 3.0, 0.0}, {4.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok());
  LocalObstacleSet set;
  set.Build(scene->Input(), LocalObstacleSet::Options());
  int left, right;
  set.NearestLeftRight(Vec2(2.0, 3.0), 0.0, 1.0, &left, &right);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_GT(set.point(left).y(), 3.0);
  EXPECT_LT(set.point(right).y(), 3.0);
  // Facing the other way swaps the sides.
  int left2, right2;
  set.NearestLeftRight(Vec2(2.0, 3.0), M_PI, 1.0, &left2, &right2);
  EXPECT_LT(set.point(left2).y(), 3.0);
}

TEST(LocalObstacleSetTest, ScanPointsOfTrackedObstaclesAreDropped) {
  auto scene = MakeScene(MakeEmptyGrid(60, 60, 0.1, false), {1.0, 3.0, 0.0},
                         {4.0, 3.0, 0.0});
  ASSERT_TRUE(scene.ok());
  DynamicObstacle disc;
  disc.position = Vec2(2.0, 3.0);
  disc.radius = 0.3;
  scene->obstacles = {disc};
  scene->Rescan();
  LocalObstacleSet set;
  LocalObstacleSet::Options options;
  set.Build(scene->Input(), options);
  double d;
  EXPECT_EQ(set.Nearest(Vec2(1.6, 3.0), 0.5, &d), -1);  // only the disc there
  EXPECT_EQ(set.dynamic().size(), 1u);
  options.dynamic_exclusion_margin_m = -1.0;  // keep all scan points
  set.Build(scene->Input(), options);
  EXPECT_GE(set.Nearest(Vec2(1.6, 3.0), 0.5, &d), 0);
  EXPECT_NEAR(d, 0.1, 0.01);
}

// Two people walking at each other 0.3 m off one line: held velocities
// pass through each other; the social rollout keeps them apart, pushed
// sideways, and someone standing stays where they are.
TEST(LocalObstacleSetTest, SocialPredictionHasPeopleStepRoundEachOther) {
  OccupancyGrid grid = MakeEmptyGrid(100, 100, 0.1, true);
  auto scene = MakeScene(grid, {1.0, 1.0, 0.0}, {2.0, 1.0, 0.0});
  ASSERT_TRUE(scene.ok());
  const std::vector<DynamicObstacle> walkers = test_support::WalkersHeadOn(5.0, 0.3);
  const DynamicObstacle& left = walkers[0];
  DynamicObstacle standing;
  standing.position = Vec2(5.0, 8.0);
  standing.radius = 0.3;
  scene->obstacles = {walkers[0], walkers[1], standing};
  LocalObstacleSet held, social;
  LocalObstacleSet::Options options;
  options.acceleration_horizon_s = 0.0;
  held.Build(scene->Input(), options);
  options.social = planning::SocialPrediction();
  social.Build(scene->Input(), options);
  // Held: they meet at x = 5 after 2 s, 0.3 m apart (overlapping).
  EXPECT_NEAR((held.Predicted(0, 2.0) - held.Predicted(1, 2.0)).norm(), 0.3, 1e-9);
  double closest = 1e9;
  for (double t = 0.0; t <= 3.0; t += 0.05) {
    closest = std::min(closest, (social.Predicted(0, t) - social.Predicted(1, t)).norm());
  }
  EXPECT_GT(closest, 0.45);
  EXPECT_GT(social.Predicted(1, 2.0).y() - social.Predicted(0, 2.0).y(), 0.4);
  // Still walking on towards each other's side.
  EXPECT_GT(social.Predicted(0, 2.0).x(), 4.0);
  EXPECT_LT(social.Predicted(1, 2.0).x(), 6.0);
  // Now and between steps: continuous from the person's place.
  EXPECT_NEAR((social.Predicted(0, 0.0) - left.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR((social.Predicted(0, 0.05) - left.position).norm(), 0.05, 0.01);
  // Past the rollout's horizon: on at the last velocity, not standing.
  scene->obstacles = {left};
  social.Build(scene->Input(), options);
  EXPECT_NEAR((social.Predicted(0, 4.0) - social.Predicted(0, 3.0)).norm(), 1.0, 0.01);
  scene->obstacles = {walkers[0], walkers[1], standing};
  social.Build(scene->Input(), options);
  EXPECT_NEAR((social.Predicted(2, 2.0) - standing.position).norm(), 0.0, 1e-12);
}

TEST(LocalObstacleSetTest, CostsUseTheSocialPredictionOnlyWhenSet) {
  auto scene = MakeScene(MakeEmptyGrid(100, 100, 0.1, true), {1.0, 1.0, 0.0},
                         {2.0, 1.0, 0.0});
  ASSERT_TRUE(scene.ok());
  scene->obstacles = test_support::WalkersHeadOn(5.0, 0.3);
  scene->obstacles[0].acceleration = Vec2(0.0, 2.0);
  LocalObstacleSet set;
  LocalObstacleSet::Options options;
  options.acceleration_horizon_s = 0.5;
  set.Build(scene->Input(), options);
  // The checks turn with the acceleration; the costs keep the original
  // constant-velocity model.
  EXPECT_GT(set.Predicted(0, 2.0).y(), 5.2);
  EXPECT_NEAR((set.CostPredicted(0, 2.0) - Vec2(5.0, 5.0)).norm(), 0.0, 1e-12);
  // With the social model the costs see what the checks see: the two
  // stepping round each other.
  options.social = planning::SocialPrediction();
  set.Build(scene->Input(), options);
  for (double t : {0.0, 0.45, 1.0, 2.0, 3.5}) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR((set.CostPredicted(i, t) - set.Predicted(i, t)).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_GT((set.CostPredicted(0, 2.0) - set.CostPredicted(1, 2.0)).norm(), 0.45);
}

}  // namespace
}  // namespace aio
