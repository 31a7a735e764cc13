#include "episode/episode_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aio {
namespace {

constexpr double kMinStepM = 1e-6;

double TriangleArea(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  return 0.5 * std::abs(ab.x() * ac.y() - ab.y() * ac.x());
}

}  // namespace

void EpisodeMetrics::Reset() {
  path_.clear();
  length_m_ = turn_rad_ = 0.0;
  has_pose_ = false;
  speeds_.clear();
  min_gap_m_ = 0.0;
  has_gap_ = false;
  personal_s_ = standstill_s_ = 0.0;
}

void EpisodeMetrics::Add(double dt_s, const Pose2& pose, const Twist& velocity,
                         const std::vector<DynamicObstacle>& obstacles) {
  dt_s_ = dt_s;
  if (has_pose_) {
    length_m_ += (pose.position() - last_pose_.position()).norm();
    turn_rad_ += std::abs(WrapAngle(pose.theta - last_pose_.theta));
  }
  if (path_.empty() || (pose.position() - path_.back()).norm() > kMinStepM) {
    path_.push_back(pose.position());
  }
  last_pose_ = pose;
  has_pose_ = true;
  const double speed = std::abs(velocity.v);
  speeds_.push_back(speed);
  if (speed < standstill_speed_mps_) standstill_s_ += dt_s;
  double gap = std::numeric_limits<double>::infinity();
  for (const DynamicObstacle& o : obstacles) {
    gap = std::min(gap, (o.position - pose.position()).norm() - o.radius -
                            robot_radius_m_);
  }
  if (!obstacles.empty()) {
    min_gap_m_ = has_gap_ ? std::min(min_gap_m_, gap) : gap;
    has_gap_ = true;
    if (gap < personal_space_m_) personal_s_ += dt_s;
  }
}

EpisodeMetricValues EpisodeMetrics::Values() const {
  EpisodeMetricValues v;
  double curvature = 0.0, roughness = 0.0;
  const size_t triples = path_.size() >= 3 ? path_.size() - 2 : 0;
  for (size_t i = 0; i < triples; ++i) {
    const Vec2 &a = path_[i], &b = path_[i + 1], &c = path_[i + 2];
    const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
    const double area = TriangleArea(a, b, c);
    if (ab * bc * ca > 0.0) curvature += 4.0 * area / (ab * bc * ca) * (ab + bc);
    if (ca > 0.0) roughness += 2.0 * area / (ca * ca);
  }
  if (triples > 0) {
    v.curvature = curvature / triples;
    v.roughness = roughness / triples;
  }
  v.angle_over_length_radpm = length_m_ > 0.0 ? turn_rad_ / length_m_ : 0.0;
  double speed_sum = 0.0;
  for (double s : speeds_) speed_sum += s;
  v.mean_speed_mps = speeds_.empty() ? 0.0 : speed_sum / speeds_.size();
  if (speeds_.size() >= 4 && dt_s_ > 0.0) {
    double jerk = 0.0;
    for (size_t i = 3; i < speeds_.size(); ++i) {
      const double third = speeds_[i] - 3 * speeds_[i - 1] + 3 * speeds_[i - 2] -
                           speeds_[i - 3];
      jerk += std::abs(third) / (dt_s_ * dt_s_ * dt_s_);
    }
    v.jerk_mps3 = jerk / (speeds_.size() - 3);
  }
  v.min_pedestrian_distance_m =
      has_gap_ ? min_gap_m_ : std::numeric_limits<double>::infinity();
  v.personal_space_time_s = personal_s_;
  v.standstill_time_s = standstill_s_;
  return v;
}

}  // namespace aio
