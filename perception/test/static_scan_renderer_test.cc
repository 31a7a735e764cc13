#include "perception/static_scan_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "gtest/gtest.h"

namespace aio {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

OccupancyGrid EmptyGrid(int w, int h, double res, double ox, double oy) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution_m = res;
  g.origin_x_m = ox;
  g.origin_y_m = oy;
  g.occupied.assign(w * h, 0);
  return g;
}

// A room whose walls are the outermost ring of cells.
OccupancyGrid Room(int w, int h, double res, double ox, double oy) {
  OccupancyGrid g = EmptyGrid(w, h, res, ox, oy);
  for (int x = 0; x < w; ++x) g.occupied[g.Index(x, 0)] = 1;
  for (int x = 0; x < w; ++x) g.occupied[g.Index(x, h - 1)] = 1;
  for (int y = 0; y < h; ++y) g.occupied[g.Index(0, y)] = 1;
  for (int y = 0; y < h; ++y) g.occupied[g.Index(w - 1, y)] = 1;
  return g;
}

// Exact ray / axis-aligned box intersection (slab test); kInf on a miss.
double RayBox(double px, double py, double dx, double dy, double x0, double y0,
              double x1, double y1) {
  double t0 = 0.0, t1 = kInf;
  const double o[2] = {px, py}, d[2] = {dx, dy};
  const double lo[2] = {x0, y0}, hi[2] = {x1, y1};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(d[a]) < 1e-300) {
      if (o[a] < lo[a] || o[a] > hi[a]) return kInf;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 ? t0 : kInf;
}

// Reference: the nearest hit over every occupied cell (and, optionally,
// the outside of the map as four huge boxes).
double BruteForceRange(const OccupancyGrid& g, const Vec2& p, double angle,
                       double range_max, bool outside_occupied) {
  const double dx = std::cos(angle), dy = std::sin(angle);
  double best = kInf;
  const double r = g.resolution_m;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (!g.occupied[g.Index(x, y)]) continue;
      const double bx = g.origin_x_m + x * r, by = g.origin_y_m + y * r;
      best =
          std::min(best, RayBox(p.x(), p.y(), dx, dy, bx, by, bx + r, by + r));
    }
  }
  if (outside_occupied) {
    const double x0 = g.origin_x_m, y0 = g.origin_y_m;
    const double x1 = x0 + g.width_m(), y1 = y0 + g.height_m();
    const double big = 1e6;
    best = std::min(
        best, RayBox(p.x(), p.y(), dx, dy, x0 - big, y0 - big, x0, y1 + big));
    best = std::min(
        best, RayBox(p.x(), p.y(), dx, dy, x1, y0 - big, x1 + big, y1 + big));
    best = std::min(
        best, RayBox(p.x(), p.y(), dx, dy, x0 - big, y0 - big, x1 + big, y0));
    best = std::min(
        best, RayBox(p.x(), p.y(), dx, dy, x0 - big, y1, x1 + big, y1 + big));
  }
  return std::min(best, range_max);
}

StaticScanRenderer MakeRenderer(const OccupancyGrid& g, const BeamLayout& l,
                                bool outside_occupied = false) {
  perception::PerceptionConfig config;
  config.set_static_scan_outside_map_occupied(outside_occupied);
  auto r = StaticScanRenderer::Create(g, l, config);
  EXPECT_TRUE(r.ok()) << r.status();
  return *std::move(r);
}

TEST(StaticScanRendererTest, RectangularRoomMatchesAnalyticRanges) {
  // Interior [0.3, 5.7] x [0.3, 3.9] at 0.3 m (origin 0).
  const OccupancyGrid g = Room(20, 14, 0.3, 0.0, 0.0);
  const BeamLayout layout = BeamLayout::FromSpan(360, -M_PI, 2 * M_PI, 10.0);
  const StaticScanRenderer renderer = MakeRenderer(g, layout);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.5, 5.5), uy(0.5, 3.7),
      ut(-M_PI, M_PI);
  for (int trial = 0; trial < 20; ++trial) {
    const Pose2 pose{ux(rng), uy(rng), ut(rng)};
    const Scan scan = renderer.Render(pose);
    ASSERT_EQ(scan.size(), 360);
    for (int i = 0; i < scan.size(); ++i) {
      const double a = pose.theta + scan.angle(i);
      const double dx = std::cos(a), dy = std::sin(a);
      double t = kInf;
      if (dx > 1e-12) t = std::min(t, (5.7 - pose.x) / dx);
      if (dx < -1e-12) t = std::min(t, (0.3 - pose.x) / dx);
      if (dy > 1e-12) t = std::min(t, (3.9 - pose.y) / dy);
      if (dy < -1e-12) t = std::min(t, (0.3 - pose.y) / dy);
      ASSERT_NEAR(scan.ranges[i], std::min(t, 10.0), 1e-5)
          << "beam " << i << " pose " << pose.x << "," << pose.y;
    }
  }
}

TEST(StaticScanRendererTest, RandomMapsMatchBruteForceRayBoxIntersection) {
  for (bool outside_occupied : {false, true}) {
    std::mt19937 rng(11);
    OccupancyGrid g = EmptyGrid(45, 38, 0.1, -2.0, 1.0);
    std::bernoulli_distribution occ(0.06);
    for (auto& c : g.occupied) c = occ(rng) ? 1 : 0;
    // Long walls too, so that the jumps through open space are exercised.
    for (int x = 5; x < 40; ++x) g.occupied[g.Index(x, 30)] = 1;
    const BeamLayout layout = BeamLayout::FromSpan(90, 0.1, 2 * M_PI, 3.5);
    const StaticScanRenderer renderer =
        MakeRenderer(g, layout, outside_occupied);
    std::uniform_real_distribution<double> ux(-2.0, 2.5), uy(1.0, 4.8),
        ut(-M_PI, M_PI);
    for (int trial = 0; trial < 40; ++trial) {
      const Pose2 pose{ux(rng), uy(rng), ut(rng)};
      if (g.OccupiedAt(pose.x, pose.y)) continue;
      const Scan scan = renderer.Render(pose);
      for (int i = 0; i < scan.size(); ++i) {
        const double expected =
            BruteForceRange(g, pose.position(), pose.theta + scan.angle(i), 3.5,
                            outside_occupied);
        ASSERT_NEAR(scan.ranges[i], expected, 1e-5)
            << "beam " << i << " trial " << trial << " outside "
            << outside_occupied;
      }
    }
  }
}

TEST(StaticScanRendererTest, AxisAlignedAndGrazingBeams) {
  const OccupancyGrid g = Room(11, 11, 1.0, 0.0, 0.0);  // interior [1, 10]
  const BeamLayout layout = BeamLayout::FromSpan(4, 0.0, 2 * M_PI, 20.0);
  const StaticScanRenderer renderer = MakeRenderer(g, layout);
  // From a cell corner, exactly along the axes.
  const Scan scan = renderer.Render(Pose2{4.0, 3.0, 0.0});
  EXPECT_NEAR(scan.ranges[0], 6.0, 1e-9);  // +x to the face at x = 10
  EXPECT_NEAR(scan.ranges[1], 7.0, 1e-9);  // +y to y = 10
  EXPECT_NEAR(scan.ranges[2], 3.0, 1e-9);  // -x to x = 1
  EXPECT_NEAR(scan.ranges[3], 2.0, 1e-9);  // -y to y = 1
  // Exactly along the diagonal into the corner block at (10, 10).
  EXPECT_NEAR(renderer.CastRay(Vec2(5.0, 5.0), M_PI / 4), 5.0 * std::sqrt(2.0),
              1e-9);
}

TEST(StaticScanRendererTest, OpenSpaceReadsRangeMaxAndInsideAWallReadsZero) {
  OccupancyGrid g = EmptyGrid(50, 50, 0.2, 0.0, 0.0);
  g.occupied[g.Index(10, 10)] = 1;
  const BeamLayout layout = BeamLayout::FromSpan(36, 0.0, 2 * M_PI, 3.5);
  const StaticScanRenderer renderer = MakeRenderer(g, layout);
  const Scan open = renderer.Render(Pose2{6.0, 6.0, 0.3});
  for (float r : open.ranges) EXPECT_FLOAT_EQ(r, 3.5f);
  const Scan inside = renderer.Render(Pose2{2.1, 2.1, 0.0});
  for (float r : inside.ranges) EXPECT_EQ(r, 0.0f);
}

TEST(StaticScanRendererTest, OutsideTheMapFreeOrWall) {
  const OccupancyGrid g = EmptyGrid(10, 10, 0.5, 0.0, 0.0);  // 5 m square
  const BeamLayout layout = BeamLayout::FromSpan(1, 0.0, 2 * M_PI, 3.5);
  const Pose2 pose{4.0, 2.5, 0.0};  // 1 m from the +x border
  EXPECT_FLOAT_EQ(MakeRenderer(g, layout, false).Render(pose).ranges[0], 3.5f);
  EXPECT_NEAR(MakeRenderer(g, layout, true).Render(pose).ranges[0], 1.0, 1e-6);
  // From outside, a ray enters the map and hits an occupied cell.
  OccupancyGrid g2 = g;
  g2.occupied[g2.Index(2, 5)] = 1;  // box [1, 1.5] x [2.5, 3]
  const StaticScanRenderer r2 = MakeRenderer(g2, layout, false);
  EXPECT_NEAR(r2.CastRay(Vec2(-1.0, 2.75), 0.0), 2.0, 1e-9);
  EXPECT_EQ(MakeRenderer(g2, layout, true).CastRay(Vec2(-1.0, 2.75), 0.0), 0.0);
}

TEST(StaticScanRendererTest, LayoutHelpersAndValidation) {
  Scan scan;
  scan.angle_min_rad = -1.0;
  scan.angle_increment_rad = 0.01;
  scan.range_max_m = 4.0;
  scan.ranges.resize(200);
  const BeamLayout l = BeamLayout::FromScan(scan);
  EXPECT_EQ(l.num_beams, 200);
  EXPECT_EQ(l.angle_min_rad, -1.0);
  EXPECT_EQ(BeamLayout::FromSpan(360, 0, 2 * M_PI, 3.5).angle_increment_rad,
            2 * M_PI / 360);
  EXPECT_EQ(BeamLayout::FromSpan(181, -M_PI / 2, M_PI, 3.5).angle_increment_rad,
            M_PI / 180);
  const OccupancyGrid g = EmptyGrid(5, 5, 0.1, 0, 0);
  perception::PerceptionConfig config;
  BeamLayout bad = l;
  bad.num_beams = 0;
  EXPECT_FALSE(StaticScanRenderer::Create(g, bad, config).ok());
  bad = l;
  bad.range_max_m = -1.0;
  EXPECT_FALSE(StaticScanRenderer::Create(g, bad, config).ok());
  OccupancyGrid empty;
  EXPECT_FALSE(StaticScanRenderer::Create(empty, l, config).ok());
}

}  // namespace
}  // namespace aio
