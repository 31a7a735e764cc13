#pragma once
// Planar value types shared by every floor: poses, twists, discs.

#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace aio {

using Vec2 = Eigen::Vector2d;

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  // In range already (the common case): what fmod would give, without it.
  if (const double b = a + M_PI; b > 0.0 && b < 2.0 * M_PI) return b - M_PI;
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // rad, world frame

  Vec2 position() const { return Vec2(x, y); }
};

// Body-frame command / velocity of a differential-drive robot.
struct Twist {
  double v = 0.0;  // m/s, forward
  double w = 0.0;  // rad/s, counter-clockwise
};

// One step of the unicycle at `c` over dt, the heading taken at the step's
// middle (second-order accurate on the arc); the heading is not wrapped.
inline void AdvanceMidpoint(const Twist& c, double dt, double* x, double* y,
                            double* theta) {
  const double mid = *theta + 0.5 * c.w * dt;
  *x += c.v * std::cos(mid) * dt;
  *y += c.v * std::sin(mid) * dt;
  *theta += c.w * dt;
}

// A moving disc as perceived or simulated (pedestrian or obstacle).
struct DynamicObstacle {
  Vec2 position = Vec2::Zero();  // m, world frame
  Vec2 velocity = Vec2::Zero();  // m/s, world frame
  double radius = 0.3;           // m
  // m/s^2, world frame, over the last control period; zero when unknown.
  Vec2 acceleration = Vec2::Zero();
};

using Path2 = std::vector<Pose2>;

inline double Distance(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace aio
