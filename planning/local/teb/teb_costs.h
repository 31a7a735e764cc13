#pragma once
// Ceres residuals of the timed elastic band, after the g2o edges of
// teb_local_planner. Each residual is sqrt(weight) * penalty, so that the
// Ceres cost 1/2 sum r^2 is (half) the original weighted chi^2. Poses are
// 3-blocks (x, y, theta), intervals 1-blocks (dt).
//
// Speed: Ceres' cost grows with the number of residual blocks far more than
// with their size, so the edges are grouped: one SegmentCost per interval
// (velocity, kinematics, time), one AccelerationCost per pair of intervals,
// one PoseCost per pose (all its obstacles and via-points). All Jacobians
// are analytic (checked against numeric differentiation in the tests).

#include <vector>

#include "ceres/ceres.h"
#include "core/geometry.h"

namespace aio {
namespace teb {

struct Limits {
  double v_min = -0.15, v_max = 0.3, w_max = 2.7;
  double acc_v = 2.5, acc_w = 3.2;
  double eps = 0.1;
};

// Velocities of the motion a -> b in dt and their gradients with respect to
// (xa, ya, theta_a, xb, yb, theta_b, dt). v is the chord over dt, signed by
// a smooth sign of the motion's direction relative to heading a: unlike the
// original (sigmoid of 100 x the projection in metres, which shrinks the
// velocity of 9 cm steps by 10%), the sigmoid's argument is 100 x the
// cosine of the angle, so the factor is ~0.99 for any step length.
struct SegmentVelocity {
  double v = 0.0, w = 0.0;
  double dv[7] = {0}, dw[7] = {0};
};
SegmentVelocity ComputeSegmentVelocity(const double* a, const double* b,
                                       double dt);

// 0 inside [lo + eps, hi - eps], the signed violation outside; `slope` is
// the derivative (0 or 1).
double PenaltyInterval(double x, double lo, double hi, double eps,
                       double* slope);

// Velocity limits (EdgeVelocity), non-holonomic kinematics and forward
// driving (EdgeKinematicsDiffDrive), time (EdgeTimeOptimal) and, when its
// weight is positive, path length (EdgeShortestPath).
// Blocks: pose a, pose b, dt. Residuals: 5, or 6 with the path length.
class SegmentCost : public ceres::CostFunction {
 public:
  struct Weights {  // square roots of the weights
    double v = 0, w = 0, nh = 0, fd = 0, time = 0, length = 0;
  };
  SegmentCost(const Limits& lim, const Weights& weights);
  bool Evaluate(double const* const* p, double* r, double** j) const override;

 private:
  Limits lim_;
  Weights s_;
};

// Acceleration limits (EdgeAcceleration). Blocks: poses a, b, c, dt1, dt2.
class AccelerationCost : public ceres::SizedCostFunction<2, 3, 3, 3, 1, 1> {
 public:
  AccelerationCost(const Limits& lim, double sqrt_wv, double sqrt_ww)
      : lim_(lim), s_v_(sqrt_wv), s_w_(sqrt_ww) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override;

 private:
  Limits lim_;
  double s_v_, s_w_;
};

// Acceleration from a known velocity at pose a (the robot's, start) or to a
// known velocity at pose b (zero at the final goal).
// Blocks: pose a, pose b, dt.
class BoundaryAccelerationCost : public ceres::SizedCostFunction<2, 3, 3, 1> {
 public:
  BoundaryAccelerationCost(const Limits& lim, double sqrt_wv, double sqrt_ww,
                           const Twist& known, bool known_is_start)
      : lim_(lim), s_v_(sqrt_wv), s_w_(sqrt_ww), known_(known),
        sign_(known_is_start ? 1.0 : -1.0) {}
  bool Evaluate(double const* const* p, double* r, double** j) const override;

 private:
  Limits lim_;
  double s_v_, s_w_;
  Twist known_;
  double sign_;
};

// Everything acting on one pose alone. Obstacles are discs (centre,
// radius); the footprint clearance d = |p - c| - radius - footprint gets
// two residuals, the shortfall below min_dist (+eps) and below
// inflation_dist (EdgeInflatedObstacle, EdgeDynamicObstacle with the
// position predicted at the pose's time). Via-points pull with
// r = sqrt(w) (p - v) (EdgeViaPoint). Block: pose.
class PoseCost : public ceres::CostFunction {
 public:
  struct ObstacleParams {
    double min_dist = 0.3, eps = 0.1, inflation_dist = 0.6;
    double sqrt_w = 1.0, sqrt_w_inflation = 0.0;
  };
  explicit PoseCost(double footprint_radius);
  void AddObstacle(const Vec2& centre, double radius,
                   const ObstacleParams& params);
  void AddViaPoint(const Vec2& via, double sqrt_w);
  bool empty() const { return obstacles_.empty() && vias_.empty(); }
  // Call after the last Add*; fixes the residual count.
  void Finalize();
  bool Evaluate(double const* const* p, double* r, double** j) const override;

 private:
  struct Obstacle {
    Vec2 centre;
    double radius;
    ObstacleParams params;
  };
  struct Via {
    Vec2 point;
    double sqrt_w;
  };
  double footprint_;
  std::vector<Obstacle> obstacles_;
  std::vector<Via> vias_;
};

// Keeps a time interval above dt_min without Ceres bounds (which switch on
// projected line searches): Plus(x, d) = x + d for d >= 0 and
// m + (x - m) exp(d / (x - m)) for d < 0 (m = dt_min), a C1 retraction with
// unit derivative at d = 0.
class IntervalManifold : public ceres::Manifold {
 public:
  explicit IntervalManifold(double dt_min) : m_(dt_min) {}
  int AmbientSize() const override { return 1; }
  int TangentSize() const override { return 1; }
  bool Plus(const double* x, const double* delta,
            double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x,
             double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;

 private:
  double m_;
};

}  // namespace teb
}  // namespace aio
