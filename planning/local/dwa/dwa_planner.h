#pragma once
// DwaPlanner: the dynamic window approach (Fox, Burgard, Thrun 1997).
//
// Each call: sample (v, w) on a grid over the dynamic window, i.e. the
// current velocity +- acceleration * control_period_s intersected with the
// robot's limits (plus v = 0 and w = 0 when inside it); roll each sample
// out as a unicycle arc for sim_time_s; drop roll-outs whose clearance
// (RolloutClearance: static map, scan points, predicted obstacles) falls
// below min_clearance_m; score the rest (goal heading, goal progress,
// clearance, path alignment, speed; see dwa_config.proto) and command the
// cheapest. If none is admissible the result is kInfeasible with the
// hardest braking the acceleration limits allow and a one-pose trajectory.
//
// Commands always lie inside the dynamic window, so they respect the
// velocity and acceleration limits when Plan() runs every
// control_period_s. Stateless between calls apart from reused buffers.
//
// With use_local_guide (default) the heading and progress costs aim at a
// carrot on a coarse local route around the obstacles of the moment
// (LocalGuide), not at the subgoal itself, so that an obstacle that only
// the scan shows does not trap the robot in front of it.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "planning/local/dwa/local_guide.h"
#include "planning/local/dwa/rollout_clearance.h"
#include "planning/local/local_planner.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class DwaPlanner : public LocalPlanner {
 public:
  // InvalidArgument naming the dwa.* field for bad sample counts, times,
  // weights or distances.
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<DwaPlanner>(*this);
  }

 private:
  DwaPlanner(std::string name, const RobotModel& robot,
             const planning::DwaConfig& config);

  // Per-call quantities shared by every roll-out.
  struct CallContext {
    const LocalPlanInput* input = nullptr;
    Vec2 target = Vec2::Zero();  // the subgoal, or the local guide's carrot
    double start_goal_distance = 0.0;  // robot to target
    double stop_below = 0.0;           // admissibility threshold on clearance
    double reach_m = 0.0;
  };

  struct Best {
    double cost = std::numeric_limits<double>::infinity();
    Twist command;
  };

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;
  // Window, path segments, guide target and obstacles for this call.
  CallContext PrepareCall(const LocalPlanInput& input);
  // Rolls out and scores every w for one v; updates `best`/best_poses_.
  void EvaluateRow(const CallContext& ctx, double v, Best* best,
                   int* iterations);
  void BuildWindow(const Twist& current);
  void SelectPathSegments(const LocalPlanInput& input);
  // Writes steps_ + 1 poses (the start first) of (v, w_window_[w_index])
  // to `out`.
  void Rollout(const Pose2& start, double v, size_t w_index, Pose2* out) const;
  double Score(const CallContext& ctx, double v, double clearance,
               const Pose2& end) const;
  double PathDistance(const Vec2& p) const;
  // Path alignment against the local guide's route instead of the path.
  void UseRouteForAlignment(const std::vector<Vec2>& route);

  planning::DwaConfig config_;
  int steps_ = 0;  // poses per roll-out after the start
  RolloutClearance clearance_;
  LocalGuide guide_;
  std::vector<double> v_window_, w_window_;
  std::vector<double> w_cos_, w_sin_;  // of w * sim_dt_s, per w sample
  double start_cos_ = 1.0, start_sin_ = 0.0;
  // Roll-outs of one v row (w_window_.size() x (steps_ + 1) poses, each
  // starting with the start pose) and the best one so far.
  std::vector<Pose2> row_poses_, best_poses_;
  std::vector<double> times_, step_m_;
  // Global path segments near the robot (a, b pairs).
  std::vector<Vec2> seg_a_, seg_b_;
};

}  // namespace aio
