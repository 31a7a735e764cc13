#pragma once
// The one interface of the global planners: grid A* and Dijkstra on the
// inflated costmap and OMPL's sampling-based planners in R^2.
//
// Contract:
//  - Built by GlobalPlanner::Create(config) from the config's `kind` oneof
//    (astar, dijkstra, ompl); InvalidArgument naming the field for a bad
//    config or when no kind is set. Create() is defined in the
//    //planning/global:global_planner target (which links every planner);
//    depend on that target, not on :global_planner_interface.
//  - Plan() checks its input and calls DoPlan(). Every failure is a
//    GlobalPlanResult status, never an error or an exception:
//      kInvalidStart  start not finite or outside the map, or in an
//                     occupied cell;
//      kInvalidGoal   goal not finite or outside the map, or occupied;
//      kNoPath        no collision-free path exists (or, for OMPL, an
//                     internal failure; see `detail`);
//      kTimeout       OMPL ran out of time without a solution.
//  - Lethal cells (Costmap::LethalCell) are forbidden, with one exception:
//    when the robot starts (or the goal lies) in the lethal band of a wall
//    but not in an occupied cell, the path first leaves the band by the
//    shortest way through non-occupied cells (an escape), then stays out.
//  - The path runs from the start position to the goal position in world
//    coordinates; each pose's theta is the direction of the segment that
//    leaves it (the last one repeats the previous heading).
//  - Not thread-safe: planners keep search buffers between calls. Use one
//    instance per thread.

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/geometry.h"
#include "perception/costmap.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

enum class GlobalPlanStatus {
  kOk,
  kNoPath,
  kInvalidStart,
  kInvalidGoal,
  kTimeout,
};

absl::string_view GlobalPlanStatusName(GlobalPlanStatus status);

struct GlobalPlanResult {
  Path2 path;  // world frame; empty unless status == kOk
  GlobalPlanStatus status = GlobalPlanStatus::kNoPath;
  // Grid planners: the search cost (metres, inflation-weighted) between
  // the start and goal cells. OMPL: the geometric path length (m).
  double cost = 0.0;
  double plan_ms = 0.0;  // wall time of the whole Plan() call
  std::string detail;    // why it failed, for logs; empty when kOk

  bool ok() const { return status == GlobalPlanStatus::kOk; }
};

class GlobalPlanner {
 public:
  static absl::StatusOr<std::unique_ptr<GlobalPlanner>> Create(
      const planning::GlobalPlannerConfig& config);

  virtual ~GlobalPlanner() = default;

  GlobalPlanResult Plan(const Costmap& costmap, const Pose2& start,
                        const Pose2& goal);

  // "astar", "dijkstra", "ompl_rrt_connect", "ompl_rrt_star", "ompl_prm".
  const std::string& name() const { return name_; }

 protected:
  explicit GlobalPlanner(std::string name) : name_(std::move(name)) {}

 private:
  // Start and goal are finite, inside the map and not in occupied cells.
  // DoPlan fills path, status, cost and detail.
  virtual GlobalPlanResult DoPlan(const Costmap& costmap, const Vec2& start,
                                  const Vec2& goal) = 0;

  std::string name_;
};

// Sets each pose's theta to the heading of the segment leaving it.
void AssignPathHeadings(Path2* path);

// Geometric length of a path (m).
double PathLength(const Path2& path);

}  // namespace aio
