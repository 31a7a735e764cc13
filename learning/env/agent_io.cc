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

// Limits of the history / agent fields (the network grows with both).
constexpr int kMaxScanFrames = 16;
constexpr int kMaxAgents = 64;

absl::Status ValidateLocalExtras(const learning::ObservationSpec& spec) {
  if (spec.scan_history_frames() < 0 ||
      spec.scan_history_frames() > kMaxScanFrames) {
    return absl::InvalidArgumentError(absl::StrCat(
        "observation.scan_history_frames = ", spec.scan_history_frames(),
        ": must be in [0, ", kMaxScanFrames, "]"));
  }
  if (spec.nearest_agents() < 0 || spec.nearest_agents() > kMaxAgents) {
    return absl::InvalidArgumentError(
        absl::StrCat("observation.nearest_agents = ", spec.nearest_agents(),
                     ": must be in [0, ", kMaxAgents, "]"));
  }
  if (!(spec.agent_range_m() >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("observation.agent_range_m = ", spec.agent_range_m(),
                     ": must be >= 0"));
  }
  return absl::OkStatus();
}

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
    case learning::ObservationSpec::LOCAL_PLANNER: {
      const absl::Status extras = ValidateLocalExtras(spec);
      if (!extras.ok()) return extras;
      for (int k = 0; k < spec.scan_history_frames(); ++k)
        layout.add_scan_sizes(beams);
      layout.set_feature_size(
          2 + 2 * spec.include_last_action() + 2 * spec.include_velocity() +
          2 * spec.include_goal() + 2 * spec.include_robot_shape() +
          kAgentFeatures * spec.nearest_agents());
      return layout;
    }
    case learning::ObservationSpec::SWITCH:
      if (spec.scan_history_frames() != 1 || spec.nearest_agents() != 0 ||
          spec.include_robot_shape()) {
        return absl::InvalidArgumentError(
            "observation: scan_history_frames, nearest_agents and "
            "include_robot_shape are for kind LOCAL_PLANNER only");
      }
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

absl::Status CheckModelLayout(const learning::ObservationSpec& spec,
                              const learning::ObservationLayout& layout) {
  learning::ObservationSpec pooled = spec;
  pooled.set_scan_beams(0);  // a model's scan size is the pooled one
  const int beams = layout.scan_sizes_size() > 0 ? layout.scan_sizes(0) : 1;
  absl::StatusOr<learning::ObservationLayout> expect =
      MakeObservationLayout(pooled, beams);
  if (!expect.ok()) return expect.status();
  bool same = expect->feature_size() == layout.feature_size() &&
              expect->scan_sizes_size() == layout.scan_sizes_size();
  for (int k = 0; same && k < layout.scan_sizes_size(); ++k)
    same = expect->scan_sizes(k) == layout.scan_sizes(k);
  if (!same) {
    return absl::InvalidArgumentError(absl::StrCat(
        "observation layout (", layout.scan_sizes_size(), " scans, ",
        layout.feature_size(), " features) does not match its spec (",
        expect->scan_sizes_size(), " scans, ", expect->feature_size(),
        " features)"));
  }
  return absl::OkStatus();
}

ScanHistory::ScanHistory(int frames, int beams)
    : frames_(std::max(1, frames)),
      beams_(std::max(1, beams)),
      data_(static_cast<size_t>(frames_) * beams_) {}

void ScanHistory::Push(const Scan& scan) {
  newest_ = count_ == 0 ? 0 : (newest_ + 1) % frames_;
  float* dst = data_.data() + static_cast<size_t>(newest_) * beams_;
  PoolScan(scan, beams_, dst);
  if (count_ == 0) {
    for (int k = 1; k < frames_; ++k)
      std::copy(dst, dst + beams_, data_.data() + k * beams_);
  }
  ++count_;
}

const float* ScanHistory::frame(int k) const {
  const int idx = ((newest_ - k) % frames_ + frames_) % frames_;
  return data_.data() + static_cast<size_t>(idx) * beams_;
}

void AgentFeatures(const Pose2& pose, const Twist& velocity,
                   double robot_radius_m,
                   const std::vector<DynamicObstacle>& agents, int n,
                   double range_m, float* out) {
  struct Near {
    double clearance;
    int index;
  };
  std::vector<Near> near;
  for (int i = 0; i < static_cast<int>(agents.size()); ++i) {
    const Vec2 d = agents[i].position - pose.position();
    if (range_m > 0 && d.norm() > range_m) continue;
    near.push_back({d.norm() - robot_radius_m - agents[i].radius, i});
  }
  std::stable_sort(near.begin(), near.end(), [](const Near& a, const Near& b) {
    return a.clearance < b.clearance;
  });
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::fill(out, out + static_cast<size_t>(n) * kAgentFeatures, 0.0f);
  for (int k = 0; k < n && k < static_cast<int>(near.size()); ++k) {
    const DynamicObstacle& a = agents[near[k].index];
    const Vec2 d = a.position - pose.position();
    float* o = out + static_cast<size_t>(k) * kAgentFeatures;
    o[0] = static_cast<float>(c * d.x() + s * d.y());
    o[1] = static_cast<float>(-s * d.x() + c * d.y());
    // Agent velocity in the robot frame minus the robot's own (v, 0).
    o[2] = static_cast<float>(c * a.velocity.x() + s * a.velocity.y() -
                              velocity.v);
    o[3] = static_cast<float>(-s * a.velocity.x() + c * a.velocity.y());
    o[4] = static_cast<float>(a.radius);
    o[5] = static_cast<float>(near[k].clearance);
    o[6] = 1.0f;
  }
}

namespace {

// The scan frames of a local observation; returns the floats written.
int PutScanFrames(const learning::ObservationSpec& spec,
                  const learning::ObservationLayout& layout,
                  const LocalObservationInput& in, float* out) {
  const int frames = spec.scan_history_frames();
  if (frames == 0) return 0;
  const int beams = layout.scan_sizes(0);
  const ScanHistory* h = in.scan_history;
  if (frames > 1 && h != nullptr && !h->empty() && h->beams() == beams &&
      h->frames() >= frames) {
    for (int k = 0; k < frames; ++k)
      std::copy(h->frame(k), h->frame(k) + beams, out + k * beams);
    return frames * beams;
  }
  PoolScan(*in.scan, beams, out);
  for (int k = 1; k < frames; ++k) std::copy(out, out + beams, out + k * beams);
  return frames * beams;
}

}  // namespace

void BuildLocalObservation(const learning::ObservationSpec& spec,
                           const learning::ObservationLayout& layout,
                           const RobotModel& robot,
                           const LocalObservationInput& in, float* out) {
  float* f = out + PutScanFrames(spec, layout, in, out);
  PolarTo(in.pose, in.subgoal, spec.max_goal_distance_m(), f);
  f += 2;
  if (spec.include_last_action()) PutTwist(in.last_command, robot, f), f += 2;
  if (spec.include_velocity()) PutTwist(in.velocity, robot, f), f += 2;
  if (spec.include_goal()) {
    PolarTo(in.pose, in.goal, spec.max_goal_distance_m(), f);
    f += 2;
  }
  if (spec.include_robot_shape()) {
    f[0] = static_cast<float>(robot.radius_m);
    f[1] = static_cast<float>(robot.v_max_mps);
    f += 2;
  }
  if (spec.nearest_agents() > 0) {
    static const std::vector<DynamicObstacle> kNone;
    AgentFeatures(in.pose, in.velocity, robot.radius_m,
                  in.agents != nullptr ? *in.agents : kNone,
                  spec.nearest_agents(), spec.agent_range_m(), f);
  }
}

void BuildSwitchObservation(const learning::ObservationSpec& spec,
                            const learning::ObservationLayout& layout,
                            const RobotModel& robot,
                            const SwitchObservation& in, float* out) {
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

std::vector<Pose2> PredictConstantTwist(const Pose2& pose, const Twist& twist,
                                        double horizon_s) {
  constexpr double kStepS = 0.1;
  std::vector<Pose2> out = {pose};
  Pose2 p = pose;
  const int steps = static_cast<int>(std::round(horizon_s / kStepS));
  for (int k = 0; k < steps; ++k) {
    p.x += twist.v * std::cos(p.theta) * kStepS;
    p.y += twist.v * std::sin(p.theta) * kStepS;
    p.theta = WrapAngle(p.theta + twist.w * kStepS);
    out.push_back(p);
  }
  return out;
}

}  // namespace aio
