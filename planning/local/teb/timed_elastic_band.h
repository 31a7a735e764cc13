#pragma once
// The timed elastic band: poses s_0..s_n (x, y, theta) and the time
// intervals dt_0..dt_{n-1} between them (Roesmann et al. 2012). Pose 0 is
// the robot, pose n the band's goal. Storage is contiguous so that Ceres can
// use each pose (3 doubles) and each interval (1 double) as a parameter
// block; pointers stay valid until the band is resized.

#include <array>
#include <vector>

#include "core/geometry.h"

namespace aio {

class TimedElasticBand {
 public:
  using PoseBlock = std::array<double, 3>;  // x, y, theta

  bool empty() const { return poses_.empty(); }
  int size() const { return static_cast<int>(poses_.size()); }
  void Clear();

  PoseBlock& pose(int i) { return poses_[i]; }
  const PoseBlock& pose(int i) const { return poses_[i]; }
  double& dt(int i) { return dts_[i]; }
  double dt(int i) const { return dts_[i]; }
  Pose2 Pose(int i) const { return {poses_[i][0], poses_[i][1], poses_[i][2]}; }
  const Pose2 Back() const { return Pose(size() - 1); }
  // Time from pose 0 to pose i.
  double TimeAt(int i) const;
  double TotalTime() const { return TimeAt(size() - 1); }

  // Poses every `spacing_m` along the polyline start -> waypoints (the last
  // waypoint is the goal position), headings along the polyline, the goal
  // heading `goal_theta`. Intervals: the time the motion needs at the
  // velocity limits. At least min_samples poses.
  void InitAlongPolyline(const Pose2& start, const std::vector<Vec2>& waypoints,
                         double goal_theta, double spacing_m, double v_max_mps,
                         double w_max_radps, double dt_min_s, int min_samples);

  // Warm start: drops the poses the robot has passed (the nearest of the
  // first few poses becomes pose 0) and idle leading intervals, moves pose
  // 0 to `start` and shortens the first interval by the part of it the
  // robot has covered. False (band unchanged) when the robot is farther
  // than max_deviation_m from all of them, i.e. the band no longer
  // describes the robot's situation.
  bool PruneToStart(const Pose2& start, int min_samples,
                    double max_deviation_m);
  void SetGoal(const Pose2& goal) {
    poses_.back() = {goal.x, goal.y, goal.theta};
  }

  // Inserts a pose in the middle of every interval above dt_ref + hyst and
  // merges every interval below dt_ref - hyst with its successor, keeping
  // min_samples <= size <= max_samples.
  void AutoResize(double dt_ref_s, double dt_hysteresis_s, int min_samples,
                  int max_samples);

  // Inserts pose `p` before index i with interval dt before it.
  void Insert(int i, const PoseBlock& p, double dt_before);

  bool AllFinite() const;

 private:
  // Segment i -> i+1 neither moves nor turns.
  bool IsIdle(int i) const;
  // Fraction of segment 0 that pose p has covered, in [0, 0.9].
  double ProgressAlongFirstSegment(const Pose2& p) const;

  std::vector<PoseBlock> poses_;
  std::vector<double> dts_;
};

// Mean of two headings on the circle.
double AverageAngle(double a, double b);

}  // namespace aio
