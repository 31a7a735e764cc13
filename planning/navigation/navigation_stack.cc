#include "planning/navigation/navigation_stack.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/status_macros.h"
#include "planning/navigation/field_checks.h"

namespace aio {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

absl::Status CheckRecoveryConfig(const planning::RecoveryConfig& c) {
  constexpr absl::string_view kPrefix = "global_planner.recovery.";
  if (absl::Status s = CheckFields(kPrefix, {{"stuck_window_s", c.stuck_window_s()},
                                             {"stuck_distance_m", c.stuck_distance_m()},
                                             {"block_radius_m", c.block_radius_m()},
                                             {"forget_s", c.forget_s()}});
      !s.ok()) {
    return s;
  }
  return CheckFields(kPrefix,
                     {{"block_ahead_m", c.block_ahead_m()},
                      {"goal_keep_clear_m", c.goal_keep_clear_m()},
                      {"max_per_episode", static_cast<double>(c.max_per_episode())}},
                     /*allow_zero=*/true);
}

absl::StatusOr<std::unique_ptr<NavigationStack>> NavigationStack::Create(
    const Costmap* costmap, const perception::PerceptionConfig& perception,
    const planning::GlobalPlannerConfig& global_planner,
    const BeamLayout& beams, uint64_t seed) {
  if (costmap == nullptr) {
    return absl::InvalidArgumentError("NavigationStack: null costmap");
  }
  ASSIGN_OR_RETURN(StaticScanRenderer renderer,
                   StaticScanRenderer::Create(costmap->grid(), beams, perception));
  ASSIGN_OR_RETURN(DynamicScan dynamic, DynamicScan::Create(perception));
  ASSIGN_OR_RETURN(Localizer localizer, Localizer::Create(perception, seed));
  ASSIGN_OR_RETURN(GlobalPlanScheduler scheduler,
                   GlobalPlanScheduler::Create(global_planner));
  std::optional<BlockageMemory> blockage;
  if (global_planner.has_blockage()) {
    RETURN_IF_ERROR(CheckBlockageConfig(global_planner.blockage()));
  }
  std::optional<planning::RecoveryConfig> recovery;
  std::optional<SubgoalSampler> ahead;
  if (global_planner.has_recovery()) {
    RETURN_IF_ERROR(CheckRecoveryConfig(global_planner.recovery()));
    recovery = global_planner.recovery();
    planning::GlobalPlannerConfig lookahead;
    lookahead.set_subgoal_lookahead_m(recovery->block_ahead_m());
    ASSIGN_OR_RETURN(SubgoalSampler sampler, SubgoalSampler::Create(lookahead));
    ahead = sampler;
  }
  if (global_planner.has_blockage() || recovery) {
    // Without `blockage` the memory only holds the recovery's discs.
    blockage.emplace(global_planner.blockage(), costmap, perception,
                     /*learn=*/global_planner.has_blockage());
  }
  std::optional<GiveWay> give_way;
  if (global_planner.has_give_way()) {
    ASSIGN_OR_RETURN(GiveWay g, GiveWay::Create(global_planner.give_way(), costmap));
    give_way = std::move(g);
  }
  std::optional<DoorWait> door_wait;
  if (global_planner.has_door_wait()) {
    ASSIGN_OR_RETURN(DoorWait d, DoorWait::Create(global_planner.door_wait(), costmap));
    door_wait = std::move(d);
  }
  std::optional<SpaceTime> space_time;
  if (global_planner.has_space_time()) {
    ASSIGN_OR_RETURN(SpaceTime st, SpaceTime::Create(global_planner.space_time(), costmap));
    space_time = std::move(st);
  }
  return std::unique_ptr<NavigationStack>(new NavigationStack(
      costmap, std::move(renderer), std::move(dynamic), std::move(localizer),
      std::move(scheduler), std::move(blockage), std::move(recovery),
      std::move(ahead), std::move(give_way), std::move(door_wait), std::move(space_time)));
}

void NavigationStack::Reset(const Pose2& goal, uint64_t seed) {
  goal_ = goal;
  localizer_.Reseed(seed);
  scheduler_.Reset();
  if (blockage_) blockage_->Reset(goal.position());
  stuck_ = StuckWatch();
  if (give_way_) give_way_->Reset();
  if (door_wait_) door_wait_->Reset();
  if (space_time_) space_time_->Reset();
  frame_ = NavigationFrame();
}

void NavigationStack::WatchForStuck(double time_s, const Pose2& pose) {
  const planning::RecoveryConfig& r = *recovery_;
  StuckWatch& w = stuck_;
  if (!w.started || time_s < w.anchor_s ||
      (pose.position() - w.anchor).norm() > r.stuck_distance_m()) {
    w.started = true;
    w.anchor = pose.position();
    w.anchor_s = time_s;
    return;
  }
  if (time_s - w.anchor_s < r.stuck_window_s()) return;
  w.anchor_s = time_s;  // the next window starts now
  if (w.recoveries >= r.max_per_episode() || !scheduler_.has_path()) return;
  const Vec2 goal = goal_.position();
  if ((pose.position() - goal).norm() <= r.goal_keep_clear_m()) return;
  const Vec2 ahead = ahead_->Sample(scheduler_.path(), pose, goal_).position();
  if ((ahead - goal).norm() <= r.goal_keep_clear_m()) return;
  blockage_->AddDisc(ahead, r.block_radius_m(), time_s + r.forget_s());
  ++w.recoveries;
  w.check_next_plan = true;
}

const NavigationFrame& NavigationStack::Update(
    double time_s, const Pose2& true_pose, const Twist& velocity,
    const Scan& sensor_scan, const std::vector<DynamicObstacle>& obstacles) {
  const auto start = std::chrono::steady_clock::now();
  NavigationFrame& f = frame_;
  f.localized_pose = localizer_.Localize(true_pose);
  renderer_.Render(f.localized_pose, &f.static_scan);
  if (!dynamic_.Compute(sensor_scan, f.static_scan, &f.dynamic_scan).ok()) {
    f.dynamic_scan = f.static_scan;  // layouts differ: a programmer bug upstream
  }
  f.min_dynamic_range_m = sensor_scan.range_max_m + 1.0;
  for (float r : f.dynamic_scan.ranges) {
    f.min_dynamic_range_m = std::min<double>(f.min_dynamic_range_m, r);
  }
  f.perception_ms = MsSince(start);

  const int plans_before = scheduler_.num_plans();
  if (blockage_) blockage_->Update(time_s, f.localized_pose, f.dynamic_scan);
  if (recovery_) {
    // Waiting in a refuge or beside a door (the last update did) is not
    // being stuck: the window starts again when the robot goes on.
    if (f.giving_way || f.waiting_at_door || f.space_time) {
      stuck_.started = false;
    } else {
      WatchForStuck(time_s, f.localized_pose);
    }
  }
  scheduler_.Update(time_s, blockage_ ? blockage_->costmap() : *costmap_,
                    f.localized_pose, goal_);
  f.replanned = scheduler_.num_plans() != plans_before;
  if (f.replanned && stuck_.check_next_plan) {
    stuck_.check_next_plan = false;
    // The disc left no way to the goal: open it again (the old path stays
    // until the next replan finds it again).
    if (!scheduler_.last_result().ok()) blockage_->DropNewestDisc();
  }
  f.global_plan_ms = f.replanned ? scheduler_.last_result().plan_ms : 0.0;
  f.has_path = scheduler_.has_path();

  sensor_copy_ = sensor_scan;
  obstacles_ = obstacles;
  f.input.time_s = time_s;
  f.input.pose = f.localized_pose;
  f.input.velocity = velocity;
  f.input.scan = &sensor_copy_;
  f.input.costmap = costmap_;
  f.input.global_path = &scheduler_.path();
  f.input.subgoal = scheduler_.Subgoal(f.localized_pose, goal_);
  f.input.goal = goal_;
  f.input.obstacles = &obstacles_;
  f.input.static_scan = &f.static_scan;
  f.input.dynamic_scan = &f.dynamic_scan;
  f.input.lookahead = nullptr;
  // The behaviours that may lead the local planner elsewhere than along
  // the plan, the first that does winning: giving way, waiting at a door,
  // the space-time way.
  f.giving_way = f.waiting_at_door = f.space_time = false;
  auto lead = [&](const Path2* way, bool* flag) {
    if (way == nullptr) return;
    f.input.global_path = way;
    f.input.subgoal = scheduler_.sampler().Sample(*way, f.localized_pose, way->back());
    *flag = true;
  };
  if (give_way_) {
    lead(give_way_->Update(time_s, f.localized_pose, scheduler_.path(), obstacles_),
         &f.giving_way);
  }
  if (door_wait_ && !f.giving_way) {
    lead(door_wait_->Update(time_s, f.localized_pose, scheduler_.path(), obstacles_),
         &f.waiting_at_door);
  }
  if (space_time_ && !f.giving_way && !f.waiting_at_door) {
    lead(space_time_->Update(time_s, f.localized_pose, scheduler_.path(), obstacles_), &f.space_time);
  }
  return f;
}

}  // namespace aio
