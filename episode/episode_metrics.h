#pragma once
// The field's per-episode path-quality and social metrics, each defined
// once, here, as the original's evaluation package (arena-evaluation) and
// social-navigation benchmarks report them. Fed one sample per control
// step (the robot's pose and body velocity after the step, and the
// pedestrians / dynamic obstacles):
//   curvature          mean normalized Menger curvature over consecutive
//                      position triples: 4 area / (|ab| |bc| |ca|) times
//                      (|ab| + |bc|) (0 for collinear or repeated points);
//   roughness          mean 2 area / |ac|^2 over the triples (how far the
//                      middle point leaves the chord; 0 on a straight line;
//                      a reversal, c back near a, makes a triple's value
//                      large, as in the original's definition);
//   angle over length  total absolute heading change / path length (rad/m);
//   mean speed         mean |v| (m/s);
//   jerk               mean |d^3 s / dt^3| of the speed s, by finite
//                      differences of the samples (m/s^3);
//   min pedestrian distance  the smallest gap between the robot's disc and
//                      any obstacle's disc (m; +inf without obstacles);
//   personal-space time  time with some gap below personal_space_m (s);
//   standstill time    time with |v| below standstill_speed_mps (s).
// Triples whose points move less than 1e-6 m are skipped (a robot standing
// still has no curvature), so the metrics depend on the path, not on how
// long the robot waited.

#include <vector>

#include "core/geometry.h"

namespace aio {

struct EpisodeMetricValues {
  double curvature = 0.0;
  double roughness = 0.0;
  double angle_over_length_radpm = 0.0;
  double mean_speed_mps = 0.0;
  double jerk_mps3 = 0.0;
  double min_pedestrian_distance_m = 0.0;
  double personal_space_time_s = 0.0;
  double standstill_time_s = 0.0;
};

class EpisodeMetrics {
 public:
  EpisodeMetrics(double robot_radius_m, double personal_space_m,
                 double standstill_speed_mps)
      : robot_radius_m_(robot_radius_m),
        personal_space_m_(personal_space_m),
        standstill_speed_mps_(standstill_speed_mps) {}

  void Reset();
  // One control step of `dt_s` that ended in this state.
  void Add(double dt_s, const Pose2& pose, const Twist& velocity,
           const std::vector<DynamicObstacle>& obstacles);
  EpisodeMetricValues Values() const;

 private:
  double robot_radius_m_, personal_space_m_, standstill_speed_mps_;
  std::vector<Vec2> path_;  // positions that moved, for the triples
  double length_m_ = 0.0, turn_rad_ = 0.0;
  bool has_pose_ = false;
  Pose2 last_pose_;
  std::vector<double> speeds_;
  double dt_s_ = 0.0;
  double min_gap_m_ = 0.0;
  bool has_gap_ = false;
  double personal_s_ = 0.0, standstill_s_ = 0.0;
};

}  // namespace aio
