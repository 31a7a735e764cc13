#pragma once
// The part of the global path a local optimiser follows: a polyline that
// starts at the robot, continues along the global path from the robot's
// projection and ends at the subgoal (or earlier, at a length limit), with
// arc-length and closest-point queries. Without a global path it is the
// straight line to the subgoal. Shared by TEB and MPC.

#include <vector>

#include "core/geometry.h"

namespace aio {

class PathWindow {
 public:
  // `path` may be empty; `max_length_m` > 0.
  PathWindow(const Pose2& robot, const Path2& path, const Pose2& subgoal,
             double max_length_m);

  // Vertices after the robot (the last one is the window's end).
  const std::vector<Vec2>& polyline() const { return polyline_; }
  const Vec2& end() const { return polyline_.back(); }
  double length() const { return cumulative_.back(); }
  // Direction the window arrives at its end with (rad); `fallback` when the
  // window is degenerate.
  double EndHeading(double fallback) const;
  // The point at arc length s from the robot (clamped to [0, length]).
  Vec2 PointAt(double s) const;
  // Closest point of the window to p, its unit tangent and arc length.
  Vec2 Closest(const Vec2& p, Vec2* tangent, double* s) const;

 private:
  Vec2 start_;
  std::vector<Vec2> polyline_;
  std::vector<double> cumulative_;  // arc length at start_, then vertices
};

}  // namespace aio
