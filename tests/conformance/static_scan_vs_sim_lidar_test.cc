// The static scan (perception, a grid traversal) must agree with the
// simulator's lidar (MuJoCo ray-geom tests against the merged wall boxes)
// on a world without moving obstacles: otherwise the dynamic scan
// (|sensor - static| > epsilon) would report static walls as dynamic.
#include <cmath>
#include <random>

#include "core/file_io.h"
#include "gtest/gtest.h"
#include "perception/static_scan_renderer.h"
#include "formats/ros_map.h"
#include "sim/lidar.h"
#include "sim/wall_boxes.h"

namespace aio {
namespace {

void ExpectScansAgree(const OccupancyGrid& grid, uint32_t seed, int poses) {
  proto::LidarSpec spec;  // 360 beams, 3.5 m, full circle from 0
  LidarCaster lidar(spec, MergeOccupiedCells(grid));
  auto renderer = StaticScanRenderer::Create(
      grid,
      BeamLayout::FromSpan(spec.num_beams(), spec.angle_min_rad(),
                           spec.angle_span_rad(), spec.range_max_m()),
      perception::PerceptionConfig());
  ASSERT_TRUE(renderer.ok()) << renderer.status();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(grid.origin_x_m,
                                            grid.origin_x_m + grid.width_m()),
      uy(grid.origin_y_m, grid.origin_y_m + grid.height_m()), ut(-M_PI, M_PI);
  int checked = 0;
  Scan sim, ours;
  while (checked < poses) {
    const Pose2 pose{ux(rng), uy(rng), ut(rng)};
    if (grid.OccupiedAt(pose.x, pose.y)) continue;
    lidar.Cast(pose, {}, {}, &sim);
    renderer->Render(pose, &ours);
    ASSERT_EQ(sim.size(), ours.size());
    EXPECT_NEAR(sim.angle_increment_rad, ours.angle_increment_rad, 1e-12);
    for (int i = 0; i < sim.size(); ++i) {
      ASSERT_NEAR(sim.ranges[i], ours.ranges[i], 1e-4)
          << "beam " << i << " at " << pose.x << ", " << pose.y << ", "
          << pose.theta;
    }
    ++checked;
  }
}

TEST(StaticScanVsSimLidarTest, ArenaMaps) {
  for (const char* map : {"eval_indoor", "eval_outdoor"}) {
    auto grid = LoadRosMap(ResolveInputPath(
        std::string("data/arena_eval/maps/") + map + "/map.yaml"));
    ASSERT_TRUE(grid.ok()) << grid.status();
    ExpectScansAgree(*grid, 1, 200);
  }
}

TEST(StaticScanVsSimLidarTest, RandomFineGrid) {
  OccupancyGrid g;
  g.width = 120;
  g.height = 90;
  g.resolution_m = 0.1;
  g.origin_x_m = -3.0;
  g.origin_y_m = 1.5;
  g.occupied.assign(g.width * g.height, 0);
  std::mt19937 rng(2);
  std::bernoulli_distribution occ(0.04);
  for (auto& c : g.occupied) c = occ(rng);
  ExpectScansAgree(g, 3, 200);
}

}  // namespace
}  // namespace aio
