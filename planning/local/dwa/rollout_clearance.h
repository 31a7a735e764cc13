#pragma once
// RolloutClearance: how close a DWA roll-out comes to obstacles, for one
// planning call.
//
// Obstacle sources: the static costmap's distance field
// (Costmap::DistanceAt), the scan's hit points in the world frame (which
// include moving obstacles) and, optionally, dynamic obstacles moved at
// constant velocity to each pose's time. Clearance is the gap between the
// robot's disc and the nearest obstacle, capped at cap_m: the exact
// minimum over the roll-out's poses for the scan points and the predicted
// discs (the costmap term is the distance field's own approximation).
//
// Speed: scan points are kept only within reach of the robot; each
// roll-out tests only the points near its bounding box, and skips a pose
// whenever the previous exact scan distance minus the distance travelled
// since proves that the pose cannot lower the minimum (the distance to a
// point set is 1-Lipschitz); the costmap term is skipped the same way with
// its Lipschitz constant sqrt(2) away from the map's edges. Buffers are
// reused between calls.

#include <vector>

#include "core/geometry.h"
#include "core/scan.h"
#include "perception/costmap.h"

namespace aio {

class RolloutClearance {
 public:
  // Starts a call at `robot`: drops previous points and obstacles. Scan
  // points and obstacles farther than reach_m + radius_m + cap_m from the
  // robot cannot matter to roll-outs that stay within reach_m.
  void Reset(const Costmap* costmap, const Pose2& robot, double radius_m,
             double cap_m, double reach_m);
  // Adds the hit points of `scan` taken at `robot` (beams reading at least
  // range_max - no_hit_margin_m, or not finite, are skipped).
  void AddScan(const Scan& scan, double no_hit_margin_m);
  // Obstacles that cannot come within reach during `horizon_s` are
  // dropped.
  void SetObstacles(const std::vector<DynamicObstacle>* obstacles,
                    double horizon_s);

  int num_scan_points() const { return static_cast<int>(px_.size()); }

  // Clearance at one point at time t_s (s from now), capped at cap_m.
  double PointClearance(const Vec2& p, double t_s) const;

  // Selects the scan points that can matter to poses inside the world box
  // [lo_x, hi_x] x [lo_y, hi_y]; Evaluate() then tests only those. One
  // selection may serve several roll-outs (e.g. all w for one v).
  void SelectNear(double lo_x, double lo_y, double hi_x, double hi_y);

  // Minimum clearance over poses[0..n) (pose k at time times[k], step_m[k]
  // = an upper bound on the distance from pose k-1 to pose k), capped at
  // cap_m. Every pose must lie in the last SelectNear() box. Returns early
  // with a value below `stop_below` as soon as the clearance drops below it
  // (the roll-out is then inadmissible).
  double Evaluate(const Pose2* poses, const double* times, const double* step_m,
                  int n, double stop_below) const;

 private:
  double ObstacleDistance(double x, double y, double t_s) const;
  // Predicted discs only (+inf without any).
  double DiscDistance(double x, double y, double t_s) const;
  // Exact distance from (qx, qy) (robot-relative) to the selected points.
  float NearestSelected(float qx, float qy) const;

  struct Disc {
    double x, y, vx, vy, radius;
  };

  const Costmap* costmap_ = nullptr;
  std::vector<Disc> discs_;     // obstacles that may matter this call
  Vec2 origin_ = Vec2::Zero();  // robot position; points are relative to it
  // Where DistanceAt is sqrt(2)-Lipschitz (see Reset).
  double inner_x0_ = 0, inner_y0_ = 0, inner_x1_ = 0, inner_y1_ = 0;
  double robot_theta_ = 0.0;
  double radius_m_ = 0.3;
  double cap_m_ = 0.5;
  double keep_radius_m_ = 0.0;
  // Scan points relative to origin_ (float, structure of arrays).
  std::vector<float> px_, py_;
  // The points near the current roll-out.
  std::vector<float> sel_x_, sel_y_;
  int num_selected_ = 0;  // before padding
};

}  // namespace aio
