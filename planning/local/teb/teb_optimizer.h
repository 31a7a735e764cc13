#pragma once
// Builds the Ceres problem of a timed elastic band and runs the original
// TEB loop: per outer iteration, resize the band, associate obstacles with
// poses, solve a few Levenberg-Marquardt iterations, raise the obstacle
// weights. Pose 0 (the robot) is fixed; the last pose's position is fixed
// (its heading too unless free_goal_heading).

#include <memory>
#include <vector>

#include "core/geometry.h"
#include "core/robot_model.h"
#include "planning/local/common/local_obstacles.h"
#include "planning/local/teb/teb_config.pb.h"
#include "planning/local/teb/teb_costs.h"
#include "planning/local/teb/timed_elastic_band.h"

namespace aio {

struct TebProblem {
  const LocalObstacleSet* obstacles = nullptr;  // required
  std::vector<Vec2> via_points;
  Twist start_velocity;
  bool zero_goal_velocity = false;  // else the end velocity is free
};

struct TebSolveStats {
  int iterations = 0;       // LM iterations over all outer iterations
  double final_cost = 0.0;  // Ceres cost after the last outer iteration
  bool usable = true;       // false: the solver failed or produced NaNs
  bool converged = false;   // the last solve met a Ceres tolerance
};

class TebOptimizer {
 public:
  TebOptimizer(const planning::TebConfig& config, const RobotModel& robot);
  // A copy shares nothing: the cost-function pool is scratch and starts
  // empty.
  TebOptimizer(const TebOptimizer& other)
      : config_(other.config_), robot_(other.robot_) {}
  TebOptimizer& operator=(const TebOptimizer&) = delete;

  TebSolveStats Optimize(const TebProblem& problem,
                         TimedElasticBand* band) const;

  // The Ceres cost of `band` under the final outer iteration's weights
  // (no optimisation), for comparing candidate bands.
  double Cost(const TebProblem& problem, const TimedElasticBand& band) const;

 private:
  class Builder;

  // Band <-> Ceres parameters (see teb_costs.h). FromKnots fails on
  // non-finite values.
  void ToKnots(const TimedElasticBand& band, std::vector<double>* knots) const;
  bool FromKnots(const std::vector<double>& knots,
                 TimedElasticBand* band) const;

  planning::TebConfig config_;
  RobotModel robot_;
  // Cost functions reused from problem to problem (Ceres does not own
  // them): saves a few hundred allocations per call.
  mutable std::vector<std::unique_ptr<teb::StepCost>> pool_;
};

}  // namespace aio
