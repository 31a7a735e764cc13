#pragma once
// What a learned agent sees and how its action becomes a command — shared by
// the training environments and the deployed planners, so both build the
// observation the same way. Torch-free and simulator-free.
//
// Local-planner observation (ObservationSpec.kind LOCAL_PLANNER):
//   [scan (min-pooled to scan_beams) | subgoal rho, theta | last command
//    v, w (opt.) | velocity v, w (opt.) | goal rho, theta (opt.)]
// Switch observation (SWITCH):
//   [static scan | dynamic scan | goal rho, theta | subgoal rho, theta |
//    velocity v, w (opt.)]
// rho is clipped to max_goal_distance_m; theta is in the robot frame,
// wrapped to (-pi, pi]; scan ranges are clipped to the lidar range.

#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/robot_model.h"
#include "core/scan.h"
#include "learning/ppo/ppo_state.pb.h"
#include "learning/train_spec.pb.h"

namespace aio {

// InvalidArgument when scan_beams does not divide lidar_beams, or the kind
// is unspecified.
absl::StatusOr<learning::ObservationLayout> MakeObservationLayout(
    const learning::ObservationSpec& spec, int lidar_beams);

// (rho, theta) of `target` seen from `pose`.
void PolarTo(const Pose2& pose, const Vec2& target, double max_rho_m,
             float* out);

// Min-pools `scan` into `beams` values (beams divides scan.size()).
void PoolScan(const Scan& scan, int beams, float* out);

struct LocalObservationInput {
  const Scan* scan = nullptr;
  Pose2 pose;
  Vec2 subgoal = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  Twist last_command;
  Twist velocity;
};

// Writes ObservationSize(layout) floats.
void BuildLocalObservation(const learning::ObservationSpec& spec,
                           const learning::ObservationLayout& layout,
                           const RobotModel& robot,
                           const LocalObservationInput& in, float* out);

struct SwitchObservationInput {
  const Scan* static_scan = nullptr;
  const Scan* dynamic_scan = nullptr;
  Pose2 pose;
  Vec2 subgoal = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  Twist velocity;
};

void BuildSwitchObservation(const learning::ObservationSpec& spec,
                            const learning::ObservationLayout& layout,
                            const RobotModel& robot,
                            const SwitchObservationInput& in, float* out);

// Gaussian action (a0, a1) -> twist: each clipped to [-1, 1]; v = a0 v_max
// for a0 >= 0 and -a0 v_min (backwards) below; w = a1 w_max.
Twist ActionToTwist(const float* action, const RobotModel& robot);

}  // namespace aio
