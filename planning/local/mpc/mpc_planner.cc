#include "planning/local/mpc/mpc_planner.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "absl/strings/str_cat.h"
#include "ceres/ceres.h"
#include "core/status_macros.h"
#include "planning/local/common/evasion.h"
#include "planning/local/config_check.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

using planning::MpcConfig;

absl::Status Check(bool ok, absl::string_view field, double value,
                   absl::string_view rule) {
  return CheckConfigField("mpc", ok, field, value, rule);
}

absl::Status Validate(const MpcConfig& c) {
  const std::pair<const char*, double> non_negative[] = {
      {"weight_time", c.weight_time()},
      {"goal_smoothing_m", c.goal_smoothing_m()},
      {"weight_path", c.weight_path()},
      {"weight_tracking", c.weight_tracking()},
      {"weight_control_v", c.weight_control_v()},
      {"weight_control_w", c.weight_control_w()},
      {"weight_terminal", c.weight_terminal()},
      {"weight_smooth_v", c.weight_smooth_v()},
      {"weight_smooth_w", c.weight_smooth_w()},
      {"weight_acc_limit", c.weight_acc_limit()},
      {"min_obstacle_dist_m", c.min_obstacle_dist_m()},
      {"squeeze_min_obstacle_dist_m", c.squeeze_min_obstacle_dist_m()},
      {"stuck_time_s", c.stuck_time_s()},
      {"penalty_epsilon_m", c.penalty_epsilon_m()},
      {"weight_obstacle", c.weight_obstacle()},
      {"weight_inflation", c.weight_inflation()},
      {"weight_dynamic_obstacle", c.weight_dynamic_obstacle()},
      {"dynamic_obstacle_prediction_horizon_s",
       c.dynamic_obstacle_prediction_horizon_s()},
      {"function_tolerance", c.function_tolerance()},
      {"max_warm_start_age_s", c.max_warm_start_age_s()},
  };
  for (const auto& [field, value] : non_negative) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      return Check(false, field, value, ">= 0 and finite");
    }
  }
  const absl::Status checks[] = {
      Check(c.horizon_steps() >= 1 && c.horizon_steps() <= 200, "horizon_steps",
            c.horizon_steps(), "in [1, 200]"),
      Check(c.step_dt_s() > 0.0, "step_dt_s", c.step_dt_s(), "> 0"),
      Check(c.reference_speed_fraction() > 0.0 &&
                c.reference_speed_fraction() <= 1.0,
            "reference_speed_fraction", c.reference_speed_fraction(),
            "in (0, 1]"),
      Check(c.max_lookahead_dist_m() > 0.0, "max_lookahead_dist_m",
            c.max_lookahead_dist_m(), "> 0"),
      Check(c.inflation_dist_m() >= c.min_obstacle_dist_m(), "inflation_dist_m",
            c.inflation_dist_m(), ">= min_obstacle_dist_m"),
      Check(c.dynamic_obstacles_per_step() >= 0, "dynamic_obstacles_per_step",
            c.dynamic_obstacles_per_step(), ">= 0"),
      Check(c.obstacle_cutoff_dist_m() > 0.0, "obstacle_cutoff_dist_m",
            c.obstacle_cutoff_dist_m(), "> 0"),
      Check(c.obstacle_bucket_size_m() > 0.0, "obstacle_bucket_size_m",
            c.obstacle_bucket_size_m(), "> 0"),
      Check(c.max_iterations() >= 1, "max_iterations", c.max_iterations(),
            ">= 1"),
      Check(c.feasibility_check_steps() >= 0, "feasibility_check_steps",
            c.feasibility_check_steps(), ">= 0"),
      Check(c.control_period_s() > 0.0, "control_period_s",
            c.control_period_s(), "> 0"),
      Check(c.max_reference_lead_m() >= 0.0, "max_reference_lead_m",
            c.max_reference_lead_m(), ">= 0"),
      Check(c.stall_progress_m() >= 0.0, "stall_progress_m",
            c.stall_progress_m(), ">= 0"),
      Check(c.detour_ahead_m() > 0.0, "detour_ahead_m", c.detour_ahead_m(),
            "> 0"),
      Check(c.detour_search_dist_m() >= 0.0, "detour_search_dist_m",
            c.detour_search_dist_m(), ">= 0"),
  };
  RETURN_IF_ERROR(FirstError(checks));
  return CheckEvasionConfig("mpc", c.evasion());
}

}  // namespace

absl::StatusOr<std::unique_ptr<LocalPlanner>> MpcPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  if (absl::Status s = Validate(config.mpc()); !s.ok()) return s;
  if (!(robot.v_max_mps > 0.0) || !(robot.w_max_radps > 0.0) ||
      robot.v_min_mps > 0.0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "mpc: robot v_min_mps = ", robot.v_min_mps, ", v_max_mps = ",
        robot.v_max_mps, ", w_max_radps = ", robot.w_max_radps,
        ": need v_min <= 0 < v_max and w_max > 0"));
  }
  return std::unique_ptr<LocalPlanner>(
      new MpcPlanner(LocalPlannerLabel(config), robot, config.mpc()));
}

MpcPlanner::MpcPlanner(std::string name, const RobotModel& robot,
                       const MpcConfig& config)
    : LocalPlanner(std::move(name), robot), config_(config) {
  obstacle_options_.search_radius_m =
      robot.v_max_mps * config.horizon_steps() * config.step_dt_s() +
      config.obstacle_cutoff_dist_m() + robot.radius_m;
  obstacle_options_.bucket_size_m = config.obstacle_bucket_size_m();
  obstacle_options_.dynamic_exclusion_margin_m =
      config.dynamic_obstacle_scan_exclusion_margin_m();
  SetPredictionOptions(config_.evasion(), &obstacle_options_);
}

std::vector<double> MpcPlanner::PurePursuit(const LocalPlanInput& input,
                                            const PathWindow& path) const {
  const int n = config_.horizon_steps();
  const double dt = config_.step_dt_s();
  std::vector<double> u(2 * n);
  Pose2 s = input.pose;
  for (int k = 0; k < n; ++k) {
    Vec2 tangent;
    double along;
    path.Closest(s.position(), &tangent, &along);
    const Vec2 target = path.PointAt(along + 0.5);
    const Vec2 d = target - s.position();
    const double err = WrapAngle(std::atan2(d.y(), d.x()) - s.theta);
    double w = std::clamp(2.0 * err, -robot().w_max_radps, robot().w_max_radps);
    double v = std::abs(err) < 0.8 ? robot().v_max_mps * std::cos(err) : 0.0;
    v = std::clamp(std::min(v, (path.end() - s.position()).norm() / dt), 0.0,
                   robot().v_max_mps);
    if (d.norm() < 1e-3) v = w = 0.0;
    u[2 * k] = v;
    u[2 * k + 1] = w;
    const double dth = w * dt;
    const double phi = s.theta + 0.5 * dth;
    s = {s.x + v * dt * std::cos(phi), s.y + v * dt * std::sin(phi),
         s.theta + dth};
  }
  return u;
}

std::vector<double> MpcPlanner::InitialControls(const LocalPlanInput& input,
                                                const PathWindow& path) const {
  const int n = config_.horizon_steps();
  const double dt = config_.step_dt_s();
  const double age = input.time_s - controls_time_s_;
  if (static_cast<int>(controls_.size()) != 2 * n || age < 0.0 ||
      age > config_.max_warm_start_age_s()) {
    return PurePursuit(input, path);
  }
  std::vector<double> u(2 * n);
  for (int k = 0; k < n; ++k) {
    const int from =
        std::min(n - 1, static_cast<int>((k * dt + age) / dt + 1e-9));
    u[2 * k] = controls_[2 * from];
    u[2 * k + 1] = controls_[2 * from + 1];
  }
  return u;
}

mpc::StateTerms MpcPlanner::Terms(const LocalPlanInput& input,
                                  const PathWindow& path,
                                  double static_min_obstacle_dist_m) const {
  mpc::StateTerms t;
  t.start = input.pose;
  t.steps = config_.horizon_steps();
  t.dt = config_.step_dt_s();
  t.footprint_radius = robot().radius_m;
  t.config = config_;
  t.static_min_obstacle_dist_m = static_min_obstacle_dist_m;
  t.obstacles = &obstacles_;
  t.path = &path;
  t.goal = path.end();
  Vec2 tangent;
  path.Closest(input.pose.position(), &tangent, &t.s0);
  t.s0 += reference_lead_m_;
  t.v_ref = config_.reference_speed_fraction() * robot().v_max_mps;
  return t;
}

bool MpcPlanner::Feasible(const mpc::Rollout& roll,
                          const Costmap& costmap) const {
  const double r = robot().radius_m;
  const double dt = config_.step_dt_s();
  auto clearance = [&](const Vec2& p, double t) {
    if (costmap.grid().OccupiedAt(p.x(), p.y())) return -r;  // in a wall
    return obstacles_.Clearance(p, t, r,
                                config_.dynamic_obstacle_prediction_horizon_s());
  };
  const double c0 = clearance(roll.states[0].position(), 0.0);
  const int n = std::min<int>(config_.feasibility_check_steps(),
                              static_cast<int>(roll.states.size()) - 1);
  for (int i = 1; i <= n; ++i) {
    const Vec2 a = roll.states[i - 1].position(), b = roll.states[i].position();
    const int samples = 1 + static_cast<int>((b - a).norm() / (0.5 * r));
    for (int k = 1; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      const double c = clearance(a + s * (b - a), (i - 1 + s) * dt);
      // Overlap is allowed only while it shrinks (leaving a collision).
      if (c < 0.0 && c < c0 - 1e-3) return false;
    }
  }
  return true;
}

LocalPlanResult MpcPlanner::Stop(const LocalPlanInput& input) const {
  LocalPlanResult result;
  const std::optional<Evasion> evasion = EvasiveCommand(
      input.pose, input.velocity, robot(), obstacles_, config_.evasion());
  result.command = ClampToLimits(evasion ? evasion->command : Twist{},
                                 input.velocity, robot(),
                                 config_.control_period_s());
  result.trajectory = {input.pose};
  result.termination = PlanTermination::kInfeasible;
  return result;
}

MpcPlanner::Solution MpcPlanner::Solve(const LocalPlanInput& input,
                                       const PathWindow& path,
                                       std::vector<double> initial,
                                       double static_min_obstacle_dist_m) const {
  const int n = config_.horizon_steps();
  const double dt = config_.step_dt_s();
  Solution out;
  out.controls = std::move(initial);
  std::vector<double>& u = out.controls;
  ceres::Problem problem;
  std::vector<double*> blocks(n);
  for (int k = 0; k < n; ++k) {
    blocks[k] = &u[2 * k];
    u[2 * k] = std::clamp(u[2 * k], robot().v_min_mps, robot().v_max_mps);
    u[2 * k + 1] =
        std::clamp(u[2 * k + 1], -robot().w_max_radps, robot().w_max_radps);
    problem.AddParameterBlock(blocks[k], 2);
    problem.SetParameterLowerBound(blocks[k], 0, robot().v_min_mps);
    problem.SetParameterUpperBound(blocks[k], 0, robot().v_max_mps);
    problem.SetParameterLowerBound(blocks[k], 1, -robot().w_max_radps);
    problem.SetParameterUpperBound(blocks[k], 1, robot().w_max_radps);
  }
  const mpc::StateTerms terms =
      Terms(input, path, static_min_obstacle_dist_m);
  problem.AddResidualBlock(new mpc::MpcStateCost(terms), nullptr, blocks);
  const double v_ref = path.length() - terms.s0 > 1e-3 ? terms.v_ref : 0.0;
  for (int k = 0; k < n; ++k) {
    auto* cost = new mpc::MpcControlCost(config_, dt, robot().acc_lin_mps2,
                                         robot().acc_ang_radps2, v_ref, k > 0,
                                         input.velocity);
    if (k > 0) {
      problem.AddResidualBlock(cost, nullptr, blocks[k - 1], blocks[k]);
    } else {
      problem.AddResidualBlock(cost, nullptr, blocks[k]);
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = config_.max_iterations();
  options.function_tolerance = config_.function_tolerance();
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  out.cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.failed = summary.termination_type == ceres::FAILURE ||
               !std::isfinite(summary.final_cost);
  for (double x : u) out.failed = out.failed || !std::isfinite(x);
  return out;
}

bool MpcPlanner::Stalled(const LocalPlanInput& input, const PathWindow& path,
                         const Solution& s, double factor) const {
  if (config_.stall_progress_m() <= 0.0 || s.failed) return false;
  const int n = config_.horizon_steps();
  std::vector<const double*> blocks(n);
  for (int k = 0; k < n; ++k) blocks[k] = &s.controls[2 * k];
  mpc::Rollout roll;
  mpc::RollOut(input.pose, blocks.data(), n, config_.step_dt_s(), &roll);
  Vec2 tangent;
  double s0, s1;
  path.Closest(input.pose.position(), &tangent, &s0);
  path.Closest(roll.states.back().position(), &tangent, &s1);
  return s1 - s0 < std::min(factor * config_.stall_progress_m(),
                            0.5 * (path.length() - s0));
}

bool MpcPlanner::DetourPoint(const LocalPlanInput& input,
                             const PathWindow& path, double side,
                             Vec2* q) const {
  Vec2 tangent;
  double s0;
  path.Closest(input.pose.position(), &tangent, &s0);
  const Vec2 ahead = path.PointAt(s0 + config_.detour_ahead_m());
  const Vec2 normal(-tangent.y(), tangent.x());
  const OccupancyGrid& grid = input.costmap->grid();
  const double want = config_.inflation_dist_m();
  for (double off = 0.1; off <= config_.detour_search_dist_m(); off += 0.1) {
    *q = ahead + side * off * normal;
    if (grid.OccupiedAt(q->x(), q->y())) return false;  // walled off
    double d;
    obstacles_.Nearest(*q, robot().radius_m + want, &d);
    if (d - robot().radius_m >= want) return true;
  }
  return false;
}

PathWindow MpcPlanner::Route(const LocalPlanInput& input) {
  const PathWindow path(input.pose, *input.global_path, input.subgoal,
                        config_.max_lookahead_dist_m());
  if (!detour_) return path;
  // Passed once it lies detour_ahead_m behind the robot along the path's
  // direction where the detour was made.
  if ((input.pose.position() - *detour_).dot(detour_direction_) >
      config_.detour_ahead_m()) {
    detour_.reset();
    return path;
  }
  // From where the detour was made, so that the window starts at the
  // robot's projection (past the waypoint it runs from there to the end).
  const Path2 route = {{detour_start_.x(), detour_start_.y(), 0.0},
                       {detour_->x(), detour_->y(), 0.0},
                       {path.end().x(), path.end().y(), 0.0}};
  return PathWindow(input.pose, route, route.back(),
                    config_.max_lookahead_dist_m());
}

bool MpcPlanner::Stuck(const LocalPlanInput& input) {
  const Vec2 p = input.pose.position();
  if (checkpoint_time_s_ < 0.0 || input.time_s < checkpoint_time_s_ ||
      (p - checkpoint_).norm() >= config_.stall_progress_m()) {
    checkpoint_ = p;
    checkpoint_time_s_ = input.time_s;
    return false;
  }
  return config_.stall_progress_m() > 0.0 &&
         input.time_s - checkpoint_time_s_ >= config_.stuck_time_s();
}

void MpcPlanner::BreakSymmetry(const LocalPlanInput& input,
                               const PathWindow& path, bool stuck,
                               Solution* best) {
  if (stuck) {
    Squeeze(input, path, best);
    return;
  }
  if (!Stalled(input, path, *best)) return;
  std::optional<Solution> chosen;
  for (double side : {1.0, -1.0}) {
    Vec2 q;
    if (!DetourPoint(input, path, side, &q)) continue;
    const Path2 route = {
        input.pose, {q.x(), q.y(), 0.0}, {path.end().x(), path.end().y(), 0.0}};
    const PathWindow detour(input.pose, route, route.back(),
                            config_.max_lookahead_dist_m());
    Solution c = Solve(input, detour, PurePursuit(input, detour));
    best->iterations += c.iterations;
    if (c.failed || (chosen && c.cost >= chosen->cost)) continue;
    chosen = std::move(c);
    detour_ = q;
    detour_start_ = input.pose.position();
    Vec2 tangent;
    double s0;
    path.Closest(q, &tangent, &s0);
    detour_direction_ = tangent;
  }
  if (!chosen) {
    Squeeze(input, path, best);
    return;
  }
  chosen->iterations = best->iterations;
  *best = std::move(*chosen);
}

void MpcPlanner::Squeeze(const LocalPlanInput& input, const PathWindow& path,
                         Solution* best) const {
  const double squeezed = config_.squeeze_min_obstacle_dist_m();
  if (squeezed >= config_.min_obstacle_dist_m()) return;
  Solution c = Solve(input, path, PurePursuit(input, path), squeezed);
  best->iterations += c.iterations;
  // Twice the stall threshold: edging closer to a wall without a gap in it
  // is not progress.
  if (c.failed || Stalled(input, path, c, 2.0)) return;
  c.iterations = best->iterations;
  *best = std::move(c);
}

LocalPlanResult MpcPlanner::DoPlan(const LocalPlanInput& input) {
  obstacles_.Build(input, obstacle_options_);
  const PathWindow path = Route(input);
  if (config_.objective() == MpcConfig::QUADRATIC) {
    const double elapsed = last_call_s_ < 0.0
                               ? 0.0
                               : std::clamp(input.time_s - last_call_s_, 0.0,
                                            config_.max_warm_start_age_s());
    const double v_ref = config_.reference_speed_fraction() * robot().v_max_mps;
    reference_lead_m_ =
        std::clamp(reference_lead_m_ + (v_ref - input.velocity.v) * elapsed,
                   0.0, config_.max_reference_lead_m());
  }
  last_call_s_ = input.time_s;
  const int n = config_.horizon_steps();
  Solution best = Solve(input, path, InitialControls(input, path));
  BreakSymmetry(input, path, Stuck(input), &best);
  std::vector<const double*> blocks(n);
  for (int k = 0; k < n; ++k) blocks[k] = &best.controls[2 * k];
  mpc::Rollout roll;
  mpc::RollOut(input.pose, blocks.data(), n, config_.step_dt_s(), &roll);
  if (best.failed || !Feasible(roll, *input.costmap)) {
    controls_.clear();
    LocalPlanResult result = Stop(input);
    result.iterations = best.iterations;
    return result;
  }
  controls_ = best.controls;
  controls_time_s_ = input.time_s;
  const Twist planned = Twist{controls_[0], controls_[1]};
  const std::optional<Evasion> evasion = GuardCommand(
      input.pose, input.velocity, robot(), obstacles_, config_.evasion(), planned);
  LocalPlanResult result;
  result.command = ClampToLimits(
      evasion ? evasion->command : planned,
      input.velocity, robot(), config_.control_period_s());
  result.trajectory = roll.states;
  result.termination =
      evasion ? PlanTermination::kEvasive
              : best.converged ? PlanTermination::kOk
                               : PlanTermination::kApproximate;
  result.iterations = best.iterations;
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kMpc, "mpc", &MpcPlanner::Create);

}  // namespace aio
