#pragma once
// The RLCA safety policy (RlcaSafetyConfig in rlca_config.proto): a
// hand-coded layer between the learned policy and the robot, used by the
// deployed RLCA planner and, when ActionSpec.safety is set, in training.
//
// Contract: only beams within sector_half_angle_rad of the direction of
// travel (forward for command.v >= 0, backward for v < 0) count; their
// nearest range minus the robot radius is the clearance c.
//   c >= slow_down_clearance_m          -> command unchanged
//   stop < c < slow_down                -> v scaled by (c - stop) / (slow -
//   stop) c <= stop_clearance_m               -> v = 0; moving forward, the
//   robot
//       also turns away from the nearest beam at >= rotate_speed_radps
//       (the policy's own turn is kept when it already turns away faster).
// Disabled config or no beam in the sector: command unchanged. Torch-free,
// simulator-free, pure.

#include "absl/status/status.h"
#include "absl/strings/string_view.h"
#include "core/geometry.h"
#include "core/robot_model.h"
#include "core/scan.h"
#include "learning/planners/rlca/rlca_config.pb.h"

namespace aio {

// InvalidArgument naming `field` (e.g. "rlca.safety") and the bad value:
// needs 0 <= stop < slow_down, 0 < sector_half_angle <= pi, rotate >= 0.
absl::Status ValidateRlcaSafety(const learning::RlcaSafetyConfig& config,
                                absl::string_view field);

struct SafetyResult {
  Twist command;
  double clearance_m = 0.0;  // +inf when no beam is in the sector
  bool slowed = false;       // v was scaled down
  bool blocked = false;      // c <= stop_clearance_m
};

SafetyResult ApplyRlcaSafety(const learning::RlcaSafetyConfig& config,
                             const Scan& scan, const RobotModel& robot,
                             const Twist& command);

}  // namespace aio
