#include "planning/local/dwa/rollout_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace aio {

void RolloutClearance::Reset(const Costmap* costmap, const Pose2& robot,
                             double radius_m, double cap_m, double reach_m) {
  costmap_ = costmap;
  discs_.clear();
  // Costmap::DistanceAt is sqrt(2)-Lipschitz (bilinear in a 1-Lipschitz
  // field) wherever its 2 x 2 stencil stays inside the map; 1.5 cells in
  // from the edge it does.
  const OccupancyGrid& g = costmap->grid();
  const double margin = 1.5 * g.resolution_m;
  inner_x0_ = g.origin_x_m + margin;
  inner_y0_ = g.origin_y_m + margin;
  inner_x1_ = g.origin_x_m + g.width_m() - margin;
  inner_y1_ = g.origin_y_m + g.height_m() - margin;
  origin_ = robot.position();
  robot_theta_ = robot.theta;
  radius_m_ = radius_m;
  cap_m_ = cap_m;
  keep_radius_m_ = reach_m + radius_m + cap_m;
  px_.clear();
  py_.clear();
}

void RolloutClearance::AddScan(const Scan& scan, double no_hit_margin_m) {
  const double no_hit = scan.range_max_m - no_hit_margin_m;
  const double keep = keep_radius_m_;
  // Beam directions by rotating the first one, instead of a sin/cos each.
  const double c0 = std::cos(robot_theta_ + scan.angle_min_rad);
  const double s0 = std::sin(robot_theta_ + scan.angle_min_rad);
  const double ci = std::cos(scan.angle_increment_rad);
  const double si = std::sin(scan.angle_increment_rad);
  double c = c0, s = s0;
  for (int i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges[i];
    if (std::isfinite(r) && r < no_hit && r <= keep && r >= 0.0) {
      px_.push_back(static_cast<float>(r * c));
      py_.push_back(static_cast<float>(r * s));
    }
    const double nc = c * ci - s * si;
    s = s * ci + c * si;
    c = nc;
    // Re-anchor now and then so rounding does not accumulate.
    if ((i & 63) == 63) {
      const double a = robot_theta_ + scan.angle(i + 1);
      c = std::cos(a);
      s = std::sin(a);
    }
  }
}

void RolloutClearance::SetObstacles(
    const std::vector<DynamicObstacle>* obstacles, double horizon_s) {
  discs_.clear();
  if (obstacles == nullptr) return;
  for (const DynamicObstacle& o : *obstacles) {
    const double travel = o.velocity.norm() * horizon_s;
    const double gap = (o.position - origin_).norm() - o.radius - travel;
    if (gap > keep_radius_m_) continue;
    discs_.push_back(Disc{o.position.x(), o.position.y(), o.velocity.x(),
                          o.velocity.y(), o.radius});
  }
}

double RolloutClearance::DiscDistance(double x, double y, double t_s) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Disc& o : discs_) {
    const double dx = x - (o.x + o.vx * t_s), dy = y - (o.y + o.vy * t_s);
    d = std::min(d, std::sqrt(dx * dx + dy * dy) - o.radius);
  }
  return d;
}

double RolloutClearance::ObstacleDistance(double x, double y,
                                          double t_s) const {
  return std::min(costmap_->DistanceAt(x, y), DiscDistance(x, y, t_s));
}

float RolloutClearance::NearestSelected(float qx, float qy) const {
  // sel_x_/sel_y_ are padded to a multiple of 4 with far-away points.
  const int n = static_cast<int>(sel_x_.size());
  const float* xs = sel_x_.data();
  const float* ys = sel_y_.data();
#ifdef __SSE2__
  const __m128 vqx = _mm_set1_ps(qx), vqy = _mm_set1_ps(qy);
  __m128 best = _mm_set1_ps(std::numeric_limits<float>::max());
  for (int i = 0; i < n; i += 4) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(xs + i), vqx);
    const __m128 dy = _mm_sub_ps(_mm_loadu_ps(ys + i), vqy);
    best = _mm_min_ps(best, _mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)));
  }
  alignas(16) float lanes[4];
  _mm_store_ps(lanes, best);
  const float b =
      std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
#else
  float b = std::numeric_limits<float>::max();
  for (int i = 0; i < n; ++i) {
    const float dx = xs[i] - qx, dy = ys[i] - qy;
    b = std::min(b, dx * dx + dy * dy);
  }
#endif
  return std::sqrt(b);
}

double RolloutClearance::PointClearance(const Vec2& p, double t_s) const {
  double d = ObstacleDistance(p.x(), p.y(), t_s);
  const float qx = static_cast<float>(p.x() - origin_.x());
  const float qy = static_cast<float>(p.y() - origin_.y());
  for (size_t i = 0; i < px_.size(); ++i) {
    const float dx = px_[i] - qx, dy = py_[i] - qy;
    d = std::min(d, double(std::sqrt(dx * dx + dy * dy)));
  }
  return std::min(d - radius_m_, cap_m_);
}

void RolloutClearance::SelectNear(double lo_x, double lo_y, double hi_x,
                                  double hi_y) {
  // Only distances below `limit` (centre to obstacle) can change a result.
  const double limit = cap_m_ + radius_m_;
  const float bx0 = static_cast<float>(lo_x - origin_.x() - limit);
  const float bx1 = static_cast<float>(hi_x - origin_.x() + limit);
  const float by0 = static_cast<float>(lo_y - origin_.y() - limit);
  const float by1 = static_cast<float>(hi_y - origin_.y() + limit);
  sel_x_.clear();
  sel_y_.clear();
  for (size_t i = 0; i < px_.size(); ++i) {
    if (px_[i] >= bx0 && px_[i] <= bx1 && py_[i] >= by0 && py_[i] <= by1) {
      sel_x_.push_back(px_[i]);
      sel_y_.push_back(py_[i]);
    }
  }
  num_selected_ = static_cast<int>(sel_x_.size());
  while (sel_x_.size() % 4 != 0) {  // pad for the 4-wide loop
    sel_x_.push_back(1e9f);
    sel_y_.push_back(1e9f);
  }
}

double RolloutClearance::Evaluate(const Pose2* poses, const double* times,
                                  const double* step_m, int n,
                                  double stop_below) const {
  const double limit = cap_m_ + radius_m_;
  const bool any = num_selected_ > 0;
  double m = limit;  // running minimum of centre distances
  // Lower bounds at the current pose: the last exact value minus the
  // distance travelled since, times the term's Lipschitz constant.
  double scan_bound = -1.0, static_bound = -1.0;
  for (int k = 0; k < n; ++k) {
    const double x = poses[k].x, y = poses[k].y;
    if (k > 0) {
      scan_bound -= step_m[k];
      static_bound -= M_SQRT2 * step_m[k];
    }
    double d = DiscDistance(x, y, times[k]);
    const bool inner =
        x >= inner_x0_ && x <= inner_x1_ && y >= inner_y0_ && y <= inner_y1_;
    if (!inner || static_bound < std::min(m, d)) {
      const double s = costmap_->DistanceAt(x, y);
      static_bound = inner ? s : -1.0;  // outside: no bound next time
      d = std::min(d, s);
    }
    if (any && scan_bound < std::min(m, d)) {
      const double s = NearestSelected(static_cast<float>(x - origin_.x()),
                                       static_cast<float>(y - origin_.y()));
      scan_bound = s;
      d = std::min(d, s);
    }
    m = std::min(m, d);
    if (m - radius_m_ < stop_below) return m - radius_m_;
  }
  return std::min(m - radius_m_, cap_m_);
}

}  // namespace aio
