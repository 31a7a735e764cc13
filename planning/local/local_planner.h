#pragma once
// The one interface every local planner implements: model-based (DWA, TEB,
// MPC), learned (DRL, RLCA, CADRL, in learning/) and trivial baselines.
//
// Contract:
//  - Built only by its factory (see local_planner_registry.h); never
//    half-built.
//  - Plan() validates its input once, then calls the private DoPlan(); a
//    planner may therefore assume a valid input in DoPlan().
//  - Plan() is called on demand (10 Hz when selected; not at all when not
//    selected). A planner that was not called for a while must cope: it
//    keeps warm starts but checks them against the current state.
//  - An infeasible problem is a result (termination kInfeasible with a safe
//    command), not an error. Errors are for invalid input only.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "core/geometry.h"
#include "core/robot_model.h"
#include "core/scan.h"
#include "perception/costmap.h"

namespace aio {

class WorldLookahead;  // planning/switch/world_lookahead.h

// Everything a local planner may look at, for one call. Pointers are
// borrowed for the duration of the call and must be non-null.
struct LocalPlanInput {
  double time_s = 0.0;            // simulation time of this call
  Pose2 pose;                     // localized robot pose, world frame
  Twist velocity;                 // current body velocity
  const Scan* scan = nullptr;     // sensor scan (robot frame)
  const Costmap* costmap = nullptr;  // static map, inflated
  const Path2* global_path = nullptr;  // may be empty (no plan yet)
  Pose2 subgoal;                  // look-ahead point on the global path
  Pose2 goal;                     // final goal
  // Dynamic obstacles known to the planner (tracked or, for CADRL-style
  // planners, ground truth from the simulator); may be empty.
  const std::vector<DynamicObstacle>* obstacles = nullptr;
  // Optional (may be null): the static scan (rays against the known map
  // from `pose`) and the dynamic scan computed from it, as the navigation
  // stack makes them. A switching planner uses them for its observation
  // and renders them itself when they are missing.
  const Scan* static_scan = nullptr;
  const Scan* dynamic_scan = nullptr;
  // Optional (may be null): the simulated world this call is made in, for
  // look-ahead switches (the oracle). Set by the episode loop; every other
  // planner ignores it, and it is null inside a look-ahead rollout.
  WorldLookahead* lookahead = nullptr;
};

enum class PlanTermination {
  kOk,           // converged / best sample found
  kApproximate,  // usable but not converged (iteration limit)
  kTimeout,      // time budget hit; command is the best so far
  kInfeasible,   // no admissible command; command is a safe stop
  kEvasive,      // a plan was found, but the command steps aside from a
                 // dynamic obstacle it passes too close to (TEB/MPC evasion)
  kFiltered,     // the safety filter behind the planner changed its command
                 // (planning/local/safety/safety_filter.h)
};

absl::string_view PlanTerminationName(PlanTermination t);

struct LocalPlanResult {
  Twist command;                 // within the robot's limits
  std::vector<Pose2> trajectory;  // predicted poses, world frame
  PlanTermination termination = PlanTermination::kOk;
  double solve_ms = 0.0;  // wall time of DoPlan, filled by Plan()
  int iterations = 0;     // solver iterations / samples evaluated
  // The planner that produced `command`: this planner's name(), or for a
  // switching planner the name of the candidate that drove this call.
  // Filled by Plan() when DoPlan leaves it empty; points into a planner
  // that outlives the result.
  absl::string_view driven_by;
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;

  // Validates `input`, runs DoPlan and fills `solve_ms`. InvalidArgument
  // when a pointer is null or a pose or velocity is not finite. Scan
  // ranges that are NaN, infinite or negative reach DoPlan as range_max
  // ("no return"), so DoPlan may assume finite ranges in [0, range_max].
  absl::StatusOr<LocalPlanResult> Plan(const LocalPlanInput& input);

  // Drops warm starts and internal state (new episode).
  virtual void Reset() {}
  // The episode's seed, given after Reset(); planners that draw random
  // numbers (the random switch) seed from it, all others ignore it.
  virtual void Reseed(uint64_t /*episode_seed*/) {}

  // Called by a switching planner (reset_on_switch) when this planner is
  // handed the robot: drops what was planned before (warm starts); by
  // default all of Reset(). Memory Observe() keeps up to date is kept.
  virtual void TakeOver() { Reset(); }
  // Shown the input of a call in which another planner drives (a switching
  // planner's idle candidates, every call): a planner that remembers the
  // scene (the lattice's record of where each person walked) keeps that
  // memory up to date, so that it plans as well when handed the robot as
  // if it had driven all along. Does nothing by default.
  virtual void Observe(const LocalPlanInput& /*input*/) {}

  // A copy with the same configuration and internal state (warm starts,
  // scan histories, switch state): what a look-ahead rollout drives so
  // that this planner is left untouched.
  virtual std::unique_ptr<LocalPlanner> Clone() const = 0;

  // The label used in results ("dwa", "teb", ...).
  const std::string& name() const { return name_; }
  // Plan() calls that passed validation (a copy keeps its original's count).
  int64_t calls() const { return calls_; }
  const RobotModel& robot() const { return robot_; }

 protected:
  LocalPlanner(std::string name, const RobotModel& robot)
      : name_(std::move(name)), robot_(robot) {}

 private:
  virtual LocalPlanResult DoPlan(const LocalPlanInput& input) = 0;

  std::string name_;
  RobotModel robot_;
  int64_t calls_ = 0;
};

// Clamps a command to the robot's velocity limits and to what the
// acceleration limits allow from `current` within `dt_s`.
Twist ClampToLimits(const Twist& command, const Twist& current,
                    const RobotModel& robot, double dt_s);

}  // namespace aio
