#include "planning/local/mpc/mpc_costs.h"

#include <algorithm>
#include <cmath>

namespace aio {
namespace mpc {
namespace {

using planning::MpcConfig;

// sin(a) / a and its derivative by a.
void Sinc(double a, double* f, double* df) {
  if (std::abs(a) < 1e-4) {
    *f = 1.0 - a * a / 6.0;
    *df = -a / 3.0;
    return;
  }
  *f = std::sin(a) / a;
  *df = (a * std::cos(a) - std::sin(a)) / (a * a);
}

// Signed violation of |x| <= limit (0 inside).
double Excess(double x, double limit, double* slope) {
  *slope = x > limit || x < -limit ? 1.0 : 0.0;
  return x > limit ? x - limit : (x < -limit ? x + limit : 0.0);
}

// Shortfall of the clearance d below `want` (0 above), slope by d.
double Shortfall(double d, double want, double* slope) {
  *slope = d < want ? -1.0 : 0.0;
  return d < want ? want - d : 0.0;
}

}  // namespace

void RollOut(const Pose2& start, const double* const* u, int n, double dt,
             Rollout* out) {
  out->states.resize(n + 1);
  out->a.resize(n);
  out->b.resize(n);
  out->prefix.assign(n + 1, Vec2::Zero());
  out->states[0] = start;
  std::vector<Vec2> t(n);  // dp_{i>k} / dtheta_{k+1}-ish terms, see header
  for (int k = 0; k < n; ++k) {
    const double v = u[k][0], w = u[k][1];
    const Pose2& s = out->states[k];
    const double half = 0.5 * w * dt;
    double sinc, dsinc;
    Sinc(half, &sinc, &dsinc);
    const double phi = s.theta + half;
    const Vec2 e(std::cos(phi), std::sin(phi)), e_perp(-e.y(), e.x());
    const double step = v * dt * sinc;
    out->states[k + 1] = {s.x + step * e.x(), s.y + step * e.y(),
                          s.theta + w * dt};
    out->a[k] = dt * sinc * e;
    t[k] = v * dt * sinc * e_perp;  // change of the step per unit heading
    // d step / d w_k through the sinc (a = w dt / 2) and the mid heading.
    out->b[k] = v * dt * dsinc * 0.5 * dt * e + 0.5 * dt * t[k];
    out->prefix[k + 1] = out->prefix[k] + t[k];
  }
  // dp_i/dw_k = b[k] + dt (prefix[i] - prefix[k + 1]): fold the constant.
  for (int k = 0; k < n; ++k) out->b[k] -= dt * out->prefix[k + 1];
}

MpcStateCost::MpcStateCost(const StateTerms& terms) : t_(terms) {
  set_num_residuals(t_.steps * PerStep() + Terminal());
  for (int k = 0; k < t_.steps; ++k)
    mutable_parameter_block_sizes()->push_back(2);
}

int MpcStateCost::PerStep() const {
  const int objective = t_.config.objective() == MpcConfig::QUADRATIC ? 2 : 1;
  return objective + 1 /* path */ + 2 /* static */ +
         t_.config.dynamic_obstacles_per_step();
}

int MpcStateCost::Terminal() const {
  return t_.config.objective() == MpcConfig::QUADRATIC ? 2 : 0;
}

void MpcStateCost::StateResiduals(int i, const Pose2& s, std::vector<double>* r,
                                  std::vector<Vec2>* g) const {
  const MpcConfig& c = t_.config;
  const Vec2 p = s.position();
  const double time = i * t_.dt;
  if (c.objective() == MpcConfig::QUADRATIC) {
    const double sw = std::sqrt(c.weight_tracking());
    const Vec2 ref = t_.path->PointAt(t_.s0 + t_.v_ref * time);
    r->push_back(sw * (p.x() - ref.x()));
    g->push_back(Vec2(sw, 0.0));
    r->push_back(sw * (p.y() - ref.y()));
    g->push_back(Vec2(0.0, sw));
  } else {
    // sqrt(w dt) * rho^(1/2): the squared residual is w dt rho, rho the
    // smoothed distance to the goal.
    const double sw = std::sqrt(c.weight_time() * t_.dt);
    const Vec2 d = p - t_.goal;
    const double rho = std::sqrt(d.squaredNorm() +
                                 c.goal_smoothing_m() * c.goal_smoothing_m());
    const double root = std::sqrt(rho);
    r->push_back(sw * root);
    g->push_back(sw * 0.5 / (root * rho) * d);
  }
  Vec2 tangent;
  double s_path;
  const Vec2 q = t_.path->Closest(p, &tangent, &s_path);
  const Vec2 normal(-tangent.y(), tangent.x());
  const double sp = std::sqrt(c.weight_path());
  r->push_back(sp * normal.dot(p - q));
  g->push_back(sp * normal);
  ObstacleResiduals(i, p, r, g);
}

void MpcStateCost::ObstacleResiduals(int i, const Vec2& p,
                                     std::vector<double>* r,
                                     std::vector<Vec2>* g) const {
  const MpcConfig& c = t_.config;
  const double want = c.min_obstacle_dist_m() + c.penalty_epsilon_m();
  const double reach = c.obstacle_cutoff_dist_m() + t_.footprint_radius;
  const LocalObstacleSet& obs = *t_.obstacles;
  // Static: the nearest point of the costmap outline or the scan.
  double surface;
  const int k = obs.Nearest(p, reach, &surface);
  Vec2 dir = Vec2::Zero();
  double clearance = 1e9;
  if (k >= 0) {
    const Vec2 rel = p - obs.point(k);
    dir = rel / std::max(rel.norm(), 1e-9);
    clearance = surface - t_.footprint_radius;
  }
  double slope;
  const double want_static =
      t_.static_min_obstacle_dist_m >= 0.0
          ? t_.static_min_obstacle_dist_m + c.penalty_epsilon_m()
          : want;
  const double sw = std::sqrt(c.weight_obstacle());
  r->push_back(sw * Shortfall(clearance, want_static, &slope));
  g->push_back(sw * slope * dir);
  const double si = std::sqrt(c.weight_inflation());
  r->push_back(si * Shortfall(clearance, c.inflation_dist_m(), &slope));
  g->push_back(si * slope * dir);
  // Dynamic: the nearest few at their predicted positions.
  const double time = i * t_.dt;
  const int slots = c.dynamic_obstacles_per_step();
  std::vector<std::pair<double, Vec2>> near;  // clearance, direction
  if (time <= c.dynamic_obstacle_prediction_horizon_s()) {
    for (int k = 0; k < static_cast<int>(obs.dynamic().size()); ++k) {
      const DynamicObstacle& o = obs.dynamic()[k];
      const Vec2 rel = p - obs.CostPredicted(k, time);
      const double norm = std::max(rel.norm(), 1e-9);
      const double d = norm - o.radius - t_.footprint_radius;
      if (d < c.obstacle_cutoff_dist_m()) near.push_back({d, rel / norm});
    }
  }
  const size_t keep = std::min(near.size(), static_cast<size_t>(slots));
  std::partial_sort(
      near.begin(), near.begin() + keep, near.end(),
      [](const auto& x, const auto& y) { return x.first < y.first; });
  const double sd = std::sqrt(c.weight_dynamic_obstacle());
  for (int s = 0; s < slots; ++s) {
    if (s < static_cast<int>(keep)) {
      r->push_back(sd * Shortfall(near[s].first, want, &slope));
      g->push_back(sd * slope * near[s].second);
    } else {
      r->push_back(0.0);
      g->push_back(Vec2::Zero());
    }
  }
}

bool MpcStateCost::Evaluate(double const* const* p, double* r,
                            double** j) const {
  const int n = t_.steps;
  Rollout roll;
  RollOut(t_.start, p, n, t_.dt, &roll);
  std::vector<double> res;
  std::vector<Vec2> grad;
  res.reserve(num_residuals());
  grad.reserve(num_residuals());
  std::vector<int> state_of;  // the state each residual depends on
  state_of.reserve(num_residuals());
  for (int i = 1; i <= n; ++i) {
    StateResiduals(i, roll.states[i], &res, &grad);
    state_of.resize(res.size(), i);
  }
  if (Terminal() > 0) {
    const double sw = std::sqrt(t_.config.weight_terminal());
    const Vec2 ref = t_.path->PointAt(t_.s0 + t_.v_ref * n * t_.dt);
    const Vec2 e = roll.states[n].position() - ref;
    res.push_back(sw * e.x());
    grad.push_back(Vec2(sw, 0.0));
    res.push_back(sw * e.y());
    grad.push_back(Vec2(0.0, sw));
    state_of.resize(res.size(), n);
  }
  if (static_cast<int>(res.size()) != num_residuals()) return false;
  std::copy(res.begin(), res.end(), r);
  if (j == nullptr) return true;
  for (int k = 0; k < n; ++k) {
    if (j[k] == nullptr) continue;
    double* jk = j[k];
    for (size_t row = 0; row < res.size(); ++row) {
      const int i = state_of[row];
      const Vec2& gr = grad[row];
      if (k < i) {
        jk[2 * row] = gr.dot(roll.a[k]);
        jk[2 * row + 1] = gr.dot(roll.b[k] + t_.dt * roll.prefix[i]);
      } else {
        jk[2 * row] = jk[2 * row + 1] = 0.0;
      }
    }
  }
  return true;
}

MpcControlCost::MpcControlCost(const MpcConfig& config, double dt, double acc_v,
                               double acc_w, double v_ref,
                               bool has_previous_block, const Twist& previous)
    : c_(config),
      dt_(dt),
      acc_v_(acc_v),
      acc_w_(acc_w),
      v_ref_(v_ref),
      has_prev_(has_previous_block),
      prev_(previous) {
  set_num_residuals(config.objective() == MpcConfig::QUADRATIC ? 6 : 4);
  if (has_prev_) mutable_parameter_block_sizes()->push_back(2);
  mutable_parameter_block_sizes()->push_back(2);
}

bool MpcControlCost::Evaluate(double const* const* p, double* r,
                              double** j) const {
  const double* u = has_prev_ ? p[1] : p[0];
  const double pv = has_prev_ ? p[0][0] : prev_.v;
  const double pw = has_prev_ ? p[0][1] : prev_.w;
  const double av = (u[0] - pv) / dt_, aw = (u[1] - pw) / dt_;
  const double s_sv = std::sqrt(c_.weight_smooth_v());
  const double s_sw = std::sqrt(c_.weight_smooth_w());
  const double s_acc = std::sqrt(c_.weight_acc_limit());
  double slope_v, slope_w;
  r[0] = s_sv * av;
  r[1] = s_sw * aw;
  r[2] = s_acc * Excess(av, acc_v_, &slope_v);
  r[3] = s_acc * Excess(aw, acc_w_, &slope_w);
  const bool quadratic = num_residuals() == 6;
  if (quadratic) {
    r[4] = std::sqrt(c_.weight_control_v()) * (u[0] - v_ref_);
    r[5] = std::sqrt(c_.weight_control_w()) * u[1];
  }
  if (j == nullptr) return true;
  // d/du_k of rows (row-major, 2 columns); d/du_{k-1} is the negative of
  // the smoothness/acceleration part.
  double ju[12] = {0};
  ju[0] = s_sv / dt_;
  ju[3] = s_sw / dt_;
  ju[4] = s_acc * slope_v / dt_;
  ju[7] = s_acc * slope_w / dt_;
  if (quadratic) {
    ju[8] = std::sqrt(c_.weight_control_v());
    ju[11] = std::sqrt(c_.weight_control_w());
  }
  const int rows = num_residuals();
  double* j_u = has_prev_ ? j[1] : j[0];
  if (j_u != nullptr) std::copy(ju, ju + 2 * rows, j_u);
  if (has_prev_ && j[0] != nullptr) {
    for (int k = 0; k < 2 * rows; ++k) j[0][k] = k < 8 ? -ju[k] : 0.0;
  }
  return true;
}

}  // namespace mpc
}  // namespace aio
