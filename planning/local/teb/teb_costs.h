#pragma once
// Ceres residuals of the timed elastic band, after the g2o edges of
// teb_local_planner. Each residual is sqrt(weight) * penalty, so that the
// Ceres cost 1/2 sum r^2 is (half) the original weighted chi^2.
//
// Parameter layout (chosen for speed): one 4-block "knot" per pose,
// k_i = (x_i, y_i, theta_i, u_i), where u_i encodes the time interval to
// the next pose, dt_i = dt_min + exp(u_i / kLogIntervalScale) (unused in
// the last knot). Ceres' cost per iteration grows with the number of
// parameter blocks per residual block (its J^T J is assembled from block
// pairs) and with the number of residual blocks, so poses and intervals
// share blocks and all edges of a step of the band form one StepCost. All
// Jacobians are analytic (checked against central differences in tests).
//
// The log interval keeps dt > dt_min without Ceres bounds (which switch on
// projected line searches) or manifolds, and no step can collapse an
// interval, where velocities and accelerations (~1/dt^2) blow up.

#include <vector>

#include "ceres/ceres.h"
#include "core/geometry.h"

namespace aio {
namespace teb {

constexpr int kKnotSize = 4;
// Scales u so that its Jacobian columns stay small relative to the poses':
// a trust-region step then changes an interval by ~10% at most.
constexpr double kLogIntervalScale = 10.0;

// dt = dt_min + exp(u / kLogIntervalScale) and d dt / du; false when u is
// absurdly large (or NaN).
bool IntervalFromLog(double u, double dt_min, double* dt, double* ddt_du);
double LogFromInterval(double dt, double dt_min);

struct Limits {
  double v_min = -0.15, v_max = 0.3, w_max = 2.7;
  double acc_v = 2.5, acc_w = 3.2;
  double eps = 0.1;
  double dt_min = 0.01;
};

// Velocities of the motion a -> b in dt and their gradients with respect to
// (xa, ya, theta_a, xb, yb, theta_b, dt). v is the chord's projection on
// the mean heading over dt: the signed chord speed whenever the
// non-holonomic constraint holds, and smooth everywhere. (The original
// multiplies the chord by a sigmoid of 100 x its projection on heading a,
// which under-reports 9 cm steps by 10% and, normalised, has huge
// gradients for turns on the spot.)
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

// Weights and margins of an obstacle clearance d (footprint to obstacle
// surface): residuals sqrt_w * max(0, min_dist + eps - d) and
// sqrt_w_inflation * max(0, inflation_dist - d) (EdgeInflatedObstacle).
struct ObstacleParams {
  double min_dist = 0.3, eps = 0.1, inflation_dist = 0.6;
  double sqrt_w = 1.0, sqrt_w_inflation = 0.0;
};

// Writes the two clearance residuals for d and their derivatives by d.
void ClearanceResiduals(double d, const ObstacleParams& params, double* r,
                        double* dr_dd);

// A disc obstacle: centre, radius and the weights it is penalised with.
struct DiscObstacle {
  Vec2 centre;
  double radius;
  ObstacleParams params;
};

// All the edges of one step of the band, in one residual block over knots
// a = k_i, b = k_{i+1} and, unless b is the goal, c = k_{i+2}:
//  - segment a-b: velocity limits (EdgeVelocity), non-holonomic kinematics
//    and forward driving (EdgeKinematicsDiffDrive), time (EdgeTimeOptimal),
//    path length when weighted (EdgeShortestPath), and the clearance of the
//    segment (the footprint swept along it) from static obstacles;
//  - acceleration over a-b-c (EdgeAcceleration), and from the robot's
//    velocity at a (first step) or to a known velocity at b (last step);
//  - pose b: dynamic obstacles at the position predicted for b's time
//    (EdgeDynamicObstacle) and via-points, r = sqrt(w) (p - v).
// Static obstacles act on segments rather than poses (as the original
// does): a pose-only term lets the poses slide apart along the band and
// leaves one long segment straight through the obstacle.
class StepCost : public ceres::CostFunction {
 public:
  struct Weights {  // square roots of the weights
    double v = 0, w = 0, nh = 0, fd = 0, time = 0, length = 0;
    double acc_v = 0, acc_w = 0;
  };
  // `with_next`: the block has knot c and the acceleration a-b-c.
  StepCost(const Limits& lim, const Weights& weights, double footprint_radius,
           bool with_next);
  // Back to a freshly constructed state (keeps the buffers' capacity, so
  // that an optimiser can reuse its cost functions across problems).
  void Reset(const Limits& lim, const Weights& weights, double footprint_radius,
             bool with_next);
  void SetStartVelocity(const Twist& v);  // acceleration from v at a
  void SetGoalVelocity(const Twist& v);   // acceleration to v at b
  void AddSegmentObstacle(const DiscObstacle& obstacle);
  void AddPoseObstacle(const DiscObstacle& obstacle);
  void AddViaPoint(const Vec2& via, double sqrt_w);
  // Call after the last Set/Add; fixes the residual count.
  void Finalize();
  bool Evaluate(double const* const* p, double* r, double** j) const override;

 private:
  class Rows;
  void SegmentTerms(const double* a, const double* b, const SegmentVelocity& sv,
                    double dt, double ddt, Rows* rows) const;
  void SegmentObstacles(const double* a, const double* b, Rows* rows) const;
  void AccelerationTerms(const double* const* p, const SegmentVelocity& s1,
                         double dt1, double ddt1, Rows* rows) const;
  void BoundaryTerms(const SegmentVelocity& sv, double dt, double ddt,
                     Rows* rows) const;
  void PoseTerms(const double* b, Rows* rows) const;

  Limits lim_;
  Weights s_;
  double footprint_;
  bool with_next_;
  bool has_start_ = false, has_goal_ = false;
  Twist start_, goal_;
  std::vector<DiscObstacle> segment_obstacles_, pose_obstacles_;
  struct Via {
    Vec2 point;
    double sqrt_w;
  };
  std::vector<Via> vias_;
};

}  // namespace teb
}  // namespace aio
