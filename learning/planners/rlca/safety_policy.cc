#include "learning/planners/rlca/safety_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace aio {

absl::Status ValidateRlcaSafety(const learning::RlcaSafetyConfig& c,
                                absl::string_view field) {
  if (!(c.stop_clearance_m() >= 0.0) ||
      !(c.slow_down_clearance_m() > c.stop_clearance_m())) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": stop_clearance_m = ", c.stop_clearance_m(),
                     ", slow_down_clearance_m = ", c.slow_down_clearance_m(),
                     ": need 0 <= stop < slow_down"));
  }
  if (!(c.sector_half_angle_rad() > 0.0 && c.sector_half_angle_rad() <= M_PI)) {
    return absl::InvalidArgumentError(absl::StrCat(
        field, ".sector_half_angle_rad = ", c.sector_half_angle_rad(),
        ": must be in (0, pi]"));
  }
  if (!(c.rotate_speed_radps() >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ".rotate_speed_radps = ", c.rotate_speed_radps(),
                     ": must be >= 0"));
  }
  return absl::OkStatus();
}

SafetyResult ApplyRlcaSafety(const learning::RlcaSafetyConfig& c,
                             const Scan& scan, const RobotModel& robot,
                             const Twist& command) {
  SafetyResult r;
  r.command = command;
  r.clearance_m = std::numeric_limits<double>::infinity();
  if (!c.enabled()) return r;
  const bool forward = command.v >= 0.0;
  const double heading = forward ? 0.0 : M_PI;
  double nearest = std::numeric_limits<double>::infinity(), nearest_angle = 0;
  for (int i = 0; i < scan.size(); ++i) {
    const double a = WrapAngle(scan.angle(i) - heading);
    if (std::abs(a) > c.sector_half_angle_rad() || scan.ranges[i] >= nearest)
      continue;
    nearest = scan.ranges[i];
    nearest_angle = a;
  }
  if (!std::isfinite(nearest)) return r;
  r.clearance_m = nearest - robot.radius_m;
  const double slow = c.slow_down_clearance_m(), stop = c.stop_clearance_m();
  if (r.clearance_m >= slow) return r;
  if (r.clearance_m > stop) {
    r.slowed = true;
    r.command.v = command.v * (r.clearance_m - stop) / (slow - stop);
    return r;
  }
  r.blocked = r.slowed = true;
  r.command.v = 0.0;
  if (forward) {
    // Nearest beam on the left (angle > 0): turn right, and vice versa.
    const double away = nearest_angle >= 0.0 ? -1.0 : 1.0;
    const double w = std::max(c.rotate_speed_radps(), away * command.w);
    r.command.w = away * std::min(w, robot.w_max_radps);
  }
  return r;
}

}  // namespace aio
