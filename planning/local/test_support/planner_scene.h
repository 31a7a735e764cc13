#pragma once
// Self-contained local-planner inputs for unit tests and benchmarks: a grid,
// its costmap, a ray-cast scan, moving discs and a global path, built without
// a simulator. PlannerScene owns everything a LocalPlanInput points at and
// can step itself forward (unicycle robot, constant-velocity discs that
// bounce off walls) for closed-loop tests.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"
#include "core/scan.h"
#include "perception/costmap.h"
#include "planning/local/local_planner.h"

namespace aio {
namespace test_support {

// A free width x height grid, optionally with a one-cell wall border.
OccupancyGrid MakeEmptyGrid(int width, int height, double resolution_m,
                            bool walls_on_border);
// Marks every cell whose centre lies in [x0, x1] x [y0, y1] occupied.
void AddBox(double x0, double y0, double x1, double y1, OccupancyGrid* grid);

// Casts `num_beams` beams over 360 degrees (angle_min -pi, robot frame) from
// `pose` against occupied cells (exact cell traversal) and discs.
Scan CastScan(const OccupancyGrid& grid,
              const std::vector<DynamicObstacle>& discs, const Pose2& pose,
              int num_beams, double range_max_m);

// Exact unicycle motion (an arc) over dt_s.
Pose2 IntegrateUnicycle(const Pose2& pose, const Twist& twist, double dt_s);

// Straight path from `from` to `to`, one pose every `spacing_m`, headings
// along the line.
Path2 StraightPath(const Pose2& from, const Pose2& to, double spacing_m);

// Two people of radius 0.3 walking head-on at 1 m/s along y = `y`: one
// from (3, y) towards +x, the other from (7, y + offset_m) towards -x (they
// meet at x = 5 after 2 s).
std::vector<DynamicObstacle> WalkersHeadOn(double y, double offset_m);

// Whether two planned trajectories are the same poses (within 1e-9 m).
bool SameTrajectory(const std::vector<Pose2>& a, const std::vector<Pose2>& b);

struct PlannerScene {
  OccupancyGrid grid;
  std::optional<Costmap> costmap;
  Scan scan;
  Path2 path;
  std::vector<DynamicObstacle> obstacles;
  Pose2 pose;
  Twist velocity;
  Pose2 subgoal;
  Pose2 goal;
  double time_s = 0.0;
  int scan_beams = 360;
  double scan_range_m = 3.5;
  double subgoal_lookahead_m = 3.5;  // 0: keep `subgoal` fixed

  // Points into this scene; valid while the scene lives and is not moved.
  LocalPlanInput Input() const;
  // Re-casts the scan from the current pose and obstacles.
  void Rescan();
  // Places the subgoal `subgoal_lookahead_m` along `path` ahead of the
  // robot's projection (the goal when the path is shorter).
  void UpdateSubgoal();
  // Applies `command` for dt_s (velocity := command), moves the discs
  // (reflecting them off lethal cells), advances time, updates the subgoal
  // and re-casts the scan.
  void Step(const Twist& command, double dt_s);
};

// Builds a scene on `grid` with a straight global path from `pose` to
// `goal`. InvalidArgument from the costmap for an inconsistent grid.
absl::StatusOr<PlannerScene> MakeScene(const OccupancyGrid& grid,
                                       const Pose2& pose, const Pose2& goal);

// The "obstacle seen only in the scan" check: a 10 x 6 m room whose map
// lacks the 0.8 m box sitting across the straight path from (1.5, 3) to
// (8.5, 3). Drives `planner` in closed loop (0.1 s steps, the scan cast
// against the true room) until within 0.3 m of the goal or max_steps.
struct UnmappedBoxRun {
  double goal_distance_m = 0.0;  // at the end
  double min_clearance_m = 0.0;  // footprint (r 0.3) to the box, smallest
  int steps = 0;
  Pose2 final_pose;
};
absl::StatusOr<UnmappedBoxRun> DriveAroundUnmappedBox(LocalPlanner* planner,
                                                      int max_steps = 600);

// The "pedestrian from behind" check: a 16 x 6 m room, the robot driving
// the straight path from (5, 3) to (14, 3) while a pedestrian (r 0.3 m)
// walks the same line from (0.8, 3) at 1 m/s, more than three times the
// robot's top speed, ignoring the robot. Closed loop, 0.1 s steps, until
// within 0.3 m of the goal or max_steps.
struct OvertakingRun {
  double goal_distance_m = 0.0;  // at the end
  double min_clearance_m = 0.0;  // footprint to the pedestrian, smallest
  int evasive_calls = 0;         // termination kEvasive
  int steps = 0;
};
absl::StatusOr<OvertakingRun> OvertakenByPedestrian(LocalPlanner* planner,
                                                    int max_steps = 600);

// The "pedestrian crossing the way" check: a 16 x 12 m room, the robot
// driving the straight path from (3, 6) to (12, 6) while a pedestrian
// (r 0.3 m) walks across it at 1 m/s from (4.5, 1), ignoring the robot:
// at full speed the two meet at (4.5, 6) after 5 s. The same loop.
absl::StatusOr<OvertakingRun> CrossedByPedestrian(LocalPlanner* planner, int max_steps = 600);

struct BenchmarkSceneOptions {
  // ROS map (YAML + PNG); empty = a synthetic 101x101 corridor grid.
  std::string map_yaml = "data/arena_eval/maps/eval_indoor/map.yaml";
  int num_obstacles = 20;
  double obstacle_speed_mps = 0.3;
  // Discs are placed in free space within this distance of the robot but
  // not closer than min_spawn_dist_m.
  double spawn_radius_m = 4.0;
  double min_spawn_dist_m = 1.0;
  uint32_t seed = 1;
};

// The benchmark input: eval_indoor (or the corridor grid), the robot at the
// scenario start (3.66, 3.1) heading north along a free corridor to a goal
// 8 m ahead, a 360-beam 3.5 m scan and `num_obstacles` moving discs of
// radius 0.2-0.3 m. Deterministic for a given seed.
absl::StatusOr<PlannerScene> MakeBenchmarkScene(
    const BenchmarkSceneOptions& options);

}  // namespace test_support
}  // namespace aio
