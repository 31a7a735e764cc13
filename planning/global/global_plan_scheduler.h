#pragma once
// GlobalPlanScheduler: when to run the global planner, and which path the
// local planners follow meanwhile.
//
// Update() runs the planner (from the robot's pose to the goal) when
//  - it has never run, or the goal moved (the old path is then dropped);
//  - replan_period_s of sim time passed since the last run; or
//  - there is no path and no_path_retry_period_s passed since the last
//    attempt (0: on every Update);
//  - sim time went backwards (a new episode without Reset()).
// A failed run keeps the last good path. Subgoal() samples that path with
// the SubgoalSampler (the goal itself while there is no path).

#include <memory>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "perception/costmap.h"
#include "planning/global/global_planner.h"
#include "planning/global/global_planner_config.pb.h"
#include "planning/global/subgoal_sampler.h"

namespace aio {

class GlobalPlanScheduler {
 public:
  // The planner's and sampler's errors, or InvalidArgument when a period is
  // negative or not finite.
  static absl::StatusOr<GlobalPlanScheduler> Create(
      const planning::GlobalPlannerConfig& config);

  // Returns true when the planner ran during this call.
  bool Update(double time_s, const Costmap& costmap, const Pose2& robot,
              const Pose2& goal);

  bool has_path() const { return !path_.empty(); }
  // The last good path; empty before the first success.
  const Path2& path() const { return path_; }
  // The result of the most recent planner run (status, timing).
  const GlobalPlanResult& last_result() const { return last_result_; }
  int num_plans() const { return num_plans_; }
  int num_failures() const { return num_failures_; }

  Pose2 Subgoal(const Pose2& robot, const Pose2& goal) const {
    return sampler_.Sample(path_, robot, goal);
  }
  const SubgoalSampler& sampler() const { return sampler_; }
  GlobalPlanner& planner() { return *planner_; }

  // New episode: forget the path and the clock.
  void Reset();
  // Takes over `other`'s path, clock and counters (not its planner, which
  // keeps no state between runs): a look-ahead copy of the navigation loop.
  void CopyStateFrom(const GlobalPlanScheduler& other) {
    path_ = other.path_;
    last_result_ = other.last_result_;
    ran_ = other.ran_;
    last_run_s_ = other.last_run_s_;
    last_goal_ = other.last_goal_;
    num_plans_ = other.num_plans_;
    num_failures_ = other.num_failures_;
  }

 private:
  GlobalPlanScheduler(std::unique_ptr<GlobalPlanner> planner,
                      SubgoalSampler sampler, double replan_period_s,
                      double retry_period_s)
      : planner_(std::move(planner)),
        sampler_(sampler),
        replan_period_s_(replan_period_s),
        retry_period_s_(retry_period_s) {}

  bool Due(double time_s, const Pose2& goal) const;

  std::unique_ptr<GlobalPlanner> planner_;
  SubgoalSampler sampler_;
  double replan_period_s_;
  double retry_period_s_;
  Path2 path_;
  GlobalPlanResult last_result_;
  bool ran_ = false;
  double last_run_s_ = 0.0;
  Pose2 last_goal_;
  int num_plans_ = 0;
  int num_failures_ = 0;
};

}  // namespace aio
