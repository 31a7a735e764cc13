#pragma once
// Kinematic motion of the dynamic obstacles, advanced once per control
// period (the World interpolates MuJoCo's obstacle geoms across the physics
// substeps). Models (proto::MotionModel):
// - RANDOM_WALK: constant speed, heading diffusing by
//   N(0, turn_stddev_radps * sqrt(dt)); a step that would touch a wall is not
//   taken and the heading turns around (pi +- U(pi/2)).
// - WAYPOINTS: constant speed straight to the current waypoint, then the next
//   (waypoint_mode 0 cycles, 1 picks a random other one).
// - SOCIAL_FORCE (Helbing & Molnar): dv/dt = f_desired (v0 e - v) / tau
//   + f_obstacle exp(-(d_wall - r) / sigma) n_wall
//   + f_social sum_j A exp((r + r_j - d_j) / B) n_j
//   + f_robot A exp((r + r_robot - d_robot) / B) n_robot,
//   |v| <= v0, with SocialForceSpec's tau, sigma, A (social_strength) and B
//   (social_range_m); terms below 1e-3 A (d - r_sum > B ln 1000) are skipped.
//   A waypoint counts as reached within waypoint_radius_m. The model runs
//   on pedestrian time: a step of dt advances it by time_scale * dt, and
//   velocities() reports the resulting motion per simulated second.
// Every model keeps discs out of the static walls (a blocked step slides
// along the free axis or is not taken). An obstacle stands still until its
// start_delay_s has passed. Deterministic given the RNG.

#include <random>
#include <vector>

#include "core/geometry.h"
#include "proto/experiment_spec.pb.h"
#include "sim/distance_field.h"
#include "sim/episode_layout.h"

namespace aio {

class ObstacleMotion {
 public:
  // `field` must outlive this object.
  ObstacleMotion(const DistanceField* field, const proto::ObstacleSpec& spec,
                 double robot_radius_m);

  void Reset(const std::vector<ObstacleLayout>& layouts);
  // Takes over `other`'s obstacles and their motion state; keeps this
  // object's distance field (the same map, for a World's look-ahead copy).
  void CopyStateFrom(const ObstacleMotion& other) {
    const DistanceField* field = field_;
    *this = other;
    field_ = field;
  }

  // Advances every obstacle by dt; time_s is the time at the step's start.
  void Advance(double dt, double time_s, const Vec2& robot_position,
               std::mt19937_64* rng);

  int size() const { return static_cast<int>(positions_.size()); }
  const std::vector<Vec2>& positions() const { return positions_; }
  const std::vector<Vec2>& velocities() const { return velocities_; }
  const std::vector<double>& radii() const { return radii_; }

 private:
  Vec2 SocialAcceleration(int i, const Vec2& robot_position) const;
  void AdvanceWaypoint(int i, std::mt19937_64* rng);
  // Moves obstacle i by delta unless that would put it into a wall; returns
  // false when it could not move at all.
  bool MoveClear(int i, const Vec2& delta);

  const DistanceField* field_;
  proto::ObstacleSpec spec_;
  double robot_radius_m_;
  std::vector<ObstacleLayout> layouts_;
  std::vector<Vec2> positions_, velocities_;
  // Social force: the model's own velocity, per second of pedestrian time.
  std::vector<Vec2> walking_velocities_;
  std::vector<double> radii_, headings_;
  std::vector<int> waypoint_index_;
  std::vector<Vec2> acceleration_;  // scratch
};

}  // namespace aio
