#include "planning/local/teb/timed_elastic_band.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace {

double EstimateDt(const TimedElasticBand::PoseBlock& a,
                  const TimedElasticBand::PoseBlock& b, double v_max,
                  double w_max, double dt_min) {
  const double dist = std::hypot(b[0] - a[0], b[1] - a[1]);
  const double turn = std::abs(WrapAngle(b[2] - a[2]));
  // Twice the floor: the optimiser keeps intervals strictly above dt_min.
  return std::max({dist / v_max, turn / w_max, 2.0 * dt_min});
}

}  // namespace

double AverageAngle(double a, double b) {
  return std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
}

void TimedElasticBand::Clear() {
  poses_.clear();
  dts_.clear();
}

double TimedElasticBand::TimeAt(int i) const {
  double t = 0.0;
  for (int k = 0; k < i; ++k) t += dts_[k];
  return t;
}

void TimedElasticBand::InitAlongPolyline(const Pose2& start,
                                         const std::vector<Vec2>& waypoints,
                                         double goal_theta, double spacing_m,
                                         double v_max_mps, double w_max_radps,
                                         double dt_min_s, int min_samples) {
  Clear();
  poses_.push_back({start.x, start.y, start.theta});
  Vec2 prev = start.position();
  double carry = 0.0;  // distance walked since the last pose
  for (const Vec2& w : waypoints) {
    const Vec2 seg = w - prev;
    const double len = seg.norm();
    if (len < 1e-9) continue;
    const Vec2 dir = seg / len;
    const double heading = std::atan2(dir.y(), dir.x());
    double s = spacing_m - carry;
    for (; s < len; s += spacing_m) {
      const Vec2 p = prev + s * dir;
      poses_.push_back({p.x(), p.y(), heading});
    }
    carry = len - (s - spacing_m);
    prev = w;
  }
  const Vec2 goal = waypoints.empty() ? start.position() : waypoints.back();
  // Avoid a sliver before the goal.
  if (poses_.size() > 1 &&
      std::hypot(poses_.back()[0] - goal.x(), poses_.back()[1] - goal.y()) <
          0.3 * spacing_m) {
    poses_.pop_back();
  }
  poses_.push_back({goal.x(), goal.y(), goal_theta});
  while (static_cast<int>(poses_.size()) < min_samples) {
    // Split the longest gap until there are enough poses.
    int best = 0;
    double best_len = -1.0;
    for (int i = 0; i + 1 < size(); ++i) {
      const double len = std::hypot(poses_[i + 1][0] - poses_[i][0],
                                    poses_[i + 1][1] - poses_[i][1]);
      if (len > best_len) best_len = len, best = i;
    }
    const PoseBlock& a = poses_[best];
    const PoseBlock& b = poses_[best + 1];
    const PoseBlock mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                        AverageAngle(a[2], b[2])};
    poses_.insert(poses_.begin() + best + 1, mid);
  }
  dts_.resize(poses_.size() - 1);
  for (int i = 0; i + 1 < size(); ++i) {
    dts_[i] =
        EstimateDt(poses_[i], poses_[i + 1], v_max_mps, w_max_radps, dt_min_s);
  }
}

bool TimedElasticBand::PruneToStart(const Pose2& start, int min_samples,
                                    double max_deviation_m) {
  if (empty()) return false;
  const int lookahead = std::min(size() - min_samples, 10);
  int nearest = 0;
  double best = std::hypot(poses_[0][0] - start.x, poses_[0][1] - start.y);
  for (int i = 1; i <= lookahead; ++i) {
    const double d = std::hypot(poses_[i][0] - start.x, poses_[i][1] - start.y);
    if (d >= best) break;
    best = d;
    nearest = i;
  }
  if (best > max_deviation_m) return false;
  if (nearest > 0) {
    poses_.erase(poses_.begin() + 1, poses_.begin() + nearest + 1);
    dts_.erase(dts_.begin(), dts_.begin() + nearest);
  }
  // Idle leading intervals (a band that "waits" before moving) would be
  // commanded as a standstill on every call.
  while (size() > min_samples && IsIdle(0)) {
    poses_.erase(poses_.begin() + 1);
    dts_.erase(dts_.begin());
  }
  // The robot is part-way along the first segment: only the rest of its
  // interval is left. (Otherwise the first velocity, hence the command,
  // shrinks on every call when the robot lags behind the band.)
  dts_[0] *= 1.0 - ProgressAlongFirstSegment(start);
  poses_[0] = {start.x, start.y, start.theta};
  return true;
}

bool TimedElasticBand::IsIdle(int i) const {
  const PoseBlock& a = poses_[i];
  const PoseBlock& b = poses_[i + 1];
  return std::hypot(b[0] - a[0], b[1] - a[1]) < 1e-3 &&
         std::abs(WrapAngle(b[2] - a[2])) < 1e-3;
}

double TimedElasticBand::ProgressAlongFirstSegment(const Pose2& p) const {
  const PoseBlock& a = poses_[0];
  const PoseBlock& b = poses_[1];
  const Vec2 ab(b[0] - a[0], b[1] - a[1]);
  double f;
  if (ab.squaredNorm() > 1e-8) {
    f = (Vec2(p.x - a[0], p.y - a[1])).dot(ab) / ab.squaredNorm();
  } else {
    const double turn = WrapAngle(b[2] - a[2]);
    f = std::abs(turn) > 1e-6 ? WrapAngle(p.theta - a[2]) / turn : 0.0;
  }
  // Keep a sliver of the interval: AutoResize merges it away.
  return std::clamp(f, 0.0, 0.9);
}

void TimedElasticBand::Insert(int i, const PoseBlock& p, double dt_before) {
  poses_.insert(poses_.begin() + i, p);
  dts_.insert(dts_.begin() + (i - 1), dt_before);
}

void TimedElasticBand::AutoResize(double dt_ref_s, double dt_hysteresis_s,
                                  int min_samples, int max_samples) {
  for (int pass = 0; pass < 100; ++pass) {
    bool modified = false;
    for (int i = 0; i < static_cast<int>(dts_.size()); ++i) {
      if (dts_[i] > dt_ref_s + dt_hysteresis_s && size() < max_samples) {
        const PoseBlock& a = poses_[i];
        const PoseBlock& b = poses_[i + 1];
        const PoseBlock mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]),
                            AverageAngle(a[2], b[2])};
        dts_[i] *= 0.5;
        Insert(i + 1, mid, dts_[i]);
        modified = true;
      } else if (dts_[i] < dt_ref_s - dt_hysteresis_s && size() > min_samples) {
        if (i + 1 < static_cast<int>(dts_.size())) {
          dts_[i + 1] += dts_[i];
          dts_.erase(dts_.begin() + i);
          poses_.erase(poses_.begin() + i + 1);
        } else if (i > 0) {  // last interval: merge with its predecessor
          dts_[i - 1] += dts_[i];
          dts_.erase(dts_.begin() + i);
          poses_.erase(poses_.begin() + i);
        } else {
          continue;
        }
        modified = true;
      }
    }
    if (!modified) break;
  }
}

bool TimedElasticBand::AllFinite() const {
  for (const PoseBlock& p : poses_) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return false;
    }
  }
  for (double dt : dts_) {
    if (!std::isfinite(dt) || dt <= 0.0) return false;
  }
  return true;
}

}  // namespace aio
