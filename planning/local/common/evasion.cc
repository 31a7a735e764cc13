#include "planning/local/common/evasion.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_cat.h"
#include "planning/local/config_check.h"

namespace aio {
namespace {

double Approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

// Worst clearance of the rollout of `command` from `pose`; stops early
// once it cannot beat `floor`.
double RolloutClearance(Pose2 pose, Twist velocity, const Twist& command,
                        const RobotModel& robot, const LocalObstacleSet& obs,
                        const planning::EvasionConfig& config, double floor) {
  const double dt = config.step_s();
  const int steps = std::max(1, static_cast<int>(config.horizon_s() / dt + 0.5));
  double worst = obs.Clearance(pose.position(), 0.0, robot.radius_m,
                               config.horizon_s());
  for (int k = 1; k <= steps && worst > floor; ++k) {
    velocity.v = Approach(velocity.v, command.v, robot.acc_lin_mps2 * dt);
    velocity.w = Approach(velocity.w, command.w, robot.acc_ang_radps2 * dt);
    pose.theta = WrapAngle(pose.theta + velocity.w * dt);
    pose.x += velocity.v * dt * std::cos(pose.theta);
    pose.y += velocity.v * dt * std::sin(pose.theta);
    worst = std::min(worst, obs.Clearance(pose.position(), k * dt,
                                          robot.radius_m, config.horizon_s()));
  }
  return worst;
}

}  // namespace

std::optional<Evasion> EvasiveCommand(const Pose2& pose, const Twist& velocity,
                                      const RobotModel& robot,
                                      const LocalObstacleSet& obstacles,
                                      const planning::EvasionConfig& config) {
  if (!config.enabled() || obstacles.dynamic().empty()) return std::nullopt;
  const double lowest = -1e9;
  Evasion best;
  best.standing_clearance_m = RolloutClearance(pose, velocity, Twist{}, robot,
                                               obstacles, config, lowest);
  if (best.standing_clearance_m >= config.trigger_clearance_m()) {
    return std::nullopt;
  }
  best.clearance_m = best.standing_clearance_m;
  const int nv = config.linear_samples(), nw = config.angular_samples();
  for (int i = 0; i < nv; ++i) {
    const double fv = nv > 1 ? static_cast<double>(i) / (nv - 1) : 1.0;
    const double v = robot.v_min_mps + fv * (robot.v_max_mps - robot.v_min_mps);
    for (int j = 0; j < nw; ++j) {
      const double fw = nw > 1 ? static_cast<double>(j) / (nw - 1) : 0.5;
      const Twist cmd{v, (2.0 * fw - 1.0) * robot.w_max_radps};
      const double c = RolloutClearance(pose, velocity, cmd, robot, obstacles,
                                        config, best.clearance_m);
      if (c > best.clearance_m + 1e-6) {
        best.clearance_m = c;
        best.command = cmd;
      }
    }
  }
  return best;
}

absl::Status CheckEvasionConfig(absl::string_view planner,
                                const planning::EvasionConfig& c) {
  const std::string section = absl::StrCat(planner, ".evasion");
  const absl::Status checks[] = {
      CheckConfigField(section, c.horizon_s() > 0.0, "horizon_s",
                       c.horizon_s(), "> 0"),
      CheckConfigField(section, c.step_s() > 0.0 && c.step_s() <= c.horizon_s(),
                       "step_s", c.step_s(), "in (0, horizon_s]"),
      CheckConfigField(section, c.linear_samples() >= 1, "linear_samples",
                       c.linear_samples(), ">= 1"),
      CheckConfigField(section, c.angular_samples() >= 1, "angular_samples",
                       c.angular_samples(), ">= 1"),
  };
  return FirstError(checks);
}

}  // namespace aio
