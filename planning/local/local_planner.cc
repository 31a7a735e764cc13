#include "planning/local/local_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace aio {
namespace {

bool Finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace

absl::string_view PlanTerminationName(PlanTermination t) {
  switch (t) {
    case PlanTermination::kOk:
      return "ok";
    case PlanTermination::kApproximate:
      return "approximate";
    case PlanTermination::kTimeout:
      return "timeout";
    case PlanTermination::kInfeasible:
      return "infeasible";
    case PlanTermination::kEvasive:
      return "evasive";
  }
  return "unknown";
}

absl::StatusOr<LocalPlanResult> LocalPlanner::Plan(const LocalPlanInput& input) {
  if (input.scan == nullptr || input.costmap == nullptr ||
      input.global_path == nullptr || input.obstacles == nullptr) {
    return absl::InvalidArgumentError(
        name_ + ": LocalPlanInput has a null scan, costmap, path or obstacles");
  }
  if (!Finite(input.pose) || !Finite(input.subgoal) || !Finite(input.goal) ||
      !std::isfinite(input.velocity.v) || !std::isfinite(input.velocity.w)) {
    return absl::InvalidArgumentError(name_ + ": non-finite pose or velocity");
  }
  ++calls_;
  const auto start = std::chrono::steady_clock::now();
  LocalPlanResult result = DoPlan(input);
  const auto end = std::chrono::steady_clock::now();
  result.solve_ms =
      std::chrono::duration<double, std::milli>(end - start).count();
  if (result.driven_by.empty()) result.driven_by = name_;
  return result;
}

Twist ClampToLimits(const Twist& command, const Twist& current,
                    const RobotModel& robot, double dt_s) {
  Twist out;
  const double dv = robot.acc_lin_mps2 * dt_s;
  const double dw = robot.acc_ang_radps2 * dt_s;
  out.v = std::clamp(command.v, current.v - dv, current.v + dv);
  out.w = std::clamp(command.w, current.w - dw, current.w + dw);
  out.v = std::clamp(out.v, robot.v_min_mps, robot.v_max_mps);
  out.w = std::clamp(out.w, -robot.w_max_radps, robot.w_max_radps);
  return out;
}

}  // namespace aio
