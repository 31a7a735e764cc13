#pragma once
// Evasion: the fallback command of a model-based planner that found no
// admissible plan while a dynamic obstacle is coming at the robot.
//
// Contract: EvasiveCommand rolls out a grid of constant (v, w) commands
// (reached at the robot's acceleration limits) over config.horizon_s and
// scores each by the smallest footprint clearance along its rollout, from
// the static points and the dynamic obstacles' constant-velocity
// predictions (LocalObstacleSet::Clearance). It returns nullopt when
// standing still keeps at least config.trigger_clearance_m from every
// dynamic obstacle over the horizon (the caller then stops, as before),
// and otherwise the best-scoring command — standing still when nothing
// does better. Deterministic; no allocation beyond the result.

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

std::optional<Evasion> EvasiveCommand(const Pose2& pose, const Twist& velocity,
                                      const RobotModel& robot,
                                      const LocalObstacleSet& obstacles,
                                      const planning::EvasionConfig& config);

// InvalidArgument "<planner>.evasion.<field> = <value>: must be <rule>"
// for a bad config (planning/local/config_check.h format), else OK.
absl::Status CheckEvasionConfig(absl::string_view planner,
                                const planning::EvasionConfig& config);

}  // namespace aio
