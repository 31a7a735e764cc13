#include "planning/local/dwa/rollout_clearance.h"

#include <cmath>
#include <limits>
#include <random>

#include "gtest/gtest.h"

namespace aio {
namespace {

Costmap OpenCostmapWithPillar() {
  OccupancyGrid g;
  g.width = g.height = 60;
  g.resolution_m = 0.1;
  g.occupied.assign(60 * 60, 0);
  for (int y = 40; y < 44; ++y) {
    for (int x = 10; x < 14; ++x) g.occupied[g.Index(x, y)] = 1;
  }
  return *Costmap::Create(g, perception::PerceptionConfig());
}

Scan RandomScan(std::mt19937* rng) {
  Scan scan;
  scan.angle_min_rad = -M_PI;
  scan.angle_increment_rad = 2 * M_PI / 360;
  scan.range_max_m = 3.5;
  std::uniform_real_distribution<float> r(0.4f, 3.6f);
  for (int i = 0; i < 360; ++i) scan.ranges.push_back(std::min(3.5f, r(*rng)));
  return scan;
}

TEST(RolloutClearanceTest, EvaluateEqualsBruteForceMinimum) {
  const Costmap map = OpenCostmapWithPillar();
  std::mt19937 rng(4);
  const double radius = 0.3, cap = 0.5, reach = 0.6;
  for (int trial = 0; trial < 30; ++trial) {
    const Pose2 robot{3.0, 3.0, 0.4 * trial};
    const Scan scan = RandomScan(&rng);
    std::vector<DynamicObstacle> obstacles(2);
    obstacles[0].position = Vec2(3.8, 3.1);
    obstacles[0].velocity = Vec2(-0.5, 0.0);
    obstacles[1].position = Vec2(2.0, 2.5);
    obstacles[1].radius = 0.2;
    RolloutClearance rc;
    rc.Reset(&map, robot, radius, cap, reach);
    rc.AddScan(scan, 0.01);
    rc.SetObstacles(&obstacles, 1.7);
    // A random arc of 10 poses, 0.05 m apart.
    std::uniform_real_distribution<double> uw(-1.0, 1.0);
    const double w = uw(rng);
    std::vector<Pose2> poses;
    std::vector<double> times, steps;
    Pose2 p = robot;
    for (int k = 1; k <= 10; ++k) {
      p.theta += w * 0.1;
      p.x += 0.05 * std::cos(p.theta);
      p.y += 0.05 * std::sin(p.theta);
      poses.push_back(p);
      times.push_back(0.1 * k);
      steps.push_back(0.05);
    }
    double expected = cap;
    for (size_t k = 0; k < poses.size(); ++k) {
      double d = map.DistanceAt(poses[k].x, poses[k].y);
      for (int i = 0; i < scan.size(); ++i) {
        if (scan.ranges[i] >= 3.49) continue;
        const double a = robot.theta + scan.angle(i);
        const double hx = robot.x + scan.ranges[i] * std::cos(a);
        const double hy = robot.y + scan.ranges[i] * std::sin(a);
        d = std::min(d, std::hypot(poses[k].x - hx, poses[k].y - hy));
      }
      for (const DynamicObstacle& o : obstacles) {
        const Vec2 c = o.position + o.velocity * times[k];
        d = std::min(
            d, std::hypot(poses[k].x - c.x(), poses[k].y - c.y()) - o.radius);
      }
      expected = std::min(expected, d - radius);
    }
    double lo_x = 1e9, lo_y = 1e9, hi_x = -1e9, hi_y = -1e9;
    for (const Pose2& q : poses) {
      lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x);
      lo_y = std::min(lo_y, q.y), hi_y = std::max(hi_y, q.y);
    }
    rc.SelectNear(lo_x, lo_y, hi_x, hi_y);
    const double got = rc.Evaluate(poses.data(), times.data(), steps.data(), 10,
                                   -std::numeric_limits<double>::infinity());
    EXPECT_NEAR(got, expected, 1e-5) << "trial " << trial;
    // Early exit: with a threshold above the true minimum the result is
    // below the threshold.
    if (expected < cap - 0.01) {
      EXPECT_LT(rc.Evaluate(poses.data(), times.data(), steps.data(), 10,
                            expected + 0.005),
                expected + 0.005);
    }
  }
}

TEST(RolloutClearanceTest, PointClearanceSeesScanStaticMapAndObstacles) {
  const Costmap map = OpenCostmapWithPillar();  // pillar [1.0, 1.4] x [4, 4.4]
  RolloutClearance rc;
  rc.Reset(&map, Pose2{3.0, 3.0, M_PI / 2}, 0.3, 2.0, 0.5);
  Scan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = M_PI / 2;
  scan.range_max_m = 3.5;
  scan.ranges = {1.0f, 3.5f, 3.5f, 3.5f};  // a hit 1 m along +y (world)
  rc.AddScan(scan, 0.01);
  EXPECT_EQ(rc.num_scan_points(), 1);
  EXPECT_NEAR(rc.PointClearance(Vec2(3.0, 3.0), 0.0), 0.7, 1e-6);
  // Near the pillar the static map dominates (face at x = 1.4).
  EXPECT_NEAR(rc.PointClearance(Vec2(1.9, 4.2), 0.0), 0.2, 1e-6);
  std::vector<DynamicObstacle> obstacles(1);
  obstacles[0].position = Vec2(5.0, 3.0);
  obstacles[0].velocity = Vec2(-1.0, 0.0);
  obstacles[0].radius = 0.25;
  rc.SetObstacles(&obstacles, 1.7);
  // At t = 1.5 s the disc is at x = 3.5: gap 0.5 - 0.25 - 0.3.
  EXPECT_NEAR(rc.PointClearance(Vec2(3.0, 3.0), 1.5), -0.05, 1e-9);
}

}  // namespace
}  // namespace aio
