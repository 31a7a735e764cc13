#include "planning/local/common/local_obstacles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/local/common/people_prediction.h"
#include "planning/local/common/social_rollout.h"

namespace aio {

void LocalObstacleSet::Build(const LocalPlanInput& input,
                             const Options& options) {
  options_ = options;
  raw_points_.clear();
  raw_radii_.clear();
  dynamic_.clear();
  if (options.include_dynamic_obstacles) dynamic_ = *input.obstacles;
  speed_cap_.resize(dynamic_.size());
  for (size_t i = 0; i < dynamic_.size(); ++i) {
    speed_cap_[i] = std::max(dynamic_[i].velocity.norm(),
                             options.max_predicted_speed_mps);
  }
  rolled_.clear();
  if (options.social && !dynamic_.empty() && options.social_step_s > 0.0) {
    const int steps = std::max(
        1, static_cast<int>(std::lround(options.social_horizon_s / options.social_step_s)));
    rolled_ = SocialRollout(dynamic_, input.costmap, *options.social, options.social_step_s, steps);
  }
  const Vec2 robot = input.pose.position();
  const double r2 = options.search_radius_m * options.search_radius_m;
  const double cell_radius = 0.5 * input.costmap->resolution_m();
  for (const Vec2& p : input.costmap->boundary_points()) {
    if ((p - robot).squaredNorm() <= r2) Add(p, cell_radius);
  }
  const Scan& scan = *input.scan;
  for (int i = 0; i < scan.size(); ++i) {
    const double range = scan.ranges[i];
    if (!(range > 0.0) || range >= scan.range_max_m - 1e-3) continue;
    const double a = input.pose.theta + scan.angle(i);
    const Vec2 p = robot + range * Vec2(std::cos(a), std::sin(a));
    bool dynamic = false;
    if (options.dynamic_exclusion_margin_m >= 0.0) {
      for (const DynamicObstacle& o : *input.obstacles) {
        const double reach = o.radius + options.dynamic_exclusion_margin_m;
        if ((p - o.position).squaredNorm() < reach * reach) {
          dynamic = true;
          break;
        }
      }
    }
    if (!dynamic) Add(p, 0.0);
  }
  origin_ = robot - Vec2::Constant(options.search_radius_m);
  buckets_per_side_ =
      std::max(1, static_cast<int>(std::ceil(2.0 * options.search_radius_m /
                                             options.bucket_size_m)));
  BuildIndex();
}

void LocalObstacleSet::Add(const Vec2& p, double r) {
  raw_points_.push_back(p);
  raw_radii_.push_back(r);
}

void LocalObstacleSet::BuildIndex() {
  const int n = buckets_per_side_;
  const double inv = 1.0 / options_.bucket_size_m;
  bucket_start_.assign(static_cast<size_t>(n) * n + 1, 0);
  raw_bucket_.resize(raw_points_.size());
  max_radius_ = 0.0;
  for (size_t i = 0; i < raw_points_.size(); ++i) {
    const Vec2 g = (raw_points_[i] - origin_) * inv;
    const int bx = std::clamp(static_cast<int>(g.x()), 0, n - 1);
    const int by = std::clamp(static_cast<int>(g.y()), 0, n - 1);
    raw_bucket_[i] = by * n + bx;
    ++bucket_start_[raw_bucket_[i] + 1];
    max_radius_ = std::max(max_radius_, raw_radii_[i]);
  }
  for (size_t b = 1; b < bucket_start_.size(); ++b) {
    bucket_start_[b] += bucket_start_[b - 1];
  }
  points_.resize(raw_points_.size());
  radii_.resize(raw_points_.size());
  std::vector<int> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (size_t i = 0; i < raw_points_.size(); ++i) {
    const int slot = fill[raw_bucket_[i]]++;
    points_[slot] = raw_points_[i];
    radii_[slot] = raw_radii_[i];
  }
}

template <typename Visitor>
void LocalObstacleSet::ForEachNear(const Vec2& q, double reach,
                                   Visitor&& visit) const {
  const int n = buckets_per_side_;
  const double inv = 1.0 / options_.bucket_size_m;
  const Vec2 lo = (q - origin_ - Vec2::Constant(reach)) * inv;
  const Vec2 hi = (q - origin_ + Vec2::Constant(reach)) * inv;
  // Bucket range clamped to the grid before the cast to int (a query far
  // outside it, or a non-finite one, visits nothing instead of indexing out
  // of bucket_start_).
  const auto bucket = [n](double g) {
    return static_cast<int>(std::floor(std::clamp(g, 0.0, n - 1.0)));
  };
  if (!(lo.x() <= n && lo.y() <= n && hi.x() >= 0.0 && hi.y() >= 0.0)) return;
  const int x0 = bucket(lo.x()), y0 = bucket(lo.y());
  const int x1 = bucket(hi.x()), y1 = bucket(hi.y());
  for (int by = y0; by <= y1; ++by) {
    const int row = by * n;
    const int end = bucket_start_[row + x1 + 1];
    for (int i = bucket_start_[row + x0]; i < end; ++i) visit(i);
  }
}

int LocalObstacleSet::Nearest(const Vec2& q, double max_dist_m,
                              double* surface_dist) const {
  int best = -1;
  double best_d = max_dist_m;
  ForEachNear(q, max_dist_m + max_radius_, [&](int i) {
    // |p - q| - r < best_d, without a square root for the points that lose.
    const double reach = best_d + radii_[i];
    if (reach <= 0.0) return;
    const double sq = (points_[i] - q).squaredNorm();
    if (sq >= reach * reach) return;
    const double d = std::sqrt(sq) - radii_[i];
    if (d < best_d) best_d = d, best = i;
  });
  if (surface_dist != nullptr) {
    *surface_dist =
        best >= 0 ? best_d : std::numeric_limits<double>::infinity();
  }
  return best;
}

double LocalObstacleSet::StaticClearance(const Vec2& q,
                                         double footprint_radius_m) const {
  const double reach = footprint_radius_m + 1.0;
  double d = reach;
  if (Nearest(q, reach, &d) < 0) d = reach;
  return d - footprint_radius_m;
}

double LocalObstacleSet::Clearance(const Vec2& q, double t,
                                   double footprint_radius_m,
                                   double prediction_horizon_s) const {
  const double static_clearance = StaticClearance(q, footprint_radius_m);
  if (t > prediction_horizon_s) return static_clearance;
  return std::min(static_clearance, DynamicClearance(q, t, footprint_radius_m));
}

double LocalObstacleSet::DynamicClearance(const Vec2& q, double t,
                                          double footprint_radius_m,
                                          double min_speed_mps) const {
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(dynamic_.size()); ++i) {
    const DynamicObstacle& o = dynamic_[i];
    if (o.velocity.squaredNorm() < min_speed_mps * min_speed_mps) continue;
    // |p - q| - r < d, without a square root for the obstacles that lose.
    const double reach = d + o.radius;
    const double sq = (Predicted(i, t) - q).squaredNorm();
    if (reach > 0.0 && sq >= reach * reach) continue;
    d = std::min(d, std::sqrt(sq) - o.radius);
  }
  return d - footprint_radius_m;
}

Vec2 LocalObstacleSet::Predicted(int i, double t) const {
  const DynamicObstacle& o = dynamic_[i];
  if (!rolled_.empty() && PeoplePrediction::Walking(o)) {
    // Linear between the rollout's steps (step 0: now), then on at the
    // last step's velocity.
    const double h = options_.social_step_s;
    const int last = static_cast<int>(rolled_.size());
    const double u = std::max(0.0, t) / h;
    const int k = std::min(static_cast<int>(u), last - 1);
    const Vec2 a = k == 0 ? o.position : rolled_[k - 1][i];
    const Vec2& b = rolled_[k][i];
    return a + (u - k) * (b - a);
  }
  const double ta = std::min(t, options_.acceleration_horizon_s);
  if (ta <= 0.0) return o.position + t * o.velocity;
  Vec2 v_end = o.velocity + ta * o.acceleration;
  const double cap = speed_cap_[i];
  const double speed_sq = v_end.squaredNorm();
  if (speed_sq > cap * cap) v_end *= cap / std::sqrt(speed_sq);
  // Velocity ramps linearly from v to v_end over ta, then stays.
  return o.position + 0.5 * ta * (o.velocity + v_end) + (t - ta) * v_end;
}

Vec2 LocalObstacleSet::CostPredicted(int i, double t) const {
  if (options_.social) return Predicted(i, t);
  const DynamicObstacle& o = dynamic_[i];
  return o.position + t * o.velocity;
}

void LocalObstacleSet::NearestLeftRight(const Vec2& q, double heading,
                                        double max_dist_m, int* left,
                                        int* right) const {
  const Vec2 dir(std::cos(heading), std::sin(heading));
  double best_left = max_dist_m, best_right = max_dist_m;
  *left = -1;
  *right = -1;
  ForEachNear(q, max_dist_m + max_radius_, [&](int i) {
    const Vec2 rel = points_[i] - q;
    const double d = rel.norm() - radii_[i];
    if (dir.x() * rel.y() - dir.y() * rel.x() > 0.0) {
      if (d < best_left) best_left = d, *left = i;
    } else if (d < best_right) {
      best_right = d, *right = i;
    }
  });
}

}  // namespace aio
