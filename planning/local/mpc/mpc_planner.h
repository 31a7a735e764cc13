#pragma once
// MPC: nonlinear model-predictive control of the unicycle, solved with
// Ceres each call (see mpc_costs.h for the formulation and why single
// shooting). Each call: gather obstacles (costmap outline and scan points
// near the robot, dynamic obstacles with constant-velocity prediction),
// take the global path up to the subgoal as the reference, warm start from
// the previous solution shifted by the time since it was computed (or from
// a pure-pursuit rollout), solve for the controls under hard velocity
// bounds, check the first predicted steps for collisions and command the
// first control, clamped to the robot's limits. A stalled solution is
// re-solved along a detour beside the path, or, without one or once the
// robot has not moved for stuck_time_s, with the static clearance cut to
// squeeze_min_obstacle_dist_m (narrow gaps).
//
// Infeasible (solver failure, non-finite values, or a collision within the
// first feasibility_check_steps): termination kInfeasible, the warm start
// is dropped, and the command is a decelerating stop — or, with `evasion`
// (on by default), a step aside from a pedestrian coming at the robot. A
// feasible solution whose first control, held, would pass within
// evasion.guard_clearance_m of a moving pedestrian is overridden by an
// evasive command (kEvasive); see planning/local/common/evasion.h.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "planning/local/local_planner.h"
#include "planning/local/mpc/mpc_config.pb.h"
#include "planning/local/mpc/mpc_costs.h"
#include "planning/local/common/local_obstacles.h"
#include "planning/local/common/path_window.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class MpcPlanner : public LocalPlanner {
 public:
  // InvalidArgument naming the field when config.mpc() is out of range.
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<MpcPlanner>(*this);
  }

  void Reset() override {
    controls_.clear();
    detour_.reset();
    reference_lead_m_ = 0.0;
    checkpoint_time_s_ = -1.0;
  }

 private:
  MpcPlanner(std::string name, const RobotModel& robot,
             const planning::MpcConfig& config);

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  struct Solution {
    std::vector<double> controls;  // 2 per step
    double cost = 0.0;
    int iterations = 0;
    bool failed = false, converged = false;
  };

  // Initial controls: the previous solution shifted in time, or a
  // pure-pursuit rollout along the path.
  std::vector<double> InitialControls(const LocalPlanInput& input,
                                      const PathWindow& path) const;
  std::vector<double> PurePursuit(const LocalPlanInput& input,
                                  const PathWindow& path) const;
  // Solves from `initial` (clamped into the bounds);
  // static_min_obstacle_dist_m >= 0 replaces min_obstacle_dist_m for the
  // static obstacles.
  Solution Solve(const LocalPlanInput& input, const PathWindow& path,
                 std::vector<double> initial,
                 double static_min_obstacle_dist_m = -1.0) const;
  // The path to follow: the global path, or the detour while one is on.
  PathWindow Route(const LocalPlanInput& input);
  // When `best` stalls, solves along detours on either side and keeps the
  // cheaper (and the detour) in `best`; without a detour, tries squeezing
  // (MpcConfig.squeeze_min_obstacle_dist_m).
  void BreakSymmetry(const LocalPlanInput& input, const PathWindow& path,
                     bool stuck, Solution* best);
  // Updates the checkpoint; true if the robot is stuck (see stuck_time_s).
  bool Stuck(const LocalPlanInput& input);
  // Re-solves `best` with squeeze_min_obstacle_dist_m; kept if it advances
  // at least 2 * stall_progress_m.
  void Squeeze(const LocalPlanInput& input, const PathWindow& path,
               Solution* best) const;
  // The solution advances less than factor * stall_progress_m along the
  // path (or half the rest of it).
  bool Stalled(const LocalPlanInput& input, const PathWindow& path,
               const Solution& s, double factor = 1.0) const;
  // A free point beside the path ahead of the robot on `side` (+1 left).
  bool DetourPoint(const LocalPlanInput& input, const PathWindow& path,
                   double side, Vec2* q) const;
  mpc::StateTerms Terms(const LocalPlanInput& input, const PathWindow& path,
                        double static_min_obstacle_dist_m) const;
  bool Feasible(const mpc::Rollout& roll, const Costmap& costmap) const;
  LocalPlanResult Stop(const LocalPlanInput& input) const;

  planning::MpcConfig config_;
  LocalObstacleSet obstacles_;
  LocalObstacleSet::Options obstacle_options_;
  std::vector<double> controls_;  // last solution, 2 per step
  double controls_time_s_ = 0.0;
  std::optional<Vec2> detour_;             // waypoint of the detour in use
  Vec2 detour_direction_ = Vec2::UnitX();  // path direction there
  Vec2 detour_start_ = Vec2::Zero();       // robot when it was made
  double reference_lead_m_ = 0.0;  // QUADRATIC reference ahead of the robot
  double last_call_s_ = -1.0;
  // Where the robot was when it last had moved stall_progress_m (for
  // stuck_time_s); time < 0: not yet set.
  Vec2 checkpoint_ = Vec2::Zero();
  double checkpoint_time_s_ = -1.0;
};

}  // namespace aio
