#pragma once
// Evasion: what a model-based planner (TEB, MPC) commands when a dynamic
// obstacle is coming at the robot — when it found no admissible plan, or
// when its plan passes too close to a predicted pedestrian.
//
// Contract: the candidates are a grid of constant (v, w) commands and
// turn-then-go manoeuvres (turn towards one of heading_samples headings,
// then drive), each reached at the robot's acceleration limits and rolled
// out over config.horizon_s; each is scored by the smallest footprint
// clearance along its rollout, from the static points and the dynamic
// obstacles' constant-velocity predictions (LocalObstacleSet::Clearance).
// The command returned is the first command of the best candidate; called
// again at the next control step, the choice recedes with the horizon.
// Deterministic; no allocation beyond the result.

#include <optional>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

#include "core/geometry.h"
#include "core/robot_model.h"
#include "planning/local/common/evasion_config.pb.h"
#include "planning/local/common/local_obstacles.h"

namespace aio {

struct Evasion {
  Twist command;
  double clearance_m = 0.0;           // worst clearance along its rollout
  double standing_clearance_m = 0.0;  // the same for standing still
};

// No admissible plan. nullopt when evasion is disabled, there are no
// dynamic obstacles, or standing still keeps at least
// config.trigger_clearance_m from every dynamic obstacle over the horizon
// (the caller then stops, as the original planners do); otherwise the best
// candidate — standing still when nothing does better.
std::optional<Evasion> EvasiveCommand(const Pose2& pose, const Twist& velocity,
                                      const RobotModel& robot,
                                      const LocalObstacleSet& obstacles,
                                      const planning::EvasionConfig& config);

// The planner found an admissible plan whose command is `planned`.
// nullopt — keep it — when evasion or guard_plan is disabled, or holding
// `planned` over the horizon keeps at least guard_clearance_m from every
// predicted dynamic obstacle moving at guard_min_obstacle_speed_mps or
// more, or no candidate (nor standing still) keeps more clearance than
// holding `planned` does; otherwise the best of those.
// Holding the command rather than trusting the plan: a receding-horizon
// plan that dodges "later" can postpone the dodge at every call.
std::optional<Evasion> GuardCommand(const Pose2& pose, const Twist& velocity,
                                    const RobotModel& robot,
                                    const LocalObstacleSet& obstacles,
                                    const planning::EvasionConfig& config,
                                    const Twist& planned);

// Sets the dynamic-obstacle prediction fields of `options` from `config`.
void SetPredictionOptions(const planning::EvasionConfig& config,
                          LocalObstacleSet::Options* options);

// InvalidArgument "<planner>.evasion.<field> = <value>: must be <rule>"
// for a bad config (planning/local/config_check.h format), else OK.
absl::Status CheckEvasionConfig(absl::string_view planner,
                                const planning::EvasionConfig& config);

}  // namespace aio
