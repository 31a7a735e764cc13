#pragma once
// Ceres residuals of the MPC (single shooting). The variables are the
// controls u_k = (v_k, w_k), k = 0..N-1, one 2-block each; the states are
// the exact unicycle rollout from the robot's pose, so every iterate is a
// dynamically feasible trajectory and the velocity limits are plain Ceres
// bounds on the variables.
//
// Why single shooting: with 20 steps there are 40 variables; the Jacobian
// of the state terms is dense lower-triangular (state i depends on u_0..
// u_{i-1}) and a dense 40x40 normal-equation solve is cheaper than the
// sparse machinery multiple shooting (100 variables, 60 dynamics
// residuals) would need. The unicycle is not unstable over 6 s, the usual
// reason for multiple shooting.
//
// MpcStateCost holds every term that depends on the states (objective,
// path, static and dynamic obstacles), with analytic Jacobians from the
// rollout's sensitivities; obstacles are looked up at each evaluation (the
// nearest point to each state), so no outer re-association loop is needed.
// MpcControlCost holds the terms of one control and its predecessor.

#include <vector>

#include "ceres/ceres.h"
#include "core/geometry.h"
#include "planning/local/mpc/mpc_config.pb.h"
#include "planning/local/common/local_obstacles.h"
#include "planning/local/common/path_window.h"

namespace aio {
namespace mpc {

// States of the exact unicycle rollout and their sensitivities.
struct Rollout {
  std::vector<Pose2> states;  // N + 1, states[0] = start
  // Per step k: dp_{i>k}/dv_k = a[k]; dp_i/dw_k = b[k] + dt * prefix[i].
  std::vector<Vec2> a, b, prefix;
};

// Integrates u (N blocks of 2) from `start` with steps of dt: each step is
// an exact arc, p' = p + v dt sinc(w dt / 2) (cos, sin)(theta + w dt / 2).
void RollOut(const Pose2& start, const double* const* u, int n, double dt,
             Rollout* out);

// What the state terms need besides the controls.
struct StateTerms {
  Pose2 start;
  int steps = 20;
  double dt = 0.3;
  double footprint_radius = 0.3;
  planning::MpcConfig config;
  const LocalObstacleSet* obstacles = nullptr;  // borrowed
  const PathWindow* path = nullptr;             // borrowed
  Vec2 goal = Vec2::Zero();                     // MINIMUM_TIME target
  double s0 = 0.0;     // QUADRATIC: arc length where the reference starts
  double v_ref = 0.0;  // QUADRATIC: reference speed
  // >= 0: replaces config.min_obstacle_dist_m for the static obstacles
  // (squeezing through a narrow gap); dynamic ones keep the configured one.
  double static_min_obstacle_dist_m = -1.0;
};

class MpcStateCost : public ceres::CostFunction {
 public:
  explicit MpcStateCost(const StateTerms& terms);
  bool Evaluate(double const* const* p, double* r, double** j) const override;
  // Residuals per step (state k + 1), and after all steps (terminal).
  int PerStep() const;
  int Terminal() const;

 private:
  // Appends the residuals of state i with their gradients by (x_i, y_i).
  void StateResiduals(int i, const Pose2& s, std::vector<double>* r,
                      std::vector<Vec2>* g) const;
  void ObstacleResiduals(int i, const Vec2& p, std::vector<double>* r,
                         std::vector<Vec2>* g) const;

  StateTerms t_;
};

// Smoothness and acceleration limits of u_k against u_{k-1} (or against
// the robot's current velocity for k = 0), and for QUADRATIC the control's
// deviation from the reference control (v_ref, 0).
// Blocks: u_k, or u_{k-1}, u_k.
class MpcControlCost : public ceres::CostFunction {
 public:
  // `previous` is used when has_previous_block is false.
  MpcControlCost(const planning::MpcConfig& config, double dt, double acc_v,
                 double acc_w, double v_ref, bool has_previous_block,
                 const Twist& previous);
  bool Evaluate(double const* const* p, double* r, double** j) const override;

 private:
  planning::MpcConfig c_;
  double dt_, acc_v_, acc_w_, v_ref_;
  bool has_prev_;
  Twist prev_;
};

}  // namespace mpc
}  // namespace aio
