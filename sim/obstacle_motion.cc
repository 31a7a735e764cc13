#include "sim/obstacle_motion.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace {

// Social terms below this fraction of the strength are skipped.
const double kSocialCutoffLog = std::log(1000.0);

Vec2 Repulsion(const Vec2& from, const Vec2& to, double radius_sum,
               double strength, double range, double cutoff) {
  const Vec2 d = to - from;
  const double dist2 = d.squaredNorm();
  if (dist2 > cutoff * cutoff || dist2 < 1e-18) return Vec2::Zero();
  const double dist = std::sqrt(dist2);
  return strength * std::exp((radius_sum - dist) / range) / dist * d;
}

}  // namespace

ObstacleMotion::ObstacleMotion(const DistanceField* field,
                               const proto::ObstacleSpec& spec,
                               double robot_radius_m)
    : field_(field), spec_(spec), robot_radius_m_(robot_radius_m) {}

void ObstacleMotion::Reset(const std::vector<ObstacleLayout>& layouts) {
  layouts_ = layouts;
  const size_t n = layouts.size();
  positions_.resize(n);
  velocities_.assign(n, Vec2::Zero());
  walking_velocities_.assign(n, Vec2::Zero());
  radii_.resize(n);
  headings_.resize(n);
  waypoint_index_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    positions_[i] = layouts[i].position;
    radii_[i] = layouts[i].radius_m;
    headings_[i] = layouts[i].heading_rad;
  }
}

bool ObstacleMotion::MoveClear(int i, const Vec2& delta) {
  const double r = radii_[i];
  const Vec2 p = positions_[i];
  const double here = field_->Clearance(p);
  // Allowed if clear, or if already touching and not getting closer.
  const auto ok = [&](const Vec2& q) {
    const double c = field_->Clearance(q);
    return c >= r || c >= here;
  };
  for (const Vec2& step : {delta, Vec2(delta.x(), 0.0), Vec2(0.0, delta.y())}) {
    if (step.squaredNorm() > 0.0 && ok(p + step)) {
      positions_[i] = p + step;
      return true;
    }
  }
  return delta.squaredNorm() == 0.0;
}

void ObstacleMotion::AdvanceWaypoint(int i, std::mt19937_64* rng) {
  const int n = static_cast<int>(layouts_[i].waypoints.size());
  if (n <= 1) return;
  if (layouts_[i].waypoint_mode == 1) {
    const int k = std::uniform_int_distribution<int>(0, n - 2)(*rng);
    waypoint_index_[i] = k >= waypoint_index_[i] ? k + 1 : k;
  } else {
    waypoint_index_[i] = (waypoint_index_[i] + 1) % n;
  }
}

Vec2 ObstacleMotion::SocialAcceleration(int i, const Vec2& robot) const {
  const ObstacleLayout& o = layouts_[i];
  const proto::SocialForceSpec& sf = spec_.social_force();
  const Vec2 p = positions_[i];
  Vec2 desired = Vec2::Zero();
  if (!o.waypoints.empty()) {
    const Vec2 to = o.waypoints[waypoint_index_[i]] - p;
    const double d = to.norm();
    if (d > 1e-9) desired = o.speed_mps / d * to;
  }
  Vec2 acc = o.force_factor_desired * (desired - walking_velocities_[i]) /
             sf.relaxation_time_s();
  Vec2 wall;
  if (o.force_factor_obstacle != 0.0 &&
      field_->NearestObstaclePoint(p, &wall)) {
    const Vec2 away = p - wall;
    const double d = away.norm();
    if (d > 1e-9) {
      acc += o.force_factor_obstacle *
             std::exp(-(d - radii_[i]) / sf.obstacle_sigma_m()) / d * away;
    }
  }
  const double a = sf.social_strength(), b = sf.social_range_m();
  const double reach = b * kSocialCutoffLog;
  if (o.force_factor_social != 0.0) {
    for (int j = 0; j < size(); ++j) {
      if (j == i) continue;
      const double rs = radii_[i] + radii_[j];
      acc += o.force_factor_social *
             Repulsion(positions_[j], p, rs, a, b, rs + reach);
    }
  }
  if (o.force_factor_robot != 0.0) {
    const double rs = radii_[i] + robot_radius_m_;
    acc += o.force_factor_robot * Repulsion(robot, p, rs, a, b, rs + reach);
  }
  return acc;
}

void ObstacleMotion::Advance(double dt, double time_s, const Vec2& robot,
                             std::mt19937_64* rng) {
  // Social forces see everyone's positions from the step's start.
  std::vector<Vec2>& acc = acceleration_;
  acc.assign(size(), Vec2::Zero());
  for (int i = 0; i < size(); ++i) {
    if (layouts_[i].motion_model == proto::SOCIAL_FORCE &&
        time_s >= layouts_[i].start_delay_s) {
      acc[i] = SocialAcceleration(i, robot);
    }
  }
  const proto::SocialForceSpec& sf = spec_.social_force();
  for (int i = 0; i < size(); ++i) {
    const ObstacleLayout& o = layouts_[i];
    const Vec2 before = positions_[i];
    if (time_s < o.start_delay_s) {
      velocities_[i].setZero();
      walking_velocities_[i].setZero();
      continue;
    }
    switch (o.motion_model) {
      case proto::SOCIAL_FORCE: {
        const double h = sf.time_scale() * dt;  // pedestrian time
        Vec2 v = walking_velocities_[i] + h * acc[i];
        const double speed = v.norm();
        if (speed > o.speed_mps) v *= o.speed_mps / speed;
        MoveClear(i, h * v);
        walking_velocities_[i] = (positions_[i] - before) / h;
        if (!o.waypoints.empty() &&
            (o.waypoints[waypoint_index_[i]] - positions_[i]).norm() <
                sf.waypoint_radius_m()) {
          AdvanceWaypoint(i, rng);
        }
        break;
      }
      case proto::WAYPOINTS: {
        if (o.waypoints.empty()) break;
        const Vec2 to = o.waypoints[waypoint_index_[i]] - positions_[i];
        const double d = to.norm(), step = o.speed_mps * dt;
        const bool arrives = d <= step;
        const bool moved = MoveClear(i, arrives ? to : (step / d) * to);
        if (arrives || !moved) AdvanceWaypoint(i, rng);
        break;
      }
      default: {  // RANDOM_WALK
        std::normal_distribution<double> turn(
            0.0, spec_.turn_stddev_radps() * std::sqrt(dt));
        headings_[i] = WrapAngle(headings_[i] + turn(*rng));
        const Vec2 dir(std::cos(headings_[i]), std::sin(headings_[i]));
        const Vec2 target = positions_[i] + o.speed_mps * dt * dir;
        if (field_->Clearance(target) >= radii_[i]) {
          positions_[i] = target;
        } else {
          std::uniform_real_distribution<double> u(-0.5 * M_PI, 0.5 * M_PI);
          headings_[i] = WrapAngle(headings_[i] + M_PI + u(*rng));
        }
        break;
      }
    }
    velocities_[i] = (positions_[i] - before) / dt;
  }
}

}  // namespace aio
