#include "planning/global/global_plan_scheduler.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"

namespace aio {
namespace {

// Slack for comparing sim times built from repeated additions of dt.
constexpr double kTimeSlackS = 1e-9;

}  // namespace

absl::StatusOr<GlobalPlanScheduler> GlobalPlanScheduler::Create(
    const planning::GlobalPlannerConfig& config) {
  if (!(config.replan_period_s() >= 0.0) ||
      !std::isfinite(config.replan_period_s())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "global_planner.replan_period_s = ", config.replan_period_s(),
        ": must be >= 0"));
  }
  if (!(config.no_path_retry_period_s() >= 0.0) ||
      !std::isfinite(config.no_path_retry_period_s())) {
    return absl::InvalidArgumentError(
        absl::StrCat("global_planner.no_path_retry_period_s = ",
                     config.no_path_retry_period_s(), ": must be >= 0"));
  }
  ASSIGN_OR_RETURN(std::unique_ptr<GlobalPlanner> planner,
                   GlobalPlanner::Create(config));
  ASSIGN_OR_RETURN(SubgoalSampler sampler, SubgoalSampler::Create(config));
  return GlobalPlanScheduler(std::move(planner), sampler,
                             config.replan_period_s(),
                             config.no_path_retry_period_s());
}

bool GlobalPlanScheduler::Due(double time_s, const Pose2& goal) const {
  if (!ran_ || time_s < last_run_s_) return true;
  if (goal.x != last_goal_.x || goal.y != last_goal_.y) return true;
  const double period = has_path() ? replan_period_s_ : retry_period_s_;
  return time_s - last_run_s_ >= period - kTimeSlackS;
}

bool GlobalPlanScheduler::Update(double time_s, const Costmap& costmap,
                                 const Pose2& robot, const Pose2& goal) {
  if (!Due(time_s, goal)) return false;
  if (ran_ && (goal.x != last_goal_.x || goal.y != last_goal_.y)) {
    path_.clear();
  }
  last_result_ = planner_->Plan(costmap, robot, goal);
  ran_ = true;
  last_run_s_ = time_s;
  last_goal_ = goal;
  ++num_plans_;
  if (last_result_.ok()) {
    path_ = last_result_.path;
  } else {
    ++num_failures_;
  }
  return true;
}

void GlobalPlanScheduler::Reset() {
  path_.clear();
  last_result_ = GlobalPlanResult();
  ran_ = false;
  last_run_s_ = 0.0;
  num_plans_ = 0;
  num_failures_ = 0;
}

}  // namespace aio
