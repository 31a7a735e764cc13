#include "planning/navigation/navigation_stack.h"

#include <algorithm>
#include <chrono>

#include "core/status_macros.h"

namespace aio {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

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
    blockage.emplace(global_planner.blockage(), costmap, perception);
  }
  return std::unique_ptr<NavigationStack>(new NavigationStack(
      costmap, std::move(renderer), std::move(dynamic), std::move(localizer),
      std::move(scheduler), std::move(blockage)));
}

void NavigationStack::Reset(const Pose2& goal, uint64_t seed) {
  goal_ = goal;
  localizer_.Reseed(seed);
  scheduler_.Reset();
  if (blockage_) blockage_->Reset(goal.position());
  frame_ = NavigationFrame();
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
  scheduler_.Update(time_s, blockage_ ? blockage_->costmap() : *costmap_,
                    f.localized_pose, goal_);
  f.replanned = scheduler_.num_plans() != plans_before;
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
  return f;
}

}  // namespace aio
