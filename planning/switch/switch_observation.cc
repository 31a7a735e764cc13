#include "planning/switch/switch_observation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace aio {
namespace {

void Polar(const Pose2& pose, const Vec2& target, double* rho, double* theta) {
  const Vec2 d = target - pose.position();
  *rho = d.norm();
  *theta = WrapAngle(std::atan2(d.y(), d.x()) - pose.theta);
}

}  // namespace

SwitchObservation MakeSwitchObservation(const LocalPlanInput& input,
                                        const Scan& static_scan,
                                        const Scan& dynamic_scan) {
  SwitchObservation o;
  o.static_scan = &static_scan;
  o.dynamic_scan = &dynamic_scan;
  o.pose = input.pose;
  o.goal = input.goal.position();
  o.subgoal = input.subgoal.position();
  o.velocity = input.velocity;
  Polar(o.pose, o.goal, &o.goal_rho_m, &o.goal_theta_rad);
  Polar(o.pose, o.subgoal, &o.subgoal_rho_m, &o.subgoal_theta_rad);
  o.nearest_static_m = static_scan.range_max_m;
  for (float r : static_scan.ranges) {
    o.nearest_static_m = std::min<double>(o.nearest_static_m, r);
  }
  // The dynamic scan's "nothing dynamic" fill lies beyond range_max.
  o.nearest_dynamic_m = dynamic_scan.ranges.empty()
                            ? dynamic_scan.range_max_m
                            : *std::min_element(dynamic_scan.ranges.begin(),
                                                dynamic_scan.ranges.end());
  const std::vector<float>& d = dynamic_scan.ranges;
  const size_t n = d.size();
  auto dynamic = [&](size_t i) { return d[i] <= dynamic_scan.range_max_m; };
  for (size_t i = 0; i < n; ++i) {
    if (!dynamic(i)) continue;
    ++o.dynamic_beams;
    // A group starts where the beam before (round the scan) is not
    // dynamic or reads a range more than kDynamicGroupJumpM away.
    const size_t before = (i + n - 1) % n;
    if (!dynamic(before) || std::abs(d[before] - d[i]) > kDynamicGroupJumpM) ++o.dynamic_groups;
  }
  // Every beam dynamic and no jump anywhere: one thing all round.
  if (o.dynamic_groups == 0 && o.dynamic_beams > 0) o.dynamic_groups = 1;
  return o;
}

double PredictedClearance(const LocalPlanInput& input, double horizon_s,
                          double step_s, double min_crossing_angle_rad) {
  double best = std::numeric_limits<double>::infinity();
  if (input.obstacles == nullptr || input.obstacles->empty()) return best;
  // |cos| of the angle between a person's walking line and the heading's
  // at most this: crossing steeply enough.
  const double max_abs_cos = std::cos(min_crossing_angle_rad);
  const Vec2 forward(std::cos(input.pose.theta), std::sin(input.pose.theta));
  std::vector<const DynamicObstacle*> counted;
  for (const DynamicObstacle& o : *input.obstacles) {
    if (min_crossing_angle_rad > 0) {
      const double speed = o.velocity.norm();
      if (speed <= 0 || std::abs(o.velocity.dot(forward)) > max_abs_cos * speed) continue;
    }
    counted.push_back(&o);
  }
  double x = input.pose.x, y = input.pose.y, heading = input.pose.theta;
  const int steps = static_cast<int>(std::floor(horizon_s / step_s + 1e-9));
  for (int k = 0; k <= steps && !counted.empty(); ++k) {
    const double t = k * step_s;
    for (const DynamicObstacle* o : counted) {
      const Vec2 person = o->position + o->velocity * t;
      best = std::min(best, (person - Vec2(x, y)).norm() - o->radius);
    }
    AdvanceMidpoint(input.velocity, step_s, &x, &y, &heading);
  }
  return best;
}

}  // namespace aio
