#include "sim/obstacle_motion.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim/distance_field.h"
#include "sim/test/sim_test_util.h"

namespace aio {
namespace {

// Two pedestrians in an empty 20 x 20 m room walking between waypoints
// (they pass each other, so the social force acts too).
std::vector<ObstacleLayout> TwoWalkers() {
  ObstacleLayout a;
  a.position = Vec2(3.0, 10.0);
  a.speed_mps = 1.0;
  a.motion_model = proto::SOCIAL_FORCE;
  a.waypoints = {Vec2(17.0, 10.2), Vec2(3.0, 10.0)};
  ObstacleLayout b = a;
  b.position = Vec2(17.0, 10.0);
  b.waypoints = {Vec2(3.0, 9.8), Vec2(17.0, 10.0)};
  return {a, b};
}

// Runs `steps` control periods of dt; returns the final positions.
std::vector<Vec2> Walk(double time_scale, double dt, int steps,
                       std::vector<Vec2>* last_velocities) {
  const OccupancyGrid grid = testing::BoxedGrid(200, 200, 0.1);
  const DistanceField field(grid);
  proto::ObstacleSpec spec;
  spec.mutable_social_force()->set_time_scale(time_scale);
  ObstacleMotion motion(&field, spec, 0.3);
  motion.Reset(TwoWalkers());
  std::mt19937_64 rng(7);
  for (int k = 0; k < steps; ++k) {
    motion.Advance(dt, k * dt, Vec2(10.0, 2.0), &rng);
  }
  if (last_velocities != nullptr) *last_velocities = motion.velocities();
  return motion.positions();
}

TEST(ObstacleMotionTest, TimeScaleRunsPedestriansOnTheirOwnClock) {
  // 0.2 x 0.1 s steps are the same model steps as 0.02 s steps at scale 1:
  // the same path, walked five times slower in simulated time.
  std::vector<Vec2> slow_v, fast_v;
  const std::vector<Vec2> slow = Walk(0.2, 0.1, 300, &slow_v);
  const std::vector<Vec2> fast = Walk(1.0, 0.02, 300, &fast_v);
  ASSERT_EQ(slow.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR((slow[i] - fast[i]).norm(), 0.0, 1e-9) << i;
    // Reported velocities are per simulated second.
    EXPECT_NEAR((slow_v[i] - 0.2 * fast_v[i]).norm(), 0.0, 1e-9) << i;
  }
  // They walked 6 s of pedestrian time at up to 1 m/s: well under way, and
  // at cruise speed, which the slow clock reports as ~0.2 m/s.
  EXPECT_GT((slow[0] - Vec2(3.0, 10.0)).norm(), 4.0);
  EXPECT_NEAR(slow_v[0].norm(), 0.2, 0.02);
}

TEST(ObstacleMotionTest, UnitTimeScaleKeepsTheSimulatedClock) {
  std::vector<Vec2> v;
  const std::vector<Vec2> p = Walk(1.0, 0.1, 30, &v);
  // 3 s from rest at 1 m/s desired speed (0.5 s relaxation): 2-3 m.
  const double walked = (p[0] - Vec2(3.0, 10.0)).norm();
  EXPECT_GT(walked, 2.0);
  EXPECT_LT(walked, 3.0);
  EXPECT_NEAR(v[0].norm(), 1.0, 0.05);
}

}  // namespace
}  // namespace aio
