#include "planning/local/teb/teb_optimizer.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "ceres/ceres.h"
#include "planning/local/teb/teb_costs.h"

namespace aio {

using teb::AccelerationCost;
using teb::BoundaryAccelerationCost;
using teb::PoseCost;
using teb::SegmentCost;

// Adds the residual blocks of one outer iteration to a ceres::Problem.
class TebOptimizer::Builder {
 public:
  Builder(const planning::TebConfig& config, const RobotModel& robot,
          const TebProblem& problem, double weight_multiplier,
          TimedElasticBand* band, ceres::Problem* ceres_problem)
      : c_(config),
        robot_(robot),
        in_(problem),
        mult_(weight_multiplier),
        band_(band),
        p_(ceres_problem) {
    lim_.v_min = robot.v_min_mps;
    lim_.v_max = robot.v_max_mps;
    lim_.w_max = robot.w_max_radps;
    lim_.acc_v = robot.acc_lin_mps2;
    lim_.acc_w = robot.acc_ang_radps2;
    lim_.eps = config.penalty_epsilon();
  }

  void Build() {
    AddParameters();
    AddShapeTerms();
    AddPoseTerms();
  }

 private:
  double* P(int i) { return band_->pose(i).data(); }
  double* T(int i) { return &band_->dt(i); }

  void AddParameters() {
    const int n = band_->size();
    for (int i = 0; i < n; ++i) p_->AddParameterBlock(P(i), 3);
    for (int i = 0; i + 1 < n; ++i) {
      p_->AddParameterBlock(T(i), 1);
      p_->SetManifold(T(i), new teb::IntervalManifold(c_.dt_min_s()));
    }
    p_->SetParameterBlockConstant(P(0));
    if (c_.free_goal_heading()) {
      p_->SetManifold(P(n - 1), new ceres::SubsetManifold(3, {0, 1}));
    } else {
      p_->SetParameterBlockConstant(P(n - 1));
    }
  }

  void AddShapeTerms() {
    const int n = band_->size();
    SegmentCost::Weights w;
    w.v = std::sqrt(c_.weight_max_vel_x());
    w.w = std::sqrt(c_.weight_max_vel_theta());
    w.nh = std::sqrt(c_.weight_kinematics_nh());
    w.fd = std::sqrt(c_.weight_kinematics_forward_drive());
    w.time = std::sqrt(c_.weight_optimaltime());
    w.length = std::sqrt(c_.weight_shortest_path());
    const double s_ax = std::sqrt(c_.weight_acc_lim_x());
    const double s_aw = std::sqrt(c_.weight_acc_lim_theta());
    for (int i = 0; i + 1 < n; ++i) {
      p_->AddResidualBlock(new SegmentCost(lim_, w), nullptr, P(i), P(i + 1),
                           T(i));
    }
    for (int i = 0; i + 2 < n; ++i) {
      p_->AddResidualBlock(new AccelerationCost(lim_, s_ax, s_aw), nullptr,
                           P(i), P(i + 1), P(i + 2), T(i), T(i + 1));
    }
    p_->AddResidualBlock(new BoundaryAccelerationCost(
                             lim_, s_ax, s_aw, in_.start_velocity, true),
                         nullptr, P(0), P(1), T(0));
    if (in_.zero_goal_velocity) {
      p_->AddResidualBlock(
          new BoundaryAccelerationCost(lim_, s_ax, s_aw, Twist{}, false),
          nullptr, P(n - 2), P(n - 1), T(n - 2));
    }
  }

  PoseCost::ObstacleParams ObstacleParams(double weight, double inflation_dist,
                                          double inflation_weight) const {
    PoseCost::ObstacleParams params;
    params.min_dist = c_.min_obstacle_dist_m();
    params.eps = c_.penalty_epsilon();
    params.inflation_dist = inflation_dist;
    params.sqrt_w = std::sqrt(weight * mult_);
    params.sqrt_w_inflation = std::sqrt(inflation_weight * mult_);
    return params;
  }

  // Static obstacles (nearest left and right of the heading), dynamic
  // obstacles at the pose's time, and the via-points each pose is nearest to.
  void AddPoseTerms() {
    const int n = band_->size();
    if (n < 3) return;
    const LocalObstacleSet& obs = *in_.obstacles;
    const PoseCost::ObstacleParams statics = ObstacleParams(
        c_.weight_obstacle(), c_.inflation_dist_m(), c_.weight_inflation());
    const PoseCost::ObstacleParams dynamics = ObstacleParams(
        c_.weight_dynamic_obstacle(), c_.dynamic_obstacle_inflation_dist_m(),
        c_.weight_dynamic_obstacle_inflation());
    const double cutoff =
        c_.min_obstacle_dist_m() * c_.obstacle_association_cutoff_factor() +
        robot_.radius_m;
    const double dyn_cutoff =
        c_.dynamic_obstacle_association_dist_m() + robot_.radius_m;
    const std::vector<int> via_pose = NearestPoses(in_.via_points);
    const double s_via = std::sqrt(c_.weight_viapoint());
    double t = 0.0;
    for (int i = 1; i + 1 < n; ++i) {
      t += band_->dt(i - 1);
      const auto& q = band_->pose(i);
      const Vec2 pos(q[0], q[1]);
      auto cost = std::make_unique<PoseCost>(robot_.radius_m);
      int left, right;
      obs.NearestLeftRight(pos, q[2], cutoff, &left, &right);
      for (int k : {left, right}) {
        if (k >= 0) cost->AddObstacle(obs.point(k), obs.radius(k), statics);
      }
      for (const DynamicObstacle& o : obs.dynamic()) {
        const Vec2 predicted = o.position + t * o.velocity;
        if ((predicted - pos).norm() - o.radius > dyn_cutoff) continue;
        cost->AddObstacle(predicted, o.radius, dynamics);
      }
      if (s_via > 0.0) {
        for (size_t v = 0; v < via_pose.size(); ++v) {
          if (via_pose[v] == i) cost->AddViaPoint(in_.via_points[v], s_via);
        }
      }
      if (cost->empty()) continue;
      cost->Finalize();
      p_->AddResidualBlock(cost.release(), nullptr, P(i));
    }
  }

  // For each point, the index of the nearest inner pose.
  std::vector<int> NearestPoses(const std::vector<Vec2>& points) const {
    std::vector<int> nearest(points.size(), 1);
    for (size_t v = 0; v < points.size(); ++v) {
      double best = 1e300;
      for (int i = 1; i + 1 < band_->size(); ++i) {
        const auto& q = band_->pose(i);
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
  TimedElasticBand* band_;
  ceres::Problem* p_;
  teb::Limits lim_;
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

// Ends a solve after `steps` successful LM steps, as g2o's LM counts its
// iterations (g2o retries with more damping inside one iteration; Ceres
// counts every rejected step as an iteration of its own).
class SuccessfulStepLimit : public ceres::IterationCallback {
 public:
  explicit SuccessfulStepLimit(int steps) : steps_(steps) {}
  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0 && summary.step_is_successful) ++successful_;
    return successful_ >= steps_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                 : ceres::SOLVER_CONTINUE;
  }

 private:
  int steps_;
  int successful_ = 0;
};

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options options;
  // The builder is the only writer; skip Ceres' per-block pointer checks.
  options.disable_all_safety_checks = true;
  return options;
}

}  // namespace

TebOptimizer::TebOptimizer(const planning::TebConfig& config,
                           const RobotModel& robot)
    : config_(config), robot_(robot) {}

TebSolveStats TebOptimizer::Optimize(const TebProblem& problem,
                                     TimedElasticBand* band) const {
  ceres::Solver::Options options;
  SetLinearSolver(config_.linear_solver(), &options);
  options.initial_trust_region_radius = config_.initial_trust_region_radius();
  options.max_num_iterations =
      config_.inner_iterations() * config_.max_lm_trials_per_iteration();
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  TebSolveStats stats;
  double mult = 1.0;
  for (int outer = 0; outer < config_.outer_iterations(); ++outer) {
    band->AutoResize(config_.dt_ref_s(), config_.dt_hysteresis_s(),
                     config_.min_samples(), config_.max_samples());
    ceres::Problem ceres_problem(ProblemOptions());
    Builder(config_, robot_, problem, mult, band, &ceres_problem).Build();
    SuccessfulStepLimit limit(config_.inner_iterations());
    options.callbacks = {&limit};
    ceres::Solver::Summary summary;
    ceres::Solve(options, &ceres_problem, &summary);
    stats.iterations += static_cast<int>(summary.iterations.size()) - 1;
    stats.final_cost = summary.final_cost;
    // Stopped by a Ceres tolerance before the step budget: converged.
    stats.converged = summary.termination_type == ceres::CONVERGENCE &&
                      summary.num_successful_steps < config_.inner_iterations();
    if (summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE || !band->AllFinite()) {
      stats.usable = false;
      return stats;
    }
    mult *= config_.weight_adapt_factor();
  }
  return stats;
}

double TebOptimizer::Cost(const TebProblem& problem,
                          TimedElasticBand* band) const {
  const double mult =
      std::pow(config_.weight_adapt_factor(),
               std::max(0, config_.outer_iterations() - 1));
  ceres::Problem ceres_problem(ProblemOptions());
  Builder(config_, robot_, problem, mult, band, &ceres_problem).Build();
  double cost = 0.0;
  ceres_problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr,
                         nullptr, nullptr);
  return cost;
}

}  // namespace aio
