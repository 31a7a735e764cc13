#include "learning/env/agent_io.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

float Clip1(float x) { return std::min(1.0f, std::max(-1.0f, x)); }

// Velocity normalized by the limits, so features are O(1) before the
// running normalizer sees them.
void PutTwist(const Twist& t, const RobotModel& robot, float* out) {
  out[0] = static_cast<float>(t.v / robot.v_max_mps);
  out[1] = static_cast<float>(t.w / robot.w_max_radps);
}

}  // namespace

absl::StatusOr<learning::ObservationLayout> MakeObservationLayout(
    const learning::ObservationSpec& spec, int lidar_beams) {
  const int beams = spec.scan_beams() == 0 ? lidar_beams : spec.scan_beams();
  if (beams <= 0 || lidar_beams % beams != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("observation.scan_beams = ", spec.scan_beams(),
                     ": must divide the lidar's ", lidar_beams, " beams"));
  }
  learning::ObservationLayout layout;
  switch (spec.kind()) {
    case learning::ObservationSpec::LOCAL_PLANNER:
      layout.add_scan_sizes(beams);
      layout.set_feature_size(2 + 2 * spec.include_last_action() +
                              2 * spec.include_velocity() +
                              2 * spec.include_goal());
      return layout;
    case learning::ObservationSpec::SWITCH:
      layout.add_scan_sizes(beams);
      layout.add_scan_sizes(beams);
      layout.set_feature_size(4 + 2 * spec.include_velocity());
      return layout;
    default:
      return absl::InvalidArgumentError("observation.kind must be set");
  }
}

void PolarTo(const Pose2& pose, const Vec2& target, double max_rho_m,
             float* out) {
  const double dx = target.x() - pose.x, dy = target.y() - pose.y;
  out[0] = static_cast<float>(std::min(std::hypot(dx, dy), max_rho_m));
  out[1] = static_cast<float>(WrapAngle(std::atan2(dy, dx) - pose.theta));
}

void PoolScan(const Scan& scan, int beams, float* out) {
  const int factor = scan.size() / beams;
  const float range_max = static_cast<float>(scan.range_max_m);
  for (int b = 0; b < beams; ++b) {
    float m = range_max;
    for (int k = 0; k < factor; ++k)
      m = std::min(m, scan.ranges[b * factor + k]);
    out[b] = std::max(0.0f, m);
  }
}

void BuildLocalObservation(const learning::ObservationSpec& spec,
                           const learning::ObservationLayout& layout,
                           const RobotModel& robot,
                           const LocalObservationInput& in, float* out) {
  const int beams = layout.scan_sizes(0);
  PoolScan(*in.scan, beams, out);
  float* f = out + beams;
  PolarTo(in.pose, in.subgoal, spec.max_goal_distance_m(), f);
  f += 2;
  if (spec.include_last_action()) PutTwist(in.last_command, robot, f), f += 2;
  if (spec.include_velocity()) PutTwist(in.velocity, robot, f), f += 2;
  if (spec.include_goal())
    PolarTo(in.pose, in.goal, spec.max_goal_distance_m(), f);
}

void BuildSwitchObservation(const learning::ObservationSpec& spec,
                            const learning::ObservationLayout& layout,
                            const RobotModel& robot,
                            const SwitchObservationInput& in, float* out) {
  const int beams = layout.scan_sizes(0);
  PoolScan(*in.static_scan, beams, out);
  // The dynamic scan's "nothing here" fill is beyond range_max: pooling
  // keeps the minimum, i.e. the nearest dynamic return.
  const int factor = in.dynamic_scan->size() / beams;
  for (int b = 0; b < beams; ++b) {
    float m = in.dynamic_scan->ranges[b * factor];
    for (int k = 1; k < factor; ++k)
      m = std::min(m, in.dynamic_scan->ranges[b * factor + k]);
    out[beams + b] = m;
  }
  float* f = out + 2 * beams;
  PolarTo(in.pose, in.goal, spec.max_goal_distance_m(), f);
  PolarTo(in.pose, in.subgoal, spec.max_goal_distance_m(), f + 2);
  if (spec.include_velocity()) PutTwist(in.velocity, robot, f + 4);
}

Twist ActionToTwist(const float* action, const RobotModel& robot) {
  const float a0 = Clip1(action[0]), a1 = Clip1(action[1]);
  Twist t;
  t.v = a0 >= 0 ? a0 * robot.v_max_mps : -a0 * robot.v_min_mps;
  t.w = a1 * robot.w_max_radps;
  return t;
}

}  // namespace aio
