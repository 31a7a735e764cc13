#include "planning/local/local_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace aio {
namespace {

bool Finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

// A range a lidar driver may deliver that is no distance: NaN (invalid
// return), +-inf (no return), negative.
bool BadRange(float r) { return !(r >= 0.0f) || std::isinf(r); }

// `scan` with every bad range replaced by "no return" (range_max); null
// when the scan has none (the common case: no copy).
std::unique_ptr<Scan> Sanitized(const Scan* scan) {
  if (scan == nullptr ||
      std::none_of(scan->ranges.begin(), scan->ranges.end(), BadRange)) {
    return nullptr;
  }
  auto clean = std::make_unique<Scan>(*scan);
  const float max = std::isfinite(scan->range_max_m) && scan->range_max_m > 0
                        ? static_cast<float>(scan->range_max_m)
                        : 0.0f;
  for (float& r : clean->ranges) {
    if (BadRange(r)) r = max;
  }
  return clean;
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
    case PlanTermination::kFiltered:
      return "filtered";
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
  // Scans with NaN, infinite or negative ranges reach DoPlan with those
  // beams as "no return", so that no planner divides by or sorts a NaN.
  const std::unique_ptr<Scan> scan = Sanitized(input.scan);
  const std::unique_ptr<Scan> static_scan = Sanitized(input.static_scan);
  const std::unique_ptr<Scan> dynamic_scan = Sanitized(input.dynamic_scan);
  const bool clean = scan == nullptr && static_scan == nullptr && dynamic_scan == nullptr;
  LocalPlanInput sanitized;
  if (!clean) {
    sanitized = input;
    if (scan) sanitized.scan = scan.get();
    if (static_scan) sanitized.static_scan = static_scan.get();
    if (dynamic_scan) sanitized.dynamic_scan = dynamic_scan.get();
  }
  ++calls_;
  const auto start = std::chrono::steady_clock::now();
  LocalPlanResult result = DoPlan(clean ? input : sanitized);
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
