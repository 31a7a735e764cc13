#include "planning/local/test_support/planner_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/status_macros.h"
#include "perception/perception_config.pb.h"
#include "planning/local/test_support/map_server_grid.h"

namespace aio {
namespace test_support {
namespace {

// Distance along the unit ray (origin o, direction d) to the first occupied
// cell, or range_max when none (Amanatides-Woo traversal).
double CastGrid(const OccupancyGrid& grid, const Vec2& o, const Vec2& d,
                double range_max) {
  const double res = grid.resolution_m;
  int cx, cy;
  grid.WorldToCell(o.x(), o.y(), &cx, &cy);
  if (grid.Occupied(cx, cy)) return 0.0;
  const int step_x = d.x() > 0 ? 1 : -1;
  const int step_y = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double next_x = grid.origin_x_m + (cx + (step_x > 0 ? 1 : 0)) * res;
  const double next_y = grid.origin_y_m + (cy + (step_y > 0 ? 1 : 0)) * res;
  double t_max_x = d.x() != 0.0 ? (next_x - o.x()) / d.x() : inf;
  double t_max_y = d.y() != 0.0 ? (next_y - o.y()) / d.y() : inf;
  const double t_dx = d.x() != 0.0 ? res / std::abs(d.x()) : inf;
  const double t_dy = d.y() != 0.0 ? res / std::abs(d.y()) : inf;
  while (true) {
    double t;
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += t_dx;
      cx += step_x;
    } else {
      t = t_max_y;
      t_max_y += t_dy;
      cy += step_y;
    }
    if (t >= range_max) return range_max;
    if (grid.Occupied(cx, cy)) return t;
  }
}

double CastDisc(const DynamicObstacle& disc, const Vec2& o, const Vec2& d) {
  const Vec2 f = o - disc.position;
  const double b = f.dot(d);
  const double c = f.squaredNorm() - disc.radius * disc.radius;
  const double disc_sq = b * b - c;
  if (disc_sq < 0.0) return std::numeric_limits<double>::infinity();
  if (c <= 0.0) return 0.0;  // origin inside the disc
  const double t = -b - std::sqrt(disc_sq);
  return t >= 0.0 ? t : std::numeric_limits<double>::infinity();
}

bool DiscHitsWall(const OccupancyGrid& grid, const Vec2& p, double r) {
  return grid.OccupiedAt(p.x() - r, p.y()) ||
         grid.OccupiedAt(p.x() + r, p.y()) ||
         grid.OccupiedAt(p.x(), p.y() - r) || grid.OccupiedAt(p.x(), p.y() + r);
}

OccupancyGrid MakeCorridorGrid() {
  OccupancyGrid grid = MakeEmptyGrid(101, 101, 0.3, /*walls_on_border=*/true);
  AddBox(0.0, 0.0, 2.1, 14.0, &grid);    // west wall of the corridor
  AddBox(5.4, 0.0, 8.0, 7.0, &grid);     // east wall, lower part
  AddBox(5.4, 9.0, 8.0, 14.0, &grid);    // east wall, upper part (a door)
  AddBox(0.0, 14.0, 12.0, 15.0, &grid);  // north wall
  AddBox(12.0, 4.0, 14.0, 20.0, &grid);  // a block in the east room
  return grid;
}

}  // namespace

OccupancyGrid MakeEmptyGrid(int width, int height, double resolution_m,
                            bool walls_on_border) {
  OccupancyGrid grid;
  grid.width = width;
  grid.height = height;
  grid.resolution_m = resolution_m;
  grid.occupied.assign(static_cast<size_t>(width) * height, 0);
  if (walls_on_border) {
    for (int x = 0; x < width; ++x) {
      grid.occupied[grid.Index(x, 0)] = 1;
      grid.occupied[grid.Index(x, height - 1)] = 1;
    }
    for (int y = 0; y < height; ++y) {
      grid.occupied[grid.Index(0, y)] = 1;
      grid.occupied[grid.Index(width - 1, y)] = 1;
    }
  }
  return grid;
}

void AddBox(double x0, double y0, double x1, double y1, OccupancyGrid* grid) {
  for (int cy = 0; cy < grid->height; ++cy) {
    for (int cx = 0; cx < grid->width; ++cx) {
      const Vec2 c = grid->CellCenter(cx, cy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) {
        grid->occupied[grid->Index(cx, cy)] = 1;
      }
    }
  }
}

Scan CastScan(const OccupancyGrid& grid,
              const std::vector<DynamicObstacle>& discs, const Pose2& pose,
              int num_beams, double range_max_m) {
  Scan scan;
  scan.angle_min_rad = -M_PI;
  scan.angle_increment_rad = 2.0 * M_PI / num_beams;
  scan.range_max_m = range_max_m;
  scan.ranges.resize(num_beams);
  const Vec2 o = pose.position();
  for (int i = 0; i < num_beams; ++i) {
    const double a = pose.theta + scan.angle(i);
    const Vec2 d(std::cos(a), std::sin(a));
    double r = CastGrid(grid, o, d, range_max_m);
    for (const DynamicObstacle& disc : discs)
      r = std::min(r, CastDisc(disc, o, d));
    scan.ranges[i] = static_cast<float>(r);
  }
  return scan;
}

Pose2 IntegrateUnicycle(const Pose2& pose, const Twist& twist, double dt_s) {
  Pose2 out = pose;
  const double dth = twist.w * dt_s;
  if (std::abs(dth) < 1e-9) {
    out.x += twist.v * dt_s * std::cos(pose.theta);
    out.y += twist.v * dt_s * std::sin(pose.theta);
  } else {
    const double r = twist.v / twist.w;
    out.x += r * (std::sin(pose.theta + dth) - std::sin(pose.theta));
    out.y -= r * (std::cos(pose.theta + dth) - std::cos(pose.theta));
  }
  out.theta = WrapAngle(pose.theta + dth);
  return out;
}

Path2 StraightPath(const Pose2& from, const Pose2& to, double spacing_m) {
  const double length = Distance(from, to);
  const double heading = std::atan2(to.y - from.y, to.x - from.x);
  const int n = std::max(1, static_cast<int>(std::ceil(length / spacing_m)));
  Path2 path;
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    path.push_back(
        {from.x + s * (to.x - from.x), from.y + s * (to.y - from.y), heading});
  }
  return path;
}

std::vector<DynamicObstacle> WalkersHeadOn(double y, double offset_m) {
  DynamicObstacle left, right;
  left.position = Vec2(3.0, y);
  left.velocity = Vec2(1.0, 0.0);
  right.position = Vec2(7.0, y + offset_m);
  right.velocity = Vec2(-1.0, 0.0);
  left.radius = right.radius = 0.3;
  return {left, right};
}

bool SameTrajectory(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (Distance(a[i], b[i]) >= 1e-9) return false;
  }
  return true;
}

LocalPlanInput PlannerScene::Input() const {
  LocalPlanInput input;
  input.time_s = time_s;
  input.pose = pose;
  input.velocity = velocity;
  input.scan = &scan;
  input.costmap = &*costmap;
  input.global_path = &path;
  input.subgoal = subgoal;
  input.goal = goal;
  input.obstacles = &obstacles;
  return input;
}

void PlannerScene::Rescan() {
  scan = CastScan(grid, obstacles, pose, scan_beams, scan_range_m);
}

void PlannerScene::UpdateSubgoal() {
  if (subgoal_lookahead_m <= 0.0 || path.empty()) return;
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < path.size(); ++i) {
    const double d = Distance(path[i], pose);
    if (d < best) best = d, nearest = i;
  }
  double s = 0.0;
  size_t i = nearest;
  while (i + 1 < path.size() && s < subgoal_lookahead_m) {
    s += Distance(path[i], path[i + 1]);
    ++i;
  }
  subgoal = path[i];
}

void PlannerScene::Step(const Twist& command, double dt_s) {
  pose = IntegrateUnicycle(pose, command, dt_s);
  velocity = command;
  for (DynamicObstacle& o : obstacles) {
    Vec2 next = o.position + o.velocity * dt_s;
    if (DiscHitsWall(grid, Vec2(next.x(), o.position.y()), o.radius)) {
      o.velocity.x() = -o.velocity.x();
    }
    if (DiscHitsWall(grid, Vec2(o.position.x(), next.y()), o.radius)) {
      o.velocity.y() = -o.velocity.y();
    }
    o.position += o.velocity * dt_s;
  }
  time_s += dt_s;
  UpdateSubgoal();
  Rescan();
}

absl::StatusOr<PlannerScene> MakeScene(const OccupancyGrid& grid,
                                       const Pose2& pose, const Pose2& goal) {
  PlannerScene scene;
  scene.grid = grid;
  ASSIGN_OR_RETURN(Costmap costmap,
                   Costmap::Create(grid, perception::PerceptionConfig()));
  scene.costmap.emplace(std::move(costmap));
  scene.pose = pose;
  scene.goal = goal;
  scene.subgoal = goal;
  scene.path = StraightPath(pose, goal, 0.1);
  scene.UpdateSubgoal();
  scene.Rescan();
  return scene;
}

absl::StatusOr<PlannerScene> MakeBenchmarkScene(
    const BenchmarkSceneOptions& options) {
  OccupancyGrid grid;
  if (options.map_yaml.empty()) {
    grid = MakeCorridorGrid();
  } else {
    ASSIGN_OR_RETURN(grid, LoadMapServerGrid(options.map_yaml));
  }
  const Pose2 start{3.66, 3.1, M_PI / 2};
  const Pose2 goal{3.66, 11.1, M_PI / 2};
  ASSIGN_OR_RETURN(PlannerScene scene, MakeScene(grid, start, goal));
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int attempts = 0;
  while (static_cast<int>(scene.obstacles.size()) < options.num_obstacles &&
         attempts++ < 100000) {
    DynamicObstacle o;
    const double r = options.spawn_radius_m * std::sqrt(unit(rng));
    const double a = 2.0 * M_PI * unit(rng);
    o.position = start.position() + r * Vec2(std::cos(a), std::sin(a));
    o.radius = 0.2 + 0.1 * unit(rng);
    const double heading = 2.0 * M_PI * unit(rng);
    o.velocity =
        options.obstacle_speed_mps * Vec2(std::cos(heading), std::sin(heading));
    if (r < options.min_spawn_dist_m ||
        DiscHitsWall(grid, o.position, o.radius)) {
      continue;
    }
    scene.obstacles.push_back(o);
  }
  scene.Rescan();
  return scene;
}

absl::StatusOr<UnmappedBoxRun> DriveAroundUnmappedBox(LocalPlanner* planner,
                                                      int max_steps) {
  const OccupancyGrid known = MakeEmptyGrid(100, 60, 0.1, true);
  OccupancyGrid truth = known;
  AddBox(4.5, 2.6, 5.3, 3.4, &truth);
  ASSIGN_OR_RETURN(PlannerScene scene,
                   MakeScene(known, {1.5, 3.0, 0.0}, {8.5, 3.0, 0.0}));
  UnmappedBoxRun run;
  run.min_clearance_m = 1e9;
  for (; run.steps < max_steps && Distance(scene.pose, scene.goal) > 0.3;
       ++run.steps) {
    scene.scan = CastScan(truth, {}, scene.pose, 360, 3.5);
    ASSIGN_OR_RETURN(LocalPlanResult result, planner->Plan(scene.Input()));
    scene.Step(result.command, 0.1);
    // Distance to the box's cells (0.05 m half-cells) from the footprint.
    const double dx = std::max({4.45 - scene.pose.x, 0.0, scene.pose.x - 5.35});
    const double dy = std::max({2.55 - scene.pose.y, 0.0, scene.pose.y - 3.45});
    run.min_clearance_m = std::min(run.min_clearance_m, std::hypot(dx, dy) - 0.3);
  }
  run.goal_distance_m = Distance(scene.pose, scene.goal);
  run.final_pose = scene.pose;
  return run;
}

namespace {

// Drives `planner` closed loop in an empty room of `cells_x` x `cells_y`
// 0.1 m cells with one pedestrian, until within 0.3 m of the goal or
// max_steps.
absl::StatusOr<OvertakingRun> DriveWithPedestrian(LocalPlanner* planner, int cells_x,
                                                  int cells_y, const Pose2& start,
                                                  const Pose2& goal,
                                                  const DynamicObstacle& person,
                                                  int max_steps) {
  ASSIGN_OR_RETURN(PlannerScene scene,
                   MakeScene(MakeEmptyGrid(cells_x, cells_y, 0.1, true), start, goal));
  scene.obstacles = {person};
  scene.Rescan();
  OvertakingRun run;
  run.min_clearance_m = 1e9;
  for (; run.steps < max_steps && Distance(scene.pose, scene.goal) > 0.3;
       ++run.steps) {
    ASSIGN_OR_RETURN(LocalPlanResult result, planner->Plan(scene.Input()));
    run.evasive_calls += result.termination == PlanTermination::kEvasive;
    scene.Step(result.command, 0.1);
    const DynamicObstacle& o = scene.obstacles[0];
    run.min_clearance_m = std::min(
        run.min_clearance_m, (o.position - scene.pose.position()).norm() - o.radius - 0.3);
  }
  run.goal_distance_m = Distance(scene.pose, scene.goal);
  return run;
}

}  // namespace

absl::StatusOr<OvertakingRun> OvertakenByPedestrian(LocalPlanner* planner,
                                                    int max_steps) {
  return DriveWithPedestrian(planner, 160, 60, {5.0, 3.0, 0.0}, {14.0, 3.0, 0.0},
                             {{0.8, 3.0}, {1.0, 0.0}, 0.3}, max_steps);
}

absl::StatusOr<OvertakingRun> CrossedByPedestrian(LocalPlanner* planner, int max_steps) {
  return DriveWithPedestrian(planner, 160, 120, {3.0, 6.0, 0.0}, {12.0, 6.0, 0.0},
                             {{4.5, 1.0}, {0.0, 1.0}, 0.3}, max_steps);
}

}  // namespace test_support
}  // namespace aio
