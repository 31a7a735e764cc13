#include "planning/local/teb/teb_costs.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace teb {
namespace {

constexpr int K = kKnotSize;

}  // namespace

bool IntervalFromLog(double u, double dt_min, double* dt, double* ddt_du) {
  const double e = u / kLogIntervalScale;
  if (!(e < 20.0)) return false;  // also rejects NaN
  const double x = std::exp(e);
  *ddt_du = x / kLogIntervalScale;
  *dt = dt_min + x;
  return true;
}

double LogFromInterval(double dt, double dt_min) {
  return kLogIntervalScale * std::log(std::max(dt - dt_min, 1e-12));
}

double PenaltyInterval(double x, double lo, double hi, double eps,
                       double* slope) {
  if (x < lo + eps) {
    *slope = 1.0;
    return x - (lo + eps);
  }
  if (x > hi - eps) {
    *slope = 1.0;
    return x - (hi - eps);
  }
  *slope = 0.0;
  return 0.0;
}

SegmentVelocity ComputeSegmentVelocity(const double* a, const double* b,
                                       double dt) {
  SegmentVelocity out;
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double turn = WrapAngle(b[2] - a[2]);
  const double phi = a[2] + 0.5 * turn;  // mean heading
  const double c = std::cos(phi), s = std::sin(phi);
  out.v = (dx * c + dy * s) / dt;
  const double dv_dphi = (dy * c - dx * s) / dt;
  out.dv[0] = -c / dt;
  out.dv[1] = -s / dt;
  out.dv[2] = 0.5 * dv_dphi;
  out.dv[3] = c / dt;
  out.dv[4] = s / dt;
  out.dv[5] = 0.5 * dv_dphi;
  out.dv[6] = -out.v / dt;
  out.w = turn / dt;
  out.dw[2] = -1.0 / dt;
  out.dw[5] = 1.0 / dt;
  out.dw[6] = -out.w / dt;
  return out;
}

void ClearanceResiduals(double d, const ObstacleParams& params, double* r,
                        double* dr_dd) {
  const double lack_min = params.min_dist + params.eps - d;
  const double lack_infl = params.inflation_dist - d;
  r[0] = lack_min > 0.0 ? params.sqrt_w * lack_min : 0.0;
  r[1] = lack_infl > 0.0 ? params.sqrt_w_inflation * lack_infl : 0.0;
  dr_dd[0] = lack_min > 0.0 ? -params.sqrt_w : 0.0;
  dr_dd[1] = lack_infl > 0.0 ? -params.sqrt_w_inflation : 0.0;
}

// Appends residuals with their gradients over the block's knots.
class StepCost::Rows {
 public:
  Rows(double* r, double** j, int num_knots)
      : r_(r), j_(j), knots_(num_knots) {}
  bool jacobians() const { return j_ != nullptr; }
  // A residual and its gradient over (knot a, knot b, knot c), 4 each;
  // `g` may be null when no Jacobian is wanted.
  void Put(double value, const double* g) {
    r_[row_] = value;
    if (j_ != nullptr) {
      for (int k = 0; k < knots_; ++k) {
        if (j_[k] == nullptr) continue;
        std::copy(g + K * k, g + K * (k + 1), j_[k] + row_ * K);
      }
    }
    ++row_;
  }
  int row() const { return row_; }

 private:
  double* r_;
  double** j_;
  int knots_;
  int row_ = 0;
};

namespace {

// Gradient over knots (a, b, c) of a function of segment s -> s+1, from
// its gradient over (x_s, y_s, th_s, x_s1, y_s1, th_s1, dt_s); `first` is
// 0 for segment a-b, 1 for b-c. The interval lives in knot s.
void SegmentGradient(const double* g7, double scale, double ddt, int first,
                     double* g12) {
  double* s = g12 + K * first;
  double* s1 = s + K;
  s[0] += scale * g7[0], s[1] += scale * g7[1], s[2] += scale * g7[2];
  s[3] += scale * g7[6] * ddt;
  s1[0] += scale * g7[3], s1[1] += scale * g7[4], s1[2] += scale * g7[5];
}

}  // namespace

StepCost::StepCost(const Limits& lim, const Weights& weights,
                   double footprint_radius, bool with_next) {
  Reset(lim, weights, footprint_radius, with_next);
}

void StepCost::Reset(const Limits& lim, const Weights& weights,
                     double footprint_radius, bool with_next) {
  lim_ = lim;
  s_ = weights;
  footprint_ = footprint_radius;
  with_next_ = with_next;
  has_start_ = has_goal_ = false;
  segment_obstacles_.clear();
  pose_obstacles_.clear();
  vias_.clear();
  if (with_next) {
    *mutable_parameter_block_sizes() = {K, K, K};
  } else {
    *mutable_parameter_block_sizes() = {K, K};
  }
  Finalize();
}

void StepCost::SetStartVelocity(const Twist& v) {
  has_start_ = true, start_ = v;
}
void StepCost::SetGoalVelocity(const Twist& v) { has_goal_ = true, goal_ = v; }
void StepCost::AddSegmentObstacle(const DiscObstacle& o) {
  segment_obstacles_.push_back(o);
}
void StepCost::AddPoseObstacle(const DiscObstacle& o) {
  pose_obstacles_.push_back(o);
}
void StepCost::AddViaPoint(const Vec2& via, double sqrt_w) {
  vias_.push_back({via, sqrt_w});
}

void StepCost::Finalize() {
  int n = s_.length > 0.0 ? 6 : 5;
  n += 2 * static_cast<int>(segment_obstacles_.size());
  n += with_next_ ? 2 : 0;
  n += (has_start_ ? 2 : 0) + (has_goal_ ? 2 : 0);
  n += 2 * static_cast<int>(pose_obstacles_.size() + vias_.size());
  set_num_residuals(n);
}

bool StepCost::Evaluate(double const* const* p, double* r, double** j) const {
  double dt, ddt, unused;
  if (!IntervalFromLog(p[0][3], lim_.dt_min, &dt, &ddt)) return false;
  if (with_next_ && !IntervalFromLog(p[1][3], lim_.dt_min, &unused, &unused)) {
    return false;
  }
  Rows rows(r, j, with_next_ ? 3 : 2);
  const SegmentVelocity sv = ComputeSegmentVelocity(p[0], p[1], dt);
  SegmentTerms(p[0], p[1], sv, dt, ddt, &rows);
  SegmentObstacles(p[0], p[1], &rows);
  if (with_next_) AccelerationTerms(p, sv, dt, ddt, &rows);
  BoundaryTerms(sv, dt, ddt, &rows);
  PoseTerms(p[1], &rows);
  return rows.row() == num_residuals();
}

void StepCost::SegmentTerms(const double* a, const double* b,
                            const SegmentVelocity& sv, double dt, double ddt,
                            Rows* rows) const {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double ca = std::cos(a[2]), sa = std::sin(a[2]);
  const double cb = std::cos(b[2]), sb = std::sin(b[2]);
  const double proj = dx * ca + dy * sa;
  const double rho = std::sqrt(dx * dx + dy * dy + 1e-12);
  double slope_v, slope_w;
  const double pv =
      PenaltyInterval(sv.v, lim_.v_min, lim_.v_max, lim_.eps, &slope_v);
  const double pw =
      PenaltyInterval(sv.w, -lim_.w_max, lim_.w_max, lim_.eps, &slope_w);
  const double g_nh[7] = {sa + sb,    -(ca + cb), -sa * dy - ca * dx,
                          -(sa + sb), ca + cb,    -sb * dy - cb * dx,
                          0.0};
  const double g_fd[7] = {ca, sa, dx * sa - dy * ca, -ca, -sa, 0.0, 0.0};
  const double g_t[7] = {0, 0, 0, 0, 0, 0, 1.0};
  const double g_l[7] = {-dx / rho, -dy / rho, 0, dx / rho, dy / rho, 0, 0};
  struct Term {
    double value;
    const double* g7;
    double scale;
  };
  const Term terms[6] = {
      {s_.v * pv, sv.dv, s_.v * slope_v},
      {s_.w * pw, sv.dw, s_.w * slope_w},
      {s_.nh * ((ca + cb) * dy - (sa + sb) * dx), g_nh, s_.nh},
      {proj < 0.0 ? -s_.fd * proj : 0.0, g_fd, proj < 0.0 ? s_.fd : 0.0},
      {s_.time * dt, g_t, s_.time},
      {s_.length * rho, g_l, s_.length},
  };
  const int n = s_.length > 0.0 ? 6 : 5;
  for (int k = 0; k < n; ++k) {
    double g[3 * K] = {0};
    if (rows->jacobians())
      SegmentGradient(terms[k].g7, terms[k].scale, ddt, 0, g);
    rows->Put(terms[k].value, g);
  }
}

void StepCost::SegmentObstacles(const double* a, const double* b,
                                Rows* rows) const {
  const Vec2 pa(a[0], a[1]), pb(b[0], b[1]);
  const Vec2 ab = pb - pa;
  const double len2 = std::max(ab.squaredNorm(), 1e-18);
  for (const DiscObstacle& o : segment_obstacles_) {
    // Closest point q = a + t (b - a); d is the footprint's clearance there
    // (q moves with a by 1 - t and with b by t; t's own change is normal
    // to q - o and drops out).
    const double t = std::clamp((o.centre - pa).dot(ab) / len2, 0.0, 1.0);
    const Vec2 rel = pa + t * ab - o.centre;
    const double norm = std::max(rel.norm(), 1e-9);
    const Vec2 n = rel / norm;
    double res[2], dr_dd[2];
    ClearanceResiduals(norm - o.radius - footprint_, o.params, res, dr_dd);
    for (int i = 0; i < 2; ++i) {
      double g[3 * K] = {0};
      g[0] = dr_dd[i] * (1.0 - t) * n.x(), g[1] = dr_dd[i] * (1.0 - t) * n.y();
      g[K] = dr_dd[i] * t * n.x(), g[K + 1] = dr_dd[i] * t * n.y();
      rows->Put(res[i], g);
    }
  }
}

void StepCost::AccelerationTerms(const double* const* p,
                                 const SegmentVelocity& s1, double dt1,
                                 double ddt1, Rows* rows) const {
  double dt2, ddt2;
  IntervalFromLog(p[1][3], lim_.dt_min, &dt2, &ddt2);  // checked in Evaluate
  const SegmentVelocity s2 = ComputeSegmentVelocity(p[1], p[2], dt2);
  const double k = 2.0 / (dt1 + dt2);
  const double acc[2] = {(s2.v - s1.v) * k, (s2.w - s1.w) * k};
  const double lim[2] = {lim_.acc_v, lim_.acc_w};
  const double w[2] = {s_.acc_v, s_.acc_w};
  for (int row = 0; row < 2; ++row) {
    double slope;
    const double pen =
        PenaltyInterval(acc[row], -lim[row], lim[row], lim_.eps, &slope);
    double g[3 * K] = {0};
    if (rows->jacobians() && slope != 0.0) {
      // d acc = k (d v2 - d v1) - acc k / 2 (d dt1 + d dt2)
      double g1[7], g2[7];
      std::copy(row == 0 ? s1.dv : s1.dw, (row == 0 ? s1.dv : s1.dw) + 7, g1);
      std::copy(row == 0 ? s2.dv : s2.dw, (row == 0 ? s2.dv : s2.dw) + 7, g2);
      g1[6] += 0.5 * acc[row];  // -(-acc/2): g1 enters with -k
      g2[6] -= 0.5 * acc[row];
      SegmentGradient(g1, -w[row] * k, ddt1, 0, g);
      SegmentGradient(g2, w[row] * k, ddt2, 1, g);
    }
    rows->Put(w[row] * pen, g);
  }
}

void StepCost::BoundaryTerms(const SegmentVelocity& sv, double dt, double ddt,
                             Rows* rows) const {
  if (!has_start_ && !has_goal_) return;
  for (int side = 0; side < 2; ++side) {
    if (side == 0 ? !has_start_ : !has_goal_) continue;
    const Twist& known = side == 0 ? start_ : goal_;
    const double sign = side == 0 ? 1.0 : -1.0;
    const double acc[2] = {sign * (sv.v - known.v) / dt,
                           sign * (sv.w - known.w) / dt};
    const double lim[2] = {lim_.acc_v, lim_.acc_w};
    const double w[2] = {s_.acc_v, s_.acc_w};
    for (int row = 0; row < 2; ++row) {
      double slope;
      const double pen =
          PenaltyInterval(acc[row], -lim[row], lim[row], lim_.eps, &slope);
      double g[3 * K] = {0};
      if (rows->jacobians() && slope != 0.0) {
        double g7[7];
        const double* src = row == 0 ? sv.dv : sv.dw;
        for (int k = 0; k < 7; ++k) g7[k] = sign * src[k] / dt;
        g7[6] -= acc[row] / dt;
        SegmentGradient(g7, w[row], ddt, 0, g);
      }
      rows->Put(w[row] * pen, g);
    }
  }
}

void StepCost::PoseTerms(const double* b, Rows* rows) const {
  const Vec2 q(b[0], b[1]);
  for (const DiscObstacle& o : pose_obstacles_) {
    const Vec2 rel = q - o.centre;
    const double norm = std::max(rel.norm(), 1e-9);
    double res[2], dr_dd[2];
    ClearanceResiduals(norm - o.radius - footprint_, o.params, res, dr_dd);
    for (int i = 0; i < 2; ++i) {
      double g[3 * K] = {0};
      g[K] = dr_dd[i] * rel.x() / norm, g[K + 1] = dr_dd[i] * rel.y() / norm;
      rows->Put(res[i], g);
    }
  }
  for (const Via& v : vias_) {
    double gx[3 * K] = {0}, gy[3 * K] = {0};
    gx[K] = v.sqrt_w, gy[K + 1] = v.sqrt_w;
    rows->Put(v.sqrt_w * (q.x() - v.point.x()), gx);
    rows->Put(v.sqrt_w * (q.y() - v.point.y()), gy);
  }
}

}  // namespace teb
}  // namespace aio
