#pragma once
// A safety filter behind any local planner: the planner's command is rolled
// out for a short horizon against the scan (returns taken as static) and
// the pedestrians the planner is given (constant velocity); when the
// rollout comes closer than `min_clearance_m` to a pedestrian or
// `min_static_clearance_m` to a return (and closer than the robot already
// is), the command is slowed down along the same
// arc; when even stopping does not keep clear, the admissible command of
// the velocity window nearest the planned one is taken, and when there is
// none (someone walks into the robot), the one keeping the largest
// clearance. With `dodge {}` it also steps out of the way of people who
// walk into the robot, seen a few seconds ahead (DodgeConfig); with
// `cross_behind {}` it slows down or waits for people crossing the way
// (CrossBehindConfig). With `keep_wall_margin: true` walls and people are
// judged apart, so that neither a person close by nor a dodge brings the
// robot within the static margin of a wall.
//
// Turned on per planner by `safety {}` in its LocalPlannerConfig; the
// registry (local_planner_registry.cc) wraps the built planner. The
// filtered planner keeps the inner planner's name, so results, switch
// candidate lists and models see the same label. It is a velocity filter,
// not a planner: it never steers towards the goal on its own.

#include <memory>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/robot_model.h"
#include "core/scan.h"
#include "planning/local/local_planner.h"
#include "planning/local/safety/safety_filter_config.pb.h"

namespace aio {

// Checks a SafetyFilterConfig; InvalidArgument names the field and value.
absl::Status CheckSafetyFilterConfig(const planning::SafetyFilterConfig& config);

// What the filter decided for one command.
struct SafetyDecision {
  Twist command;            // the command to apply
  bool intervened = false;  // differs from the planner's command
  // Predicted smallest clearance of `command` on the pedestrian scale (a
  // return at d counts as d + min_clearance_m - min_static_clearance_m).
  double clearance_m = 0.0;
  // Set when the command is a dodge's (config.dodge): the direction it
  // drives off in, robot frame.
  std::optional<double> dodge_heading_rad;
  // The command was slowed down (or stopped) to let someone cross first
  // (config.cross_behind).
  bool waited = false;
};

// What the caller knows beyond the scan and the people (robot frame).
struct FilterHints {
  // Where a dodge should lean: the planner passes the subgoal's direction.
  double preferred_heading_rad = 0.0;
  // The dodge under way (the last decision's dodge_heading_rad, turned
  // into the current robot frame): kept while it keeps clear, so that the
  // robot does not swing between directions.
  std::optional<double> dodge_heading_rad;
  // False: do not wait for people crossing (config.cross_behind) in this
  // call; the planner clears it after max_wait_s of waiting.
  bool allow_cross_behind = true;
};

// The filter itself, on robot-frame data: `scan` in the robot frame, and
// `obstacles` in the world frame with the robot at `pose`.
// `hints` steer a dodge (config.dodge) and are unused without one.
SafetyDecision FilterCommand(const planning::SafetyFilterConfig& config,
                             const RobotModel& robot, const Pose2& pose,
                             const Scan& scan,
                             const std::vector<DynamicObstacle>& obstacles,
                             const Twist& planned, const FilterHints& hints = {});

class SafetyFilteredPlanner : public LocalPlanner {
 public:
  // `config` must have passed CheckSafetyFilterConfig.
  SafetyFilteredPlanner(std::unique_ptr<LocalPlanner> inner,
                        const planning::SafetyFilterConfig& config);

  void Reset() override {
    inner_->Reset();
    dodge_heading_world_.reset();
    waiting_since_s_.reset();
    no_wait_until_s_ = -1e300;
  }
  void Reseed(uint64_t episode_seed) override { inner_->Reseed(episode_seed); }
  std::unique_ptr<LocalPlanner> Clone() const override;

  const LocalPlanner& inner() const { return *inner_; }
  // Calls in which the filter changed the command (since construction).
  int64_t interventions() const { return interventions_; }

 private:
  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  std::unique_ptr<LocalPlanner> inner_;
  planning::SafetyFilterConfig config_;
  int64_t interventions_ = 0;
  // The dodge under way, world frame (heading), if any.
  std::optional<double> dodge_heading_world_;
  // Crossing behind (config.cross_behind): since when the robot has been
  // waiting, and until when it does not wait again after max_wait_s.
  std::optional<double> waiting_since_s_;
  double no_wait_until_s_ = -1e300;
};

}  // namespace aio
