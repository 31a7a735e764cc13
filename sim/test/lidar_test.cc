#include "sim/lidar.h"

#include <gtest/gtest.h>

#include <random>

#include "sim/map_generator.h"

namespace aio {
namespace {

// Reference: every beam against every geom, no binning.
std::vector<float> BruteForce(const proto::LidarSpec& spec,
                              const std::vector<WallBox>& walls,
                              const Pose2& pose, const std::vector<Vec2>& c,
                              const std::vector<double>& r, double increment) {
  const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<float> out;
  for (int i = 0; i < spec.num_beams(); ++i) {
    const double a = pose.theta + spec.angle_min_rad() + i * increment;
    const mjtNum pnt[3] = {pose.x, pose.y, 0},
                 vec[3] = {std::cos(a), std::sin(a), 0};
    double best = spec.range_max_m();
    for (const WallBox& w : walls) {
      const mjtNum pos[3] = {w.center_x_m, w.center_y_m, 0},
                   size[3] = {w.half_x_m, w.half_y_m, 1.0};
      const double t = mju_rayGeom(pos, eye, size, pnt, vec, mjGEOM_BOX);
      if (t >= 0 && t < best) best = t;
    }
    for (size_t k = 0; k < c.size(); ++k) {
      const mjtNum pos[3] = {c[k].x(), c[k].y(), 0}, size[3] = {r[k], 0, 0};
      const double t = mju_rayGeom(pos, eye, size, pnt, vec, mjGEOM_SPHERE);
      if (t >= 0 && t < best) best = t;
    }
    out.push_back(static_cast<float>(best));
  }
  return out;
}

void CompareOnRandomPoses(const proto::LidarSpec& spec) {
  proto::IndoorMapSpec indoor;
  auto g = GenerateIndoorMap(indoor, 0.6, 9);
  ASSERT_TRUE(g.ok());
  const std::vector<WallBox> walls = MergeOccupiedCells(*g);
  LidarCaster caster(spec, walls);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(1.0, 19.0), a(-M_PI, M_PI);
  Scan scan;
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose2 pose{u(rng), u(rng), a(rng)};
    std::vector<Vec2> centres;
    std::vector<double> radii;
    for (int k = 0; k < 6; ++k) {
      centres.push_back(pose.position() + Vec2(a(rng), a(rng)));
      radii.push_back(0.2 + 0.02 * k);
    }
    caster.Cast(pose, centres, radii, &scan);
    const std::vector<float> ref = BruteForce(spec, walls, pose, centres, radii,
                                              caster.angle_increment_rad());
    ASSERT_EQ(scan.ranges, ref) << "trial " << trial;
    for (float r : ref) hits += r < spec.range_max_m();
  }
  EXPECT_GT(hits, 1000);  // the comparison saw real hits
}

TEST(LidarTest, BinnedCastEqualsBruteForceFullCircle) {
  CompareOnRandomPoses(proto::LidarSpec());
}

TEST(LidarTest, BinnedCastEqualsBruteForcePartialSpan) {
  proto::LidarSpec spec;
  spec.set_num_beams(181);
  spec.set_angle_min_rad(-2.0);
  spec.set_angle_span_rad(4.0);
  spec.set_range_max_m(6.0);
  CompareOnRandomPoses(spec);
}

TEST(LidarTest, NoiseAndDropoutAreSeededAndBounded) {
  proto::LidarSpec spec;
  spec.set_noise_stddev_m(0.05);
  spec.set_dropout_prob(0.1);
  LidarCaster caster(spec, {WallBox{5.0, 0.0, 0.5, 10.0}});
  Scan clean, a, b;
  caster.Cast(Pose2{3.0, 0.0, 0.0}, {}, {}, &clean);
  a = clean;
  b = clean;
  std::mt19937_64 r1(1), r2(1);
  caster.Corrupt(&r1, &a);
  caster.Corrupt(&r2, &b);
  EXPECT_EQ(a.ranges, b.ranges);
  int dropped = 0, noisy = 0;
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_GE(a.ranges[i], 0.0f);
    EXPECT_LE(a.ranges[i], 3.5f);
    if (clean.ranges[i] < 3.5f && a.ranges[i] == 3.5f) ++dropped;
    if (a.ranges[i] != clean.ranges[i]) ++noisy;
  }
  EXPECT_GT(dropped, 0);
  EXPECT_GT(noisy, 80);
}

}  // namespace
}  // namespace aio
