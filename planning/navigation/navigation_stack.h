#pragma once
// The hierarchical navigation loop above the local planner, shared by the
// evaluation runner and the training environments:
//   true pose -> Localizer -> static scan (from the known map), dynamic scan
//   (sensor vs static) -> global plan (replanned every replan_period_s) ->
//   subgoal (look-ahead on the path) -> LocalPlanInput. With
//   global_planner.blockage the global planner plans on the static map plus
//   the persistent blockages the dynamic scan has shown (blockage_memory.h).
// No simulator here: callers pass the sensor scan, pose and velocity.
//
// Update() returns a frame whose LocalPlanInput points into this object; it
// stays valid until the next Update() or Reset().

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/scan.h"
#include "perception/costmap.h"
#include "perception/dynamic_scan.h"
#include "perception/localizer.h"
#include "perception/perception_config.pb.h"
#include "perception/static_scan_renderer.h"
#include "planning/global/global_plan_scheduler.h"
#include "planning/global/global_planner_config.pb.h"
#include "planning/local/local_planner.h"
#include "planning/navigation/blockage_memory.h"

namespace aio {

struct NavigationFrame {
  Pose2 localized_pose;
  Scan static_scan;   // rays against the known map from localized_pose
  Scan dynamic_scan;  // sensor where it differs from static, else max + 1
  double min_dynamic_range_m = 0.0;  // nearest dynamic beam
  bool has_path = false;
  bool replanned = false;  // the global plan was recomputed this update
  double global_plan_ms = 0.0;  // time of this update's replan, if any
  double perception_ms = 0.0;   // localization + static + dynamic scan
  LocalPlanInput input;
};

class NavigationStack {
 public:
  // `costmap` is borrowed and must outlive the stack. InvalidArgument from
  // the component factories for bad configs.
  static absl::StatusOr<std::unique_ptr<NavigationStack>> Create(
      const Costmap* costmap, const perception::PerceptionConfig& perception,
      const planning::GlobalPlannerConfig& global_planner,
      const BeamLayout& beams, uint64_t seed);

  // New episode: forget the plan, set the goal, reseed localization noise.
  void Reset(const Pose2& goal, uint64_t seed);

  // Takes over `other`'s localization RNG, plan and goal (a look-ahead
  // copy of the loop); both must have been made from the same configs.
  void CopyStateFrom(const NavigationStack& other) {
    localizer_ = other.localizer_;
    scheduler_.CopyStateFrom(other.scheduler_);
    blockage_ = other.blockage_;
    goal_ = other.goal_;
  }

  // `obstacles` is copied into the frame (ground truth, for planners that
  // assume known agents).
  const NavigationFrame& Update(double time_s, const Pose2& true_pose,
                                const Twist& velocity, const Scan& sensor_scan,
                                const std::vector<DynamicObstacle>& obstacles);

  // The frame of the last Update().
  const NavigationFrame& frame() const { return frame_; }
  const Costmap& costmap() const { return *costmap_; }
  const GlobalPlanScheduler& scheduler() const { return scheduler_; }
  // Persistent blockages learned this episode (null when not configured).
  const BlockageMemory* blockage() const {
    return blockage_ ? &*blockage_ : nullptr;
  }
  const Pose2& goal() const { return goal_; }

 private:
  NavigationStack(const Costmap* costmap, StaticScanRenderer renderer,
                  DynamicScan dynamic, Localizer localizer,
                  GlobalPlanScheduler scheduler,
                  std::optional<BlockageMemory> blockage)
      : costmap_(costmap),
        renderer_(std::move(renderer)),
        dynamic_(std::move(dynamic)),
        localizer_(std::move(localizer)),
        scheduler_(std::move(scheduler)),
        blockage_(std::move(blockage)) {}

  const Costmap* costmap_;
  StaticScanRenderer renderer_;
  DynamicScan dynamic_;
  Localizer localizer_;
  GlobalPlanScheduler scheduler_;
  std::optional<BlockageMemory> blockage_;
  Pose2 goal_;
  Scan sensor_copy_;
  std::vector<DynamicObstacle> obstacles_;
  NavigationFrame frame_;
};

}  // namespace aio
