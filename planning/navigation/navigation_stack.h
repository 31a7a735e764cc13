#pragma once
// The hierarchical navigation loop above the local planner, shared by the
// evaluation runner and the training environments:
//   true pose -> Localizer -> static scan (from the known map), dynamic scan
//   (sensor vs static) -> global plan (replanned every replan_period_s) ->
//   subgoal (look-ahead on the path) -> LocalPlanInput. With
//   global_planner.blockage the global planner plans on the static map plus
//   the persistent blockages the dynamic scan has shown (blockage_memory.h).
//   With global_planner.recovery a robot that has not moved
//   stuck_distance_m in stuck_window_s closes the path just ahead of it for
//   the global planner, which then plans round (RecoveryConfig). With
//   global_planner.give_way the local planner is led into a niche or side
//   room while people come head-on through a narrow passage, and waits
//   there until they are by (give_way.h); with global_planner.door_wait to
//   a spot beside a door while people are about to use it (door_wait.h);
//   with global_planner.space_time along a way planned round where the
//   people will be (space_time.h) -- the first of the three that leads wins.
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
#include "planning/global/subgoal_sampler.h"
#include "planning/local/local_planner.h"
#include "planning/navigation/blockage_memory.h"
#include "planning/navigation/door_wait.h"
#include "planning/navigation/give_way.h"
#include "planning/navigation/space_time.h"

namespace aio {

struct NavigationFrame {
  Pose2 localized_pose;
  Scan static_scan;   // rays against the known map from localized_pose
  Scan dynamic_scan;  // sensor where it differs from static, else max + 1
  double min_dynamic_range_m = 0.0;  // nearest dynamic beam
  bool has_path = false;
  bool replanned = false;  // the global plan was recomputed this update
  bool giving_way = false;  // input leads to a refuge, not along the plan
  bool waiting_at_door = false;  // input leads to a spot beside a door
  bool space_time = false;  // input leads along a way planned round the people
  double global_plan_ms = 0.0;  // time of this update's replan, if any
  double perception_ms = 0.0;   // localization + static + dynamic scan
  LocalPlanInput input;
};

// Checks a RecoveryConfig; InvalidArgument names the field and value.
absl::Status CheckRecoveryConfig(const planning::RecoveryConfig& config);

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
    stuck_ = other.stuck_;
    give_way_ = other.give_way_;
    door_wait_ = other.door_wait_;
    space_time_ = other.space_time_;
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
  // Times this episode the stuck recovery closed a passage.
  int num_recoveries() const { return stuck_.recoveries; }
  // Times this episode the robot gave way to oncoming people (null config: 0).
  int num_give_ways() const { return give_way_ ? give_way_->num_give_ways() : 0; }
  const GiveWay* give_way() const { return give_way_ ? &*give_way_ : nullptr; }
  // Times this episode the robot waited beside a door (null config: 0).
  int num_door_waits() const { return door_wait_ ? door_wait_->num_waits() : 0; }
  const DoorWait* door_wait() const { return door_wait_ ? &*door_wait_ : nullptr; }
  const SpaceTime* space_time() const { return space_time_ ? &*space_time_ : nullptr; }

 private:
  NavigationStack(const Costmap* costmap, StaticScanRenderer renderer,
                  DynamicScan dynamic, Localizer localizer,
                  GlobalPlanScheduler scheduler,
                  std::optional<BlockageMemory> blockage,
                  std::optional<planning::RecoveryConfig> recovery,
                  std::optional<SubgoalSampler> ahead,
                  std::optional<GiveWay> give_way,
                  std::optional<DoorWait> door_wait,
                  std::optional<SpaceTime> space_time)
      : costmap_(costmap),
        renderer_(std::move(renderer)),
        dynamic_(std::move(dynamic)),
        localizer_(std::move(localizer)),
        scheduler_(std::move(scheduler)),
        blockage_(std::move(blockage)),
        recovery_(std::move(recovery)),
        ahead_(std::move(ahead)),
        give_way_(std::move(give_way)),
        door_wait_(std::move(door_wait)),
        space_time_(std::move(space_time)) {}

  // The stuck recovery's watch: where the robot was when the window began.
  struct StuckWatch {
    bool started = false;
    Vec2 anchor = Vec2::Zero();
    double anchor_s = 0.0;
    int recoveries = 0;
    bool check_next_plan = false;  // a disc was added: does a path remain?
  };
  void WatchForStuck(double time_s, const Pose2& pose);

  const Costmap* costmap_;
  StaticScanRenderer renderer_;
  DynamicScan dynamic_;
  Localizer localizer_;
  GlobalPlanScheduler scheduler_;
  std::optional<BlockageMemory> blockage_;
  std::optional<planning::RecoveryConfig> recovery_;
  std::optional<SubgoalSampler> ahead_;  // block_ahead_m along the path
  std::optional<GiveWay> give_way_;
  std::optional<DoorWait> door_wait_;
  std::optional<SpaceTime> space_time_;
  StuckWatch stuck_;
  Pose2 goal_;
  Scan sensor_copy_;
  std::vector<DynamicObstacle> obstacles_;
  NavigationFrame frame_;
};

}  // namespace aio
