#pragma once
// The switch's view of one moment, as the paper defines it: the static
// scan (rays against the known map from the localized pose), the dynamic
// scan (eq. 1: the sensor beam where it differs from the static one, else
// beyond range), the goal and subgoal in polar form and the velocity, plus
// the scalar features rule switches test. The same function builds it in
// deployment (SwitchingPlanner) and in training (learning/env), from the
// navigation stack's frame.

#include "core/geometry.h"
#include "core/scan.h"
#include "planning/local/local_planner.h"

namespace aio {

inline constexpr double kDynamicGroupJumpM = 0.5;

struct SwitchObservation {
  // Borrowed from the caller for the duration of the decision.
  const Scan* static_scan = nullptr;
  const Scan* dynamic_scan = nullptr;
  Pose2 pose;                    // localized, world frame
  Vec2 goal = Vec2::Zero();      // world frame
  Vec2 subgoal = Vec2::Zero();   // world frame
  Twist velocity;                // body frame
  // Polar form in the robot frame (rho m, theta rad in (-pi, pi]).
  double goal_rho_m = 0, goal_theta_rad = 0;
  double subgoal_rho_m = 0, subgoal_theta_rad = 0;
  // Features.
  double nearest_dynamic_m = 0;  // min of the dynamic scan
  double nearest_static_m = 0;   // min of the static scan
  int dynamic_beams = 0;         // dynamic beams within the lidar range
  // Runs of neighbouring dynamic beams (the scan wraps round), split where
  // the range jumps by more than kDynamicGroupJumpM: about the people in view.
  int dynamic_groups = 0;
};

// Builds the observation of `input` with the given scans (which must
// outlive it; both must be non-empty).
SwitchObservation MakeSwitchObservation(const LocalPlanInput& input,
                                        const Scan& static_scan,
                                        const Scan& dynamic_scan);

// The smallest clearance (centre distance less the person's radius) between
// the robot, driving on at input.velocity's (v, w) from input.pose, and
// each of input.obstacles walking on at constant velocity, at t = 0,
// step_s, ..., horizon_s; infinity when there are none (or no list).
// With min_crossing_angle_rad > 0 only the people whose velocity's line
// meets the robot's heading at that angle or more count (the standing
// ones not).
double PredictedClearance(const LocalPlanInput& input, double horizon_s,
                          double step_s, double min_crossing_angle_rad = 0.0);

}  // namespace aio
