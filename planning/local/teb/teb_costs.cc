#include "planning/local/teb/teb_costs.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace teb {
namespace {

// Writes row `row` of the Jacobian blocks of (pose a, pose b, dt) from a
// gradient over (xa, ya, theta_a, xb, yb, theta_b, dt) scaled by `scale`.
void WriteRow(double** j, int row, const double* g, double scale) {
  if (j[0] != nullptr) {
    for (int k = 0; k < 3; ++k) j[0][row * 3 + k] = scale * g[k];
  }
  if (j[1] != nullptr) {
    for (int k = 0; k < 3; ++k) j[1][row * 3 + k] = scale * g[3 + k];
  }
  if (j[2] != nullptr) j[2][row] = scale * g[6];
}

}  // namespace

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
  const double rho2 = dx * dx + dy * dy + 1e-12;
  const double rho = std::sqrt(rho2);
  const double ca = std::cos(a[2]), sa = std::sin(a[2]);
  const double proj = dx * ca + dy * sa;
  const double c = 100.0 * proj / rho;
  const double den = 1.0 + std::abs(c);
  const double s = c / den, ds = 1.0 / (den * den);
  out.v = s * rho / dt;
  const double dcdx = 100.0 * (ca - proj * dx / rho2) / rho;
  const double dcdy = 100.0 * (sa - proj * dy / rho2) / rho;
  const double dcdth = 100.0 * (dy * ca - dx * sa) / rho;
  const double dvdx = (ds * dcdx * rho + s * dx / rho) / dt;
  const double dvdy = (ds * dcdy * rho + s * dy / rho) / dt;
  out.dv[0] = -dvdx;
  out.dv[1] = -dvdy;
  out.dv[2] = ds * dcdth * rho / dt;
  out.dv[3] = dvdx;
  out.dv[4] = dvdy;
  out.dv[5] = 0.0;
  out.dv[6] = -out.v / dt;
  out.w = WrapAngle(b[2] - a[2]) / dt;
  out.dw[2] = -1.0 / dt;
  out.dw[5] = 1.0 / dt;
  out.dw[6] = -out.w / dt;
  return out;
}

SegmentCost::SegmentCost(const Limits& lim, const Weights& weights)
    : lim_(lim), s_(weights) {
  set_num_residuals(weights.length > 0.0 ? 6 : 5);
  *mutable_parameter_block_sizes() = {3, 3, 1};
}

bool SegmentCost::Evaluate(double const* const* p, double* r,
                           double** j) const {
  const double* a = p[0];
  const double* b = p[1];
  const double dt = p[2][0];
  const SegmentVelocity sv = ComputeSegmentVelocity(a, b, dt);
  double slope_v, slope_w;
  r[0] = s_.v * PenaltyInterval(sv.v, lim_.v_min, lim_.v_max, lim_.eps, &slope_v);
  r[1] = s_.w * PenaltyInterval(sv.w, -lim_.w_max, lim_.w_max, lim_.eps, &slope_w);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double ca = std::cos(a[2]), sa = std::sin(a[2]);
  const double cb = std::cos(b[2]), sb = std::sin(b[2]);
  r[2] = s_.nh * ((ca + cb) * dy - (sa + sb) * dx);
  const double proj = dx * ca + dy * sa;
  r[3] = proj < 0.0 ? -s_.fd * proj : 0.0;
  r[4] = s_.time * dt;
  const double rho = std::sqrt(dx * dx + dy * dy + 1e-12);
  if (num_residuals() == 6) r[5] = s_.length * rho;
  if (j == nullptr) return true;
  WriteRow(j, 0, sv.dv, s_.v * slope_v);
  WriteRow(j, 1, sv.dw, s_.w * slope_w);
  const double g_nh[7] = {sa + sb, -(ca + cb), -sa * dy - ca * dx,
                          -(sa + sb), ca + cb, -sb * dy - cb * dx, 0.0};
  WriteRow(j, 2, g_nh, s_.nh);
  const double g_fd[7] = {ca, sa, dx * sa - dy * ca, -ca, -sa, 0.0, 0.0};
  WriteRow(j, 3, g_fd, proj < 0.0 ? s_.fd : 0.0);  // d(-proj)
  const double g_t[7] = {0, 0, 0, 0, 0, 0, 1.0};
  WriteRow(j, 4, g_t, s_.time);
  if (num_residuals() == 6) {
    const double g_l[7] = {-dx / rho, -dy / rho, 0, dx / rho, dy / rho, 0, 0};
    WriteRow(j, 5, g_l, s_.length);
  }
  return true;
}

bool AccelerationCost::Evaluate(double const* const* p, double* r,
                                double** j) const {
  const double dt1 = p[3][0], dt2 = p[4][0];
  const SegmentVelocity s1 = ComputeSegmentVelocity(p[0], p[1], dt1);
  const SegmentVelocity s2 = ComputeSegmentVelocity(p[1], p[2], dt2);
  const double k = 2.0 / (dt1 + dt2);
  const double acc_v = (s2.v - s1.v) * k;
  const double acc_w = (s2.w - s1.w) * k;
  double slope[2];
  r[0] = s_v_ * PenaltyInterval(acc_v, -lim_.acc_v, lim_.acc_v, lim_.eps, &slope[0]);
  r[1] = s_w_ * PenaltyInterval(acc_w, -lim_.acc_w, lim_.acc_w, lim_.eps, &slope[1]);
  if (j == nullptr) return true;
  const double scale[2] = {s_v_ * slope[0], s_w_ * slope[1]};
  const double acc[2] = {acc_v, acc_w};
  for (int row = 0; row < 2; ++row) {
    const double* g1 = row == 0 ? s1.dv : s1.dw;
    const double* g2 = row == 0 ? s2.dv : s2.dw;
    const double f = scale[row];
    for (int c = 0; c < 3; ++c) {
      if (j[0]) j[0][row * 3 + c] = -f * k * g1[c];
      if (j[1]) j[1][row * 3 + c] = f * k * (g2[c] - g1[3 + c]);
      if (j[2]) j[2][row * 3 + c] = f * k * g2[3 + c];
    }
    if (j[3]) j[3][row] = f * (-k * g1[6] - 0.5 * k * acc[row]);
    if (j[4]) j[4][row] = f * (k * g2[6] - 0.5 * k * acc[row]);
  }
  return true;
}

bool BoundaryAccelerationCost::Evaluate(double const* const* p, double* r,
                                        double** j) const {
  const double dt = p[2][0];
  const SegmentVelocity sv = ComputeSegmentVelocity(p[0], p[1], dt);
  const double acc_v = sign_ * (sv.v - known_.v) / dt;
  const double acc_w = sign_ * (sv.w - known_.w) / dt;
  double slope_v, slope_w;
  r[0] = s_v_ * PenaltyInterval(acc_v, -lim_.acc_v, lim_.acc_v, lim_.eps, &slope_v);
  r[1] = s_w_ * PenaltyInterval(acc_w, -lim_.acc_w, lim_.acc_w, lim_.eps, &slope_w);
  if (j == nullptr) return true;
  double gv[7], gw[7];
  for (int k = 0; k < 7; ++k) {
    gv[k] = sign_ * sv.dv[k] / dt;
    gw[k] = sign_ * sv.dw[k] / dt;
  }
  gv[6] -= acc_v / dt;
  gw[6] -= acc_w / dt;
  WriteRow(j, 0, gv, s_v_ * slope_v);
  WriteRow(j, 1, gw, s_w_ * slope_w);
  return true;
}

PoseCost::PoseCost(double footprint_radius) : footprint_(footprint_radius) {
  *mutable_parameter_block_sizes() = {3};
}

void PoseCost::AddObstacle(const Vec2& centre, double radius,
                           const ObstacleParams& params) {
  obstacles_.push_back({centre, radius, params});
}

void PoseCost::AddViaPoint(const Vec2& via, double sqrt_w) {
  vias_.push_back({via, sqrt_w});
}

void PoseCost::Finalize() {
  set_num_residuals(2 * static_cast<int>(obstacles_.size() + vias_.size()));
}

bool PoseCost::Evaluate(double const* const* p, double* r, double** j) const {
  const Vec2 q(p[0][0], p[0][1]);
  double* J = j != nullptr ? j[0] : nullptr;
  for (const Obstacle& o : obstacles_) {
    const Vec2 rel = q - o.centre;
    const double norm = std::max(rel.norm(), 1e-9);
    const double d = norm - o.radius - footprint_;
    const double lack_min = o.params.min_dist + o.params.eps - d;
    const double lack_infl = o.params.inflation_dist - d;
    r[0] = lack_min > 0.0 ? o.params.sqrt_w * lack_min : 0.0;
    r[1] = lack_infl > 0.0 ? o.params.sqrt_w_inflation * lack_infl : 0.0;
    r += 2;
    if (J == nullptr) continue;
    const Vec2 grad = rel / norm;  // dd/dq
    const double g0 = lack_min > 0.0 ? -o.params.sqrt_w : 0.0;
    const double g1 = lack_infl > 0.0 ? -o.params.sqrt_w_inflation : 0.0;
    J[0] = g0 * grad.x(), J[1] = g0 * grad.y(), J[2] = 0.0;
    J[3] = g1 * grad.x(), J[4] = g1 * grad.y(), J[5] = 0.0;
    J += 6;
  }
  for (const Via& v : vias_) {
    r[0] = v.sqrt_w * (q.x() - v.point.x());
    r[1] = v.sqrt_w * (q.y() - v.point.y());
    r += 2;
    if (J == nullptr) continue;
    J[0] = v.sqrt_w, J[1] = 0.0, J[2] = 0.0;
    J[3] = 0.0, J[4] = v.sqrt_w, J[5] = 0.0;
    J += 6;
  }
  return true;
}

bool IntervalManifold::Plus(const double* x, const double* delta,
                            double* x_plus_delta) const {
  // Linear when growing; exponential approach to the floor when shrinking
  // (C1 at delta = 0).
  const double gap = std::max(x[0] - m_, 1e-12);
  x_plus_delta[0] = delta[0] >= 0.0 ? x[0] + delta[0]
                                    : m_ + gap * std::exp(delta[0] / gap);
  return true;
}

bool IntervalManifold::PlusJacobian(const double* x, double* jacobian) const {
  (void)x;
  jacobian[0] = 1.0;
  return true;
}

bool IntervalManifold::Minus(const double* y, const double* x,
                             double* y_minus_x) const {
  const double gap = std::max(x[0] - m_, 1e-12);
  y_minus_x[0] = y[0] >= x[0]
                     ? y[0] - x[0]
                     : gap * std::log(std::max(y[0] - m_, 1e-300) / gap);
  return true;
}

bool IntervalManifold::MinusJacobian(const double* x, double* jacobian) const {
  (void)x;
  jacobian[0] = 1.0;
  return true;
}

}  // namespace teb
}  // namespace aio
