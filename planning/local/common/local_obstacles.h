#pragma once
// The obstacles a local optimiser (TEB, MPC) keeps its distance from, for
// one planning call: static points from the costmap's obstacle outline and
// scan endpoints in the world frame, in a bucket index around the robot,
// plus the tracked dynamic obstacles.
//
// Every static point carries a radius: half a cell for costmap points (the
// cell around the point is solid), 0 for scan endpoints. Distances returned
// are surface distances, |q - p| - radius. Scan endpoints within a tracked
// dynamic obstacle (radius + margin) are dropped: that obstacle is handled
// with its predicted motion instead of as a frozen wall.
//
// Build() reuses its buffers, so a planner keeps one set as a member.

#include <optional>
#include <vector>

#include "core/geometry.h"
#include "planning/local/common/social_prediction.pb.h"
#include "planning/local/local_planner.h"

namespace aio {

class LocalObstacleSet {
 public:
  struct Options {
    double search_radius_m = 5.0;  // points farther from the robot are dropped
    double bucket_size_m = 0.5;
    // < 0 keeps every scan endpoint.
    double dynamic_exclusion_margin_m = 0.15;
    bool include_dynamic_obstacles = true;
    // Prediction of the dynamic obstacles: constant velocity when
    // acceleration_horizon_s is 0; otherwise their acceleration is applied
    // for that long (the speed capped at max(current speed,
    // max_predicted_speed_mps)), then the velocity is held.
    double acceleration_horizon_s = 0.0;
    double max_predicted_speed_mps = 1.2;
    // Set: the people walking are predicted by a social-force rollout of
    // everyone (SocialRollout) over social_horizon_s in steps of
    // social_step_s, then at their last predicted velocity. Held by value,
    // so that a planner's copy (LocalPlanner::Clone) owns its own.
    std::optional<planning::SocialPrediction> social;
    double social_horizon_s = 3.0;
    double social_step_s = 0.1;
  };

  // `input` must be valid (non-null pointers), as LocalPlanner::Plan ensures.
  void Build(const LocalPlanInput& input, const Options& options);

  int size() const { return static_cast<int>(points_.size()); }
  const Vec2& point(int i) const { return points_[i]; }
  double radius(int i) const { return radii_[i]; }
  const std::vector<DynamicObstacle>& dynamic() const { return dynamic_; }

  // The point with the smallest surface distance to q, if that distance is
  // below max_dist_m; -1 otherwise. `surface_dist` may be null.
  int Nearest(const Vec2& q, double max_dist_m, double* surface_dist) const;

  // Footprint clearance (negative: overlap) of a disc of `footprint_radius_m`
  // at q: from the static points, and from the dynamic obstacles at their
  // prediction (Predicted) for time t (seconds from now) while
  // t <= prediction_horizon_s. Static points farther than
  // footprint_radius_m + 1 m are not searched (clearance capped there).
  double Clearance(const Vec2& q, double t, double footprint_radius_m,
                   double prediction_horizon_s) const;
  // The static part of Clearance alone (capped at 1 m). It changes by at
  // most the distance q moves.
  double StaticClearance(const Vec2& q, double footprint_radius_m) const;
  // The same from the dynamic obstacles only (their predicted positions at
  // t) that move at least min_speed_mps; +infinity when there are none.
  double DynamicClearance(const Vec2& q, double t, double footprint_radius_m,
                          double min_speed_mps = 0.0) const;

  // Where dynamic obstacle dynamic()[i] is predicted to be t seconds from
  // now.
  Vec2 Predicted(int i, double t) const;
  // Where TEB's and MPC's optimiser costs put dynamic()[i] at t: Predicted
  // when Options::social is set (so the plan is shaped by the same
  // prediction it is checked against), else at constant velocity (the
  // original planners' model; the acceleration prediction is for the
  // checks and the evasive layer only).
  Vec2 CostPredicted(int i, double t) const;

  // The nearest points left and right of the line through q along
  // `heading` (rad) within max_dist_m (surface distance); -1 when none.
  void NearestLeftRight(const Vec2& q, double heading, double max_dist_m,
                        int* left, int* right) const;

 private:
  void Add(const Vec2& p, double r);
  void BuildIndex();
  // Visits the points of every bucket overlapping the square around q.
  template <typename Visitor>
  void ForEachNear(const Vec2& q, double reach, Visitor&& visit) const;

  Options options_;
  Vec2 origin_ = Vec2::Zero();  // lower-left corner of bucket (0, 0)
  int buckets_per_side_ = 0;
  double max_radius_ = 0.0;
  std::vector<Vec2> points_;  // sorted by bucket after BuildIndex
  std::vector<double> radii_;
  std::vector<int> bucket_start_;  // CSR offsets, size buckets^2 + 1
  std::vector<DynamicObstacle> dynamic_;
  // Per dynamic obstacle: max(|velocity|, max_predicted_speed_mps).
  std::vector<double> speed_cap_;
  // Options::social: rolled_[k][i], dynamic obstacle i at (k + 1) steps
  // (used for those walking).
  std::vector<std::vector<Vec2>> rolled_;
  // Scratch for BuildIndex.
  std::vector<Vec2> raw_points_;
  std::vector<double> raw_radii_;
  std::vector<int> raw_bucket_;
};

}  // namespace aio
