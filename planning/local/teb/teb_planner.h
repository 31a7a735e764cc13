#pragma once
// TEB: the timed elastic band local planner (Roesmann et al. 2012/2017) on
// Ceres. Each call: gather obstacles (costmap outline + scan endpoints near
// the robot, dynamic obstacles with constant-velocity prediction), choose
// the band's end (the subgoal, or the point max_lookahead_dist_m along the
// global path), warm start from the previous band (prune the passed poses)
// or initialise along the global path, optimise (TebOptimizer), check the
// first poses for collisions and command the velocity implied by the first
// two poses, clamped to the robot's limits.
//
// Infeasible (solver failure, NaNs, a collision among the first
// feasibility_check_no_poses poses, or a band through a wall anywhere):
// termination kInfeasible, the band is dropped, and the command is a
// decelerating stop — or, with `evasion` (on by default), a step aside
// when a pedestrian is coming at the robot. With evasion, a feasible band
// whose command, held, would pass within evasion.guard_clearance_m of a
// moving pedestrian is overridden by an evasive command (kEvasive); see
// planning/local/common/evasion.h.
//
// With enable_homotopy_class_planning, candidate bands are also initialised
// around the nearest obstacles on either side and the cheapest wins. A
// warm-started band that mostly reverses (reversing_band_fraction) is also
// compared with a fresh band along the global path.

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "planning/local/local_planner.h"
#include "planning/local/common/local_obstacles.h"
#include "planning/local/teb/teb_config.pb.h"
#include "planning/local/teb/teb_optimizer.h"
#include "planning/local/teb/timed_elastic_band.h"
#include "proto/local_planner_config.pb.h"

namespace aio {

class TebPlanner : public LocalPlanner {
 public:
  // InvalidArgument naming the field when config.teb() is out of range.
  static absl::StatusOr<std::unique_ptr<LocalPlanner>> Create(
      const proto::LocalPlannerConfig& config, const RobotModel& robot);
  std::unique_ptr<LocalPlanner> Clone() const override {
    return std::make_unique<TebPlanner>(*this);
  }

  void Reset() override;

 private:
  // Where the band ends and what pulls it along the global path.
  struct BandGoal {
    Pose2 pose;
    std::vector<Vec2> polyline;  // robot -> end along the path (end last)
    std::vector<Vec2> via_points;
    bool zero_velocity = false;
  };
  struct Candidate {
    TimedElasticBand band;
    TebSolveStats stats;
    double cost = 0.0;
    bool blocked = false;  // runs through a static or scan obstacle
  };

  TebPlanner(std::string name, const RobotModel& robot,
             const planning::TebConfig& config);

  LocalPlanResult DoPlan(const LocalPlanInput& input) override;

  BandGoal ComputeBandGoal(const LocalPlanInput& input) const;
  void InitBand(const Pose2& start, const std::vector<Vec2>& polyline,
                double goal_theta, TimedElasticBand* band) const;
  // Warm start from band_ when it still fits, else a fresh band.
  void PrepareBand(const LocalPlanInput& input, const BandGoal& goal);
  // Optimises band_ and, when the homotopy settings ask for it, the
  // alternatives; keeps the best in band_. Returns the stats of the kept
  // band; adds all solver iterations to `iterations`.
  TebSolveStats OptimizeCandidates(const LocalPlanInput& input,
                                   const BandGoal& goal,
                                   const TebProblem& problem, int* iterations);
  // Initial polylines of the alternatives: along the global path afresh,
  // and around `where` (on the band at time `when`, heading `dir`) on
  // either side.
  std::vector<std::vector<Vec2>> AlternativePolylines(
      const LocalPlanInput& input, const BandGoal& goal, const Vec2& where,
      const Vec2& dir, double when) const;
  // Footprint clearance from static and scan obstacles at p.
  double StaticClearance(const Vec2& p) const;
  // The band sample (beyond pose 0) with the smallest clearance below
  // `threshold` from static and scan obstacles (and, with `dynamic`, from
  // the dynamic ones at the sample's time); with threshold <= 0, the first
  // blockage along the band.
  bool FindContact(const TimedElasticBand& band, double threshold, bool dynamic,
                   Vec2* where, Vec2* dir, double* when) const;
  // Footprint clearance from static, scan and (at time t) dynamic obstacles.
  double Clearance(const Vec2& p, double t) const;
  bool Feasible(const TimedElasticBand& band, const Costmap& costmap) const;
  // Fraction of the band's length driven against the pose headings.
  static double ReversingFraction(const TimedElasticBand& band);
  Twist BandCommand(const TimedElasticBand& band) const;
  LocalPlanResult Stop(const LocalPlanInput& input) const;

  planning::TebConfig config_;
  TebOptimizer optimizer_;
  LocalObstacleSet obstacles_;
  LocalObstacleSet::Options obstacle_options_;
  TimedElasticBand band_;
};

}  // namespace aio
