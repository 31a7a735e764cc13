#include "planning/local/teb/teb_optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "ceres/ceres.h"
#include "planning/local/teb/teb_costs.h"

namespace aio {

using teb::kKnotSize;
using teb::StepCost;

// Adds the residual blocks of one outer iteration to a ceres::Problem. The
// parameters are the knots (x, y, theta, u) of teb_costs.h, copied from
// and back to the band by TebOptimizer.
class TebOptimizer::Builder {
 public:
  Builder(const planning::TebConfig& config, const RobotModel& robot,
          const TebProblem& problem, double weight_multiplier,
          const TimedElasticBand& band, double* knots,
          std::vector<std::unique_ptr<StepCost>>* pool,
          ceres::Problem* ceres_problem)
      : c_(config),
        robot_(robot),
        in_(problem),
        mult_(weight_multiplier),
        band_(band),
        knots_(knots),
        pool_(pool),
        p_(ceres_problem) {
    lim_.v_min = robot.v_min_mps;
    lim_.v_max = robot.v_max_mps;
    lim_.w_max = robot.w_max_radps;
    lim_.acc_v = robot.acc_lin_mps2;
    lim_.acc_w = robot.acc_ang_radps2;
    lim_.eps = config.penalty_epsilon();
    lim_.dt_min = config.dt_min_s();
    weights_ = Weights();
    statics_ =
        ObstacleWeights(config.weight_obstacle(), config.inflation_dist_m(),
                        config.weight_inflation());
    dynamics_ = ObstacleWeights(config.weight_dynamic_obstacle(),
                                config.dynamic_obstacle_inflation_dist_m(),
                                config.weight_dynamic_obstacle_inflation());
    s_via_ = std::sqrt(config.weight_viapoint());
    via_pose_ = NearestPoses(problem.via_points);
    times_.assign(band.size(), 0.0);
    for (int i = 1; i < band.size(); ++i) {
      times_[i] = times_[i - 1] + band.dt(i - 1);
    }
  }

  void Build() {
    AddParameters();
    const int n = band_.size();
    for (int i = 0; i + 1 < n; ++i) AddStep(i);
  }

 private:
  double* K(int i) { return knots_ + kKnotSize * i; }

  // Knot 0: only its interval is free (the robot's pose is given). Last
  // knot: position fixed, heading free or fixed, interval unused.
  void AddParameters() {
    const int n = band_.size();
    for (int i = 0; i < n; ++i) p_->AddParameterBlock(K(i), kKnotSize);
    p_->SetManifold(K(0), new ceres::SubsetManifold(kKnotSize, {0, 1, 2}));
    if (c_.free_goal_heading()) {
      p_->SetManifold(K(n - 1),
                      new ceres::SubsetManifold(kKnotSize, {0, 1, 3}));
    } else {
      p_->SetParameterBlockConstant(K(n - 1));
    }
  }

  StepCost::Weights Weights() const {
    StepCost::Weights w;
    w.v = std::sqrt(c_.weight_max_vel_x());
    w.w = std::sqrt(c_.weight_max_vel_theta());
    w.nh = std::sqrt(c_.weight_kinematics_nh());
    w.fd = std::sqrt(c_.weight_kinematics_forward_drive());
    w.time = std::sqrt(c_.weight_optimaltime());
    w.length = std::sqrt(c_.weight_shortest_path());
    w.acc_v = std::sqrt(c_.weight_acc_lim_x());
    w.acc_w = std::sqrt(c_.weight_acc_lim_theta());
    return w;
  }

  // Step i: segment i -> i+1, acceleration i, i+1, i+2, pose i+1.
  void AddStep(int i) {
    const int n = band_.size();
    const bool with_next = i + 2 < n;
    if (static_cast<int>(pool_->size()) <= i) {
      pool_->push_back(std::make_unique<StepCost>(lim_, weights_,
                                                  robot_.radius_m, with_next));
    }
    StepCost* cost = (*pool_)[i].get();
    cost->Reset(lim_, weights_, robot_.radius_m, with_next);
    if (i == 0) cost->SetStartVelocity(in_.start_velocity);
    if (i == n - 2 && in_.zero_goal_velocity) cost->SetGoalVelocity(Twist{});
    AddStaticObstacles(i, cost);
    if (with_next) AddPoseTerms(i + 1, cost);
    cost->Finalize();
    if (with_next) {
      p_->AddResidualBlock(cost, nullptr, K(i), K(i + 1), K(i + 2));
    } else {
      p_->AddResidualBlock(cost, nullptr, K(i), K(i + 1));
    }
  }

  teb::ObstacleParams ObstacleWeights(double weight, double inflation_dist,
                                      double inflation_weight) const {
    teb::ObstacleParams params;
    params.min_dist = c_.min_obstacle_dist_m();
    params.eps = c_.penalty_epsilon();
    params.inflation_dist = inflation_dist;
    params.sqrt_w = std::sqrt(weight * mult_);
    params.sqrt_w_inflation = std::sqrt(inflation_weight * mult_);
    return params;
  }

  // The nearest static obstacles left and right of segment i (seen from
  // its midpoint along its chord).
  void AddStaticObstacles(int i, StepCost* cost) const {
    const LocalObstacleSet& obs = *in_.obstacles;
    const auto& a = band_.pose(i);
    const auto& b = band_.pose(i + 1);
    const Vec2 mid(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    const Vec2 chord(b[0] - a[0], b[1] - a[1]);
    const double heading = chord.squaredNorm() > 1e-8
                               ? std::atan2(chord.y(), chord.x())
                               : AverageAngle(a[2], b[2]);
    const double cutoff =
        c_.min_obstacle_dist_m() * c_.obstacle_association_cutoff_factor() +
        robot_.radius_m + 0.5 * chord.norm();
    int left, right;
    obs.NearestLeftRight(mid, heading, cutoff, &left, &right);
    for (int k : {left, right}) {
      if (k >= 0) {
        cost->AddSegmentObstacle({obs.point(k), obs.radius(k), statics_});
      }
    }
  }

  // Dynamic obstacles at pose i's time and the via-points nearest to it.
  void AddPoseTerms(int i, StepCost* cost) const {
    const auto& q = band_.pose(i);
    const Vec2 pos(q[0], q[1]);
    const double t = times_[i];
    const bool predict = t <= c_.dynamic_obstacle_prediction_horizon_s();
    const double cutoff =
        c_.dynamic_obstacle_association_dist_m() + robot_.radius_m;
    const int n = predict ? static_cast<int>(in_.obstacles->dynamic().size()) : 0;
    for (int k = 0; k < n; ++k) {
      const DynamicObstacle& o = in_.obstacles->dynamic()[k];
      const Vec2 predicted = in_.obstacles->CostPredicted(k, t);
      if ((predicted - pos).norm() - o.radius > cutoff) continue;
      cost->AddPoseObstacle({predicted, o.radius, dynamics_});
    }
    if (c_.weight_viapoint() <= 0.0) return;
    for (size_t v = 0; v < via_pose_.size(); ++v) {
      if (via_pose_[v] == i) cost->AddViaPoint(in_.via_points[v], s_via_);
    }
  }

  // For each point, the index of the nearest inner pose.
  std::vector<int> NearestPoses(const std::vector<Vec2>& points) const {
    std::vector<int> nearest(points.size(), 1);
    for (size_t v = 0; v < points.size(); ++v) {
      double best = std::numeric_limits<double>::infinity();
      for (int i = 1; i + 1 < band_.size(); ++i) {
        const auto& q = band_.pose(i);
        const double d = (Vec2(q[0], q[1]) - points[v]).squaredNorm();
        if (d < best) best = d, nearest[v] = i;
      }
    }
    return nearest;
  }

  const planning::TebConfig& c_;
  const RobotModel& robot_;
  const TebProblem& in_;
  double mult_;
  const TimedElasticBand& band_;
  double* knots_;
  std::vector<std::unique_ptr<StepCost>>* pool_;
  ceres::Problem* p_;
  teb::Limits lim_;
  StepCost::Weights weights_;
  teb::ObstacleParams statics_, dynamics_;
  double s_via_ = 0.0;
  std::vector<int> via_pose_;  // nearest inner pose of each via-point
  std::vector<double> times_;  // time of each pose
};

namespace {

void SetLinearSolver(planning::TebConfig::LinearSolver solver,
                     ceres::Solver::Options* options) {
  options->linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  switch (solver) {
    case planning::TebConfig::SPARSE_CHOLESKY_SUITE_SPARSE:
      options->sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
      break;
    case planning::TebConfig::SPARSE_CHOLESKY_CX_SPARSE:
      options->sparse_linear_algebra_library_type = ceres::CX_SPARSE;
      break;
    case planning::TebConfig::CGNR_JACOBI:
      options->linear_solver_type = ceres::CGNR;
      options->preconditioner_type = ceres::JACOBI;
      break;
    default:
      options->sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  }
}

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options options;
  // The builder is the only writer; skip Ceres' per-block pointer checks.
  options.disable_all_safety_checks = true;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

}  // namespace

TebOptimizer::TebOptimizer(const planning::TebConfig& config,
                           const RobotModel& robot)
    : config_(config), robot_(robot) {}

void TebOptimizer::ToKnots(const TimedElasticBand& band,
                           std::vector<double>* knots) const {
  knots->assign(kKnotSize * band.size(), 0.0);
  for (int i = 0; i < band.size(); ++i) {
    double* k = knots->data() + kKnotSize * i;
    std::copy(band.pose(i).begin(), band.pose(i).end(), k);
    if (i + 1 < band.size()) {
      k[3] = teb::LogFromInterval(band.dt(i), config_.dt_min_s());
    }
  }
}

bool TebOptimizer::FromKnots(const std::vector<double>& knots,
                             TimedElasticBand* band) const {
  for (int i = 0; i < band->size(); ++i) {
    const double* k = knots.data() + kKnotSize * i;
    band->pose(i) = {k[0], k[1], k[2]};
    double ddt;
    if (i + 1 < band->size() &&
        !teb::IntervalFromLog(k[3], config_.dt_min_s(), &band->dt(i), &ddt)) {
      return false;
    }
  }
  return band->AllFinite();
}

TebSolveStats TebOptimizer::Optimize(const TebProblem& problem,
                                     TimedElasticBand* band) const {
  ceres::Solver::Options options;
  SetLinearSolver(config_.linear_solver(), &options);
  options.initial_trust_region_radius = config_.initial_trust_region_radius();
  options.max_trust_region_radius = config_.max_trust_region_radius();
  options.function_tolerance = config_.function_tolerance();
  options.max_num_iterations = config_.inner_iterations();
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  TebSolveStats stats;
  double mult = 1.0;
  std::vector<double> knots;
  for (int outer = 0; outer < config_.outer_iterations(); ++outer) {
    band->AutoResize(config_.dt_ref_s(), config_.dt_hysteresis_s(),
                     config_.min_samples(), config_.max_samples());
    ToKnots(*band, &knots);
    ceres::Problem ceres_problem(ProblemOptions());
    Builder(config_, robot_, problem, mult, *band, knots.data(), &pool_,
            &ceres_problem)
        .Build();
    ceres::Solver::Summary summary;
    ceres::Solve(options, &ceres_problem, &summary);
    stats.iterations += static_cast<int>(summary.iterations.size()) - 1;
    stats.final_cost = summary.final_cost;
    stats.converged = summary.termination_type == ceres::CONVERGENCE;
    if (summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE ||
        !FromKnots(knots, band)) {
      stats.usable = false;
      return stats;
    }
    // The next outer iteration starts from the radius this one ended with:
    // fewer rejected first steps than restarting from the default.
    options.initial_trust_region_radius =
        std::clamp(summary.iterations.back().trust_region_radius,
                   0.1 * config_.initial_trust_region_radius(),
                   config_.max_trust_region_radius());
    mult *= config_.weight_adapt_factor();
  }
  return stats;
}

double TebOptimizer::Cost(const TebProblem& problem,
                          const TimedElasticBand& band) const {
  const double mult = std::pow(config_.weight_adapt_factor(),
                               std::max(0, config_.outer_iterations() - 1));
  std::vector<double> knots;
  ToKnots(band, &knots);
  ceres::Problem ceres_problem(ProblemOptions());
  Builder(config_, robot_, problem, mult, band, knots.data(), &pool_,
          &ceres_problem)
      .Build();
  double cost = 0.0;
  ceres_problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr,
                         nullptr, nullptr);
  return cost;
}

}  // namespace aio
