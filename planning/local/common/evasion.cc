#include "planning/local/common/evasion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"
#include "planning/local/common/social_rollout.h"
#include "planning/local/config_check.h"

namespace aio {
namespace {

// Proportional heading gain of a turn-then-go candidate, (rad/s) / rad.
constexpr double kTurnGain = 3.0;
// A candidate must beat the plan it replaces by this much clearance.
constexpr double kGuardMarginM = 0.02;

double Approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

// One candidate: a constant command, or turn towards `heading` and drive
// at `speed` once within the drive tolerance.
struct Candidate {
  bool turn_then_go = false;
  Twist command;
  double heading = 0.0;
  double speed = 0.0;

  Twist CommandAt(const Pose2& pose, const RobotModel& robot,
                  const planning::EvasionConfig& config) const {
    if (!turn_then_go) return command;
    const double error = WrapAngle(heading - pose.theta);
    return Twist{std::abs(error) < config.drive_heading_tolerance_rad() ? speed : 0.0,
                 std::clamp(kTurnGain * error, -robot.w_max_radps, robot.w_max_radps)};
  }
};

// Worst clearance of the rollout of `candidate` from `pose`; stops early
// once it cannot beat `floor`. From everything (static points and
// dynamic obstacles), or with `moving_only` from the dynamic obstacles
// that move at least config.guard_min_obstacle_speed_mps alone (cheap: no
// static search).
double RolloutClearance(Pose2 pose, Twist velocity, const Candidate& candidate,
                        const RobotModel& robot, const LocalObstacleSet& obs,
                        const planning::EvasionConfig& config, double floor,
                        bool moving_only = false) {
  const double dt = config.step_s();
  const int steps = std::max(1, static_cast<int>(config.horizon_s() / dt + 0.5));
  const double r = robot.radius_m;
  // The static clearance changes by at most the distance driven, so it is
  // searched again only when that bound could lower the worst clearance:
  // the result equals min over steps of LocalObstacleSet::Clearance.
  double static_at_ref = 0.0, driven_since_ref = 0.0;
  bool have_ref = false;
  double worst = std::numeric_limits<double>::infinity();
  auto clearance = [&](double t) {
    const Vec2 q = pose.position();
    if (moving_only) {
      return obs.DynamicClearance(q, t, r,
                                  config.guard_min_obstacle_speed_mps());
    }
    const double dynamic = t > config.horizon_s()
                               ? std::numeric_limits<double>::infinity()
                               : obs.DynamicClearance(q, t, r);
    const double low = std::min(worst, dynamic);
    if (have_ref && static_at_ref - driven_since_ref >= low) return dynamic;
    static_at_ref = obs.StaticClearance(q, r);
    driven_since_ref = 0.0;
    have_ref = true;
    return std::min(static_at_ref, dynamic);
  };
  worst = clearance(0.0);
  for (int k = 1; k <= steps && worst > floor; ++k) {
    const Twist command = candidate.CommandAt(pose, robot, config);
    velocity.v = Approach(velocity.v, command.v, robot.acc_lin_mps2 * dt);
    velocity.w = Approach(velocity.w, command.w, robot.acc_ang_radps2 * dt);
    pose.theta = WrapAngle(pose.theta + velocity.w * dt);
    pose.x += velocity.v * dt * std::cos(pose.theta);
    pose.y += velocity.v * dt * std::sin(pose.theta);
    driven_since_ref += std::abs(velocity.v) * dt;
    worst = std::min(worst, clearance(k * dt));
  }
  return worst;
}

// The candidate with the largest worst clearance, if it beats `floor`
// (the score to beat); `best` keeps its command and clearance.
bool BestCandidate(const Pose2& pose, const Twist& velocity,
                   const RobotModel& robot, const LocalObstacleSet& obstacles,
                   const planning::EvasionConfig& config, double floor,
                   Evasion* best) {
  bool found = false;
  auto consider = [&](const Candidate& c) {
    const double clearance =
        RolloutClearance(pose, velocity, c, robot, obstacles, config, floor);
    if (clearance > floor) {
      floor = clearance + 1e-6;
      best->clearance_m = clearance;
      best->command = c.CommandAt(pose, robot, config);
      found = true;
    }
  };
  const int nv = config.linear_samples(), nw = config.angular_samples();
  for (int i = 0; i < nv; ++i) {
    const double fv = nv > 1 ? static_cast<double>(i) / (nv - 1) : 1.0;
    const double v = robot.v_min_mps + fv * (robot.v_max_mps - robot.v_min_mps);
    for (int j = 0; j < nw; ++j) {
      const double fw = nw > 1 ? static_cast<double>(j) / (nw - 1) : 0.5;
      Candidate c;
      c.command = Twist{v, (2.0 * fw - 1.0) * robot.w_max_radps};
      consider(c);
    }
  }
  const int nh = config.heading_samples();
  for (int h = 0; h < nh; ++h) {
    for (const double speed : {robot.v_max_mps, 0.5 * robot.v_max_mps}) {
      Candidate c;
      c.turn_then_go = true;
      c.heading = WrapAngle(pose.theta + 2.0 * M_PI * h / nh);
      c.speed = speed;
      consider(c);
    }
  }
  return found;
}

}  // namespace

std::optional<Evasion> EvasiveCommand(const Pose2& pose, const Twist& velocity,
                                      const RobotModel& robot,
                                      const LocalObstacleSet& obstacles,
                                      const planning::EvasionConfig& config) {
  if (!config.enabled() || obstacles.dynamic().empty()) return std::nullopt;
  Evasion best;
  best.standing_clearance_m = RolloutClearance(
      pose, velocity, Candidate{}, robot, obstacles, config, -1e9);
  if (best.standing_clearance_m >= config.trigger_clearance_m()) {
    return std::nullopt;
  }
  best.clearance_m = best.standing_clearance_m;
  BestCandidate(pose, velocity, robot, obstacles, config,
                best.standing_clearance_m + 1e-6, &best);
  return best;
}

std::optional<Evasion> GuardCommand(const Pose2& pose, const Twist& velocity,
                                    const RobotModel& robot,
                                    const LocalObstacleSet& obstacles,
                                    const planning::EvasionConfig& config,
                                    const Twist& planned) {
  if (!config.enabled() || !config.guard_plan() ||
      obstacles.dynamic().empty()) {
    return std::nullopt;
  }
  // Holding the planned command: its closest approach to a predicted
  // obstacle, and its worst clearance from everything.
  Candidate plan;
  plan.command = planned;
  const double moving =
      RolloutClearance(pose, velocity, plan, robot, obstacles, config,
                       config.guard_clearance_m(), /*moving_only=*/true);
  if (moving > config.guard_clearance_m()) return std::nullopt;
  const double overall =
      RolloutClearance(pose, velocity, plan, robot, obstacles, config, -1e9);
  Evasion best;
  best.standing_clearance_m = RolloutClearance(
      pose, velocity, Candidate{}, robot, obstacles, config, -1e9);
  double floor = overall + kGuardMarginM;
  bool found = false;
  if (best.standing_clearance_m > floor) {
    best.clearance_m = best.standing_clearance_m;
    floor = best.standing_clearance_m + 1e-6;
    found = true;
  }
  found |= BestCandidate(pose, velocity, robot, obstacles, config, floor, &best);
  if (!found) return std::nullopt;
  return best;
}

void SetPredictionOptions(const planning::EvasionConfig& config,
                          LocalObstacleSet::Options* options) {
  options->acceleration_horizon_s = config.prediction_acceleration_horizon_s();
  options->max_predicted_speed_mps = config.prediction_max_speed_mps();
  options->social.reset();
  if (config.has_social_prediction()) options->social = config.social_prediction();
  options->social_horizon_s = config.horizon_s();
  options->social_step_s = config.step_s();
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
      CheckConfigField(section, c.heading_samples() >= 0, "heading_samples",
                       c.heading_samples(), ">= 0"),
      CheckConfigField(section, c.guard_min_obstacle_speed_mps() >= 0.0,
                       "guard_min_obstacle_speed_mps",
                       c.guard_min_obstacle_speed_mps(), ">= 0"),
      CheckConfigField(section, c.drive_heading_tolerance_rad() > 0.0,
                       "drive_heading_tolerance_rad",
                       c.drive_heading_tolerance_rad(), "> 0"),
      CheckConfigField(section, c.prediction_acceleration_horizon_s() >= 0.0,
                       "prediction_acceleration_horizon_s",
                       c.prediction_acceleration_horizon_s(), ">= 0"),
      CheckConfigField(section, c.prediction_max_speed_mps() >= 0.0,
                       "prediction_max_speed_mps",
                       c.prediction_max_speed_mps(), ">= 0"),
  };
  if (absl::Status s = FirstError(checks); !s.ok()) return s;
  return CheckSocialPrediction(section, c.social_prediction());
}

}  // namespace aio
