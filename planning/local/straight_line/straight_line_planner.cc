#include "planning/local/straight_line/straight_line_planner.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "planning/local/local_planner_registry.h"

namespace aio {

absl::StatusOr<std::unique_ptr<LocalPlanner>> StraightLinePlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const auto& c = config.straight_line();
  if (!(c.heading_gain() > 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "straight_line.heading_gain = ", c.heading_gain(), ": must be > 0"));
  }
  if (!(c.max_heading_error_rad() > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("straight_line.max_heading_error_rad = ",
                     c.max_heading_error_rad(), ": must be > 0"));
  }
  return std::unique_ptr<LocalPlanner>(
      new StraightLinePlanner(LocalPlannerLabel(config), robot, c));
}

LocalPlanResult StraightLinePlanner::DoPlan(const LocalPlanInput& input) {
  const double dx = input.subgoal.x - input.pose.x;
  const double dy = input.subgoal.y - input.pose.y;
  const double heading_error = WrapAngle(std::atan2(dy, dx) - input.pose.theta);
  Twist cmd;
  cmd.w = std::clamp(config_.heading_gain() * heading_error,
                     -robot().w_max_radps, robot().w_max_radps);
  if (std::abs(heading_error) < config_.max_heading_error_rad()) {
    cmd.v = std::min(robot().v_max_mps, std::hypot(dx, dy));
  }
  LocalPlanResult result;
  result.command = cmd;
  result.trajectory = {input.pose, input.subgoal};
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kStraightLine, "straight_line",
                           &StraightLinePlanner::Create);

}  // namespace aio
