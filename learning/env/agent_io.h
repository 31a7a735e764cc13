#pragma once
// What a learned agent sees and how its action becomes a command — shared by
// the training environments and the deployed planners, so both build the
// observation the same way. Torch-free and simulator-free.
//
// Local-planner observation (ObservationSpec.kind LOCAL_PLANNER):
//   [scan_history_frames scans (min-pooled to scan_beams, newest first; the
//    default is 1 = the current scan) | subgoal rho, theta | last command
//    v, w (opt.) | velocity v, w (opt.) | goal rho, theta (opt.) | radius,
//    preferred speed (opt.) | nearest_agents x AgentFeatures (opt.)]
// Agents: relative position and velocity in the robot frame, radius,
// distance minus both radii, presence flag; sorted by that distance,
// absent ones all zero.
// Switch observation (SWITCH): the vector form of the switch observation
// (planning/switch/switch_observation.h, built by the same code in training
// and in the switching planner):
//   [static scan | dynamic scan | goal rho, theta | subgoal rho, theta |
//    velocity v, w (opt.)]
// rho is clipped to max_goal_distance_m; theta is in the robot frame,
// wrapped to (-pi, pi]; scan ranges are clipped to the lidar range.

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/robot_model.h"
#include "core/scan.h"
#include "learning/ppo/ppo_state.pb.h"
#include "learning/train_spec.pb.h"
#include "planning/switch/switch_observation.h"

namespace aio {

// InvalidArgument when scan_beams does not divide lidar_beams, the kind
// is unspecified, or a history / agent field is out of range (or set for
// SWITCH).
absl::StatusOr<learning::ObservationLayout> MakeObservationLayout(
    const learning::ObservationSpec& spec, int lidar_beams);

// OK when `layout` (an exported model's) is what `spec` (its stored
// observation spec) yields for the model's pooled scan size; else
// InvalidArgument giving both. The learned planners call this on load.
absl::Status CheckModelLayout(const learning::ObservationSpec& spec,
                              const learning::ObservationLayout& layout);

// (rho, theta) of `target` seen from `pose`.
void PolarTo(const Pose2& pose, const Vec2& target, double max_rho_m,
             float* out);

// Min-pools `scan` into `beams` values (beams divides scan.size()).
void PoolScan(const Scan& scan, int beams, float* out);

// Floats per agent in the observation.
constexpr int kAgentFeatures = 7;

// The latest `frames` scans, each min-pooled to `beams`, newest first: the
// scan history of a stacked-scan observation, kept by the training
// environment and by the deployed planner alike.
class ScanHistory {
 public:
  ScanHistory(int frames, int beams);
  // Forget all scans (new episode).
  void Clear() { count_ = 0; }
  // Pools `scan` (beams() must divide its size) into the newest frame. The
  // first push after Clear() fills every frame: until K scans were seen the
  // oldest one stands in for the missing ones.
  void Push(const Scan& scan);
  bool empty() const { return count_ == 0; }
  int frames() const { return frames_; }
  int beams() const { return beams_; }
  // Frame k (0 = newest, k < frames()); requires !empty().
  const float* frame(int k) const;

 private:
  int frames_, beams_;
  int newest_ = 0;
  int64_t count_ = 0;
  std::vector<float> data_;  // ring buffer, frames x beams
};

// The n agents nearest to `pose` (by distance minus robot_radius_m and their
// radius), range-limited (range_m 0 = all), as n * kAgentFeatures floats in
// the robot frame; `velocity` is the robot's body twist.
void AgentFeatures(const Pose2& pose, const Twist& velocity,
                   double robot_radius_m,
                   const std::vector<DynamicObstacle>& agents, int n,
                   double range_m, float* out);

struct LocalObservationInput {
  const Scan* scan = nullptr;
  Pose2 pose;
  Vec2 subgoal = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  Twist last_command;
  Twist velocity;
  // scan_history_frames > 1: the history, with `scan` already pushed. Null
  // or empty: every frame is the current scan.
  const ScanHistory* scan_history = nullptr;
  // nearest_agents > 0: the known agents (world frame). Null: none.
  const std::vector<DynamicObstacle>* agents = nullptr;
};

// Writes ObservationSize(layout) floats.
void BuildLocalObservation(const learning::ObservationSpec& spec,
                           const learning::ObservationLayout& layout,
                           const RobotModel& robot,
                           const LocalObservationInput& in, float* out);


void BuildSwitchObservation(const learning::ObservationSpec& spec,
                            const learning::ObservationLayout& layout,
                            const RobotModel& robot,
                            const SwitchObservation& in, float* out);

// Gaussian action (a0, a1) -> twist: each clipped to [-1, 1]; v = a0 v_max
// for a0 >= 0 and -a0 v_min (backwards) below; w = a1 w_max.
Twist ActionToTwist(const float* action, const RobotModel& robot);

// The learned planners' predicted trajectory: `pose` then the unicycle
// under the constant `twist`, 0.1 s steps, round(horizon_s / 0.1) of them.
std::vector<Pose2> PredictConstantTwist(const Pose2& pose, const Twist& twist,
                                        double horizon_s);

}  // namespace aio
