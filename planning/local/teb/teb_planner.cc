#include "planning/local/teb/teb_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"
#include "planning/local/common/evasion.h"
#include "planning/local/config_check.h"
#include "planning/local/local_planner_registry.h"
#include "planning/local/common/path_window.h"

namespace aio {
namespace {

using planning::TebConfig;

// Band ends closer than this to the robot are treated as "already there".
constexpr double kCoincidentM = 1e-4;

absl::Status Check(bool ok, absl::string_view field, double value,
                   absl::string_view rule) {
  return CheckConfigField("teb", ok, field, value, rule);
}

absl::Status ValidateWeights(const TebConfig& c) {
  const std::pair<const char*, double> weights[] = {
      {"weight_max_vel_x", c.weight_max_vel_x()},
      {"weight_max_vel_theta", c.weight_max_vel_theta()},
      {"weight_acc_lim_x", c.weight_acc_lim_x()},
      {"weight_acc_lim_theta", c.weight_acc_lim_theta()},
      {"weight_kinematics_nh", c.weight_kinematics_nh()},
      {"weight_kinematics_forward_drive", c.weight_kinematics_forward_drive()},
      {"weight_optimaltime", c.weight_optimaltime()},
      {"weight_shortest_path", c.weight_shortest_path()},
      {"weight_obstacle", c.weight_obstacle()},
      {"weight_inflation", c.weight_inflation()},
      {"weight_dynamic_obstacle", c.weight_dynamic_obstacle()},
      {"weight_dynamic_obstacle_inflation",
       c.weight_dynamic_obstacle_inflation()},
      {"weight_viapoint", c.weight_viapoint()},
      {"penalty_epsilon", c.penalty_epsilon()},
      {"dt_hysteresis_s", c.dt_hysteresis_s()},
  };
  for (const auto& [field, value] : weights) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      return Check(false, field, value, ">= 0 and finite");
    }
  }
  return absl::OkStatus();
}

absl::Status Validate(const TebConfig& c) {
  if (absl::Status s = ValidateWeights(c); !s.ok()) return s;
  const absl::Status checks[] = {
      Check(c.inner_iterations() >= 1, "inner_iterations", c.inner_iterations(),
            ">= 1"),
      Check(c.outer_iterations() >= 1, "outer_iterations", c.outer_iterations(),
            ">= 1"),
      Check(c.initial_trust_region_radius() > 0.0,
            "initial_trust_region_radius", c.initial_trust_region_radius(),
            "> 0"),
      Check(c.max_trust_region_radius() >= c.initial_trust_region_radius(),
            "max_trust_region_radius", c.max_trust_region_radius(),
            ">= initial_trust_region_radius"),
      Check(c.function_tolerance() >= 0.0, "function_tolerance",
            c.function_tolerance(), ">= 0"),
      Check(c.weight_adapt_factor() >= 1.0, "weight_adapt_factor",
            c.weight_adapt_factor(), ">= 1"),
      Check(c.dt_ref_s() > 0.0, "dt_ref_s", c.dt_ref_s(), "> 0"),
      Check(c.dt_hysteresis_s() < c.dt_ref_s(), "dt_hysteresis_s",
            c.dt_hysteresis_s(), "< dt_ref_s"),
      Check(c.min_samples() >= 3, "min_samples", c.min_samples(), ">= 3"),
      Check(c.max_samples() >= c.min_samples(), "max_samples", c.max_samples(),
            ">= min_samples"),
      Check(c.dt_min_s() > 0.0 &&
                4.0 * c.dt_min_s() < c.dt_ref_s() - c.dt_hysteresis_s(),
            "dt_min_s", c.dt_min_s(),
            "in (0, (dt_ref_s - dt_hysteresis_s) / 4)"),
      Check(c.max_lookahead_dist_m() > 0.0, "max_lookahead_dist_m",
            c.max_lookahead_dist_m(), "> 0"),
      Check(c.force_reinit_new_goal_dist_m() >= 0.0,
            "force_reinit_new_goal_dist_m", c.force_reinit_new_goal_dist_m(),
            ">= 0"),
      Check(c.force_reinit_new_goal_angular_rad() >= 0.0,
            "force_reinit_new_goal_angular_rad",
            c.force_reinit_new_goal_angular_rad(), ">= 0"),
      Check(c.max_warm_start_deviation_m() >= 0.0, "max_warm_start_deviation_m",
            c.max_warm_start_deviation_m(), ">= 0"),
      Check(c.max_band_radius_m() > c.max_lookahead_dist_m(),
            "max_band_radius_m", c.max_band_radius_m(),
            "> max_lookahead_dist_m"),
      Check(c.final_goal_radius_m() >= 0.0, "final_goal_radius_m",
            c.final_goal_radius_m(), ">= 0"),
      Check(c.min_obstacle_dist_m() >= 0.0, "min_obstacle_dist_m",
            c.min_obstacle_dist_m(), ">= 0"),
      Check(c.inflation_dist_m() >= c.min_obstacle_dist_m(), "inflation_dist_m",
            c.inflation_dist_m(), ">= min_obstacle_dist_m"),
      Check(c.dynamic_obstacle_inflation_dist_m() >= c.min_obstacle_dist_m(),
            "dynamic_obstacle_inflation_dist_m",
            c.dynamic_obstacle_inflation_dist_m(), ">= min_obstacle_dist_m"),
      Check(c.obstacle_association_cutoff_factor() >= 1.0,
            "obstacle_association_cutoff_factor",
            c.obstacle_association_cutoff_factor(), ">= 1"),
      Check(c.dynamic_obstacle_prediction_horizon_s() >= 0.0,
            "dynamic_obstacle_prediction_horizon_s",
            c.dynamic_obstacle_prediction_horizon_s(), ">= 0"),
      Check(c.dynamic_obstacle_association_dist_m() >= 0.0,
            "dynamic_obstacle_association_dist_m",
            c.dynamic_obstacle_association_dist_m(), ">= 0"),
      Check(c.obstacle_bucket_size_m() > 0.0, "obstacle_bucket_size_m",
            c.obstacle_bucket_size_m(), "> 0"),
      Check(c.feasibility_check_no_poses() >= 0, "feasibility_check_no_poses",
            c.feasibility_check_no_poses(), ">= 0"),
      Check(c.control_period_s() > 0.0, "control_period_s",
            c.control_period_s(), "> 0"),
      Check(c.max_number_classes() >= 1, "max_number_classes",
            c.max_number_classes(), ">= 1"),
      Check(c.homotopy_obstacle_search_dist_m() >= 0.0,
            "homotopy_obstacle_search_dist_m",
            c.homotopy_obstacle_search_dist_m(), ">= 0"),
      Check(c.selection_cost_hysteresis() > 0.0 &&
                c.selection_cost_hysteresis() <= 1.0,
            "selection_cost_hysteresis", c.selection_cost_hysteresis(),
            "in (0, 1]"),
      Check(c.reversing_band_fraction() >= 0.0, "reversing_band_fraction",
            c.reversing_band_fraction(), ">= 0"),
  };
  RETURN_IF_ERROR(FirstError(checks));
  return CheckEvasionConfig("teb", c.evasion());
}

}  // namespace

absl::StatusOr<std::unique_ptr<LocalPlanner>> TebPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  if (absl::Status s = Validate(config.teb()); !s.ok()) return s;
  if (!(robot.v_max_mps > 0.0) || !(robot.w_max_radps > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("teb: robot v_max_mps = ", robot.v_max_mps,
                     ", w_max_radps = ", robot.w_max_radps, ": must be > 0"));
  }
  return std::unique_ptr<LocalPlanner>(
      new TebPlanner(LocalPlannerLabel(config), robot, config.teb()));
}

TebPlanner::TebPlanner(std::string name, const RobotModel& robot,
                       const planning::TebConfig& config)
    : LocalPlanner(std::move(name), robot),
      config_(config),
      optimizer_(config, robot) {
  obstacle_options_.search_radius_m =
      config.max_lookahead_dist_m() + robot.radius_m +
      config.min_obstacle_dist_m() *
          config.obstacle_association_cutoff_factor();
  obstacle_options_.bucket_size_m = config.obstacle_bucket_size_m();
  obstacle_options_.dynamic_exclusion_margin_m =
      config.include_dynamic_obstacles()
          ? config.dynamic_obstacle_scan_exclusion_margin_m()
          : -1.0;
  obstacle_options_.include_dynamic_obstacles =
      config.include_dynamic_obstacles();
  SetPredictionOptions(config_.evasion(), &obstacle_options_);
}

void TebPlanner::Reset() { band_.Clear(); }

TebPlanner::BandGoal TebPlanner::ComputeBandGoal(
    const LocalPlanInput& input) const {
  BandGoal goal;
  const PathWindow window(input.pose, *input.global_path, input.subgoal,
                          config_.max_lookahead_dist_m());
  goal.polyline = window.polyline();
  const Vec2 end = window.end();
  goal.pose = {end.x(), end.y(), window.EndHeading(input.subgoal.theta)};
  goal.zero_velocity =
      (end - input.goal.position()).norm() <= config_.final_goal_radius_m();
  if (goal.zero_velocity && !config_.free_goal_heading()) {
    goal.pose.theta = input.goal.theta;
  }
  const double sep = config_.global_plan_viapoint_sep_m();
  if (sep > 0.0) {
    // The band's end is fixed: a via-point right before it adds nothing.
    for (double s = sep; s < window.length() - 0.5 * sep; s += sep) {
      goal.via_points.push_back(window.PointAt(s));
    }
  }
  return goal;
}

void TebPlanner::InitBand(const Pose2& start, const std::vector<Vec2>& polyline,
                          double goal_theta, TimedElasticBand* band) const {
  band->InitAlongPolyline(start, polyline, goal_theta,
                          robot().v_max_mps * config_.dt_ref_s(),
                          robot().v_max_mps, robot().w_max_radps,
                          config_.dt_min_s(), config_.min_samples());
}

void TebPlanner::PrepareBand(const LocalPlanInput& input,
                             const BandGoal& goal) {
  if (!band_.empty()) {
    const Pose2 back = band_.Back();
    bool reinit =
        Distance(back, goal.pose) > config_.force_reinit_new_goal_dist_m();
    if (!config_.free_goal_heading() &&
        std::abs(WrapAngle(back.theta - goal.pose.theta)) >
            config_.force_reinit_new_goal_angular_rad()) {
      reinit = true;
    }
    for (int i = 0; i < band_.size() && !reinit; ++i) {
      reinit =
          Distance(band_.Pose(i), input.pose) > config_.max_band_radius_m();
    }
    if (!reinit && band_.PruneToStart(input.pose, config_.min_samples(),
                                      config_.max_warm_start_deviation_m())) {
      Pose2 end = goal.pose;
      if (config_.free_goal_heading()) end.theta = back.theta;
      band_.SetGoal(end);
      return;
    }
  }
  InitBand(input.pose, goal.polyline, goal.pose.theta, &band_);
}

bool TebPlanner::Feasible(const TimedElasticBand& band,
                          const Costmap& costmap) const {
  const int n = std::min(band.size(), config_.feasibility_check_no_poses());
  const double r = robot().radius_m;
  const OccupancyGrid& grid = costmap.grid();
  // Clearance of the footprint at p (negative: overlap) at time t.
  auto clearance = [&](const Vec2& p, double t) {
    return obstacles_.Clearance(p, t, r,
                                config_.dynamic_obstacle_prediction_horizon_s());
  };
  auto position = [&](int i) { return Vec2(band.pose(i)[0], band.pose(i)[1]); };
  const double c0 = clearance(position(0), 0.0);
  const bool start_in_wall = grid.OccupiedAt(band.pose(0)[0], band.pose(0)[1]);
  double t = 0.0;
  for (int i = 1; i < band.size(); ++i) {
    // Sample the segment too, so that a long jump cannot skip a wall.
    const Vec2 a = position(i - 1), b = position(i);
    const int samples = 1 + static_cast<int>((b - a).norm() / (0.5 * r));
    for (int k = 1; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      const Vec2 p = a + s * (b - a);
      // Anywhere: a band through a wall (or off the map) cannot be driven.
      if (!start_in_wall && grid.OccupiedAt(p.x(), p.y())) return false;
      if (i >= n) continue;
      // Near term: footprint overlap, allowed only while it shrinks.
      const double c = clearance(p, t + s * band.dt(i - 1));
      if (c < 0.0 && c < c0 - 1e-3) return false;
    }
    t += band.dt(i - 1);
  }
  return true;
}

Twist TebPlanner::BandCommand(const TimedElasticBand& band) const {
  // The motion from pose 0 to the first pose at least one control period
  // ahead: usually pose 1 (dt_ref > control period), as in the original;
  // later when the first intervals have collapsed (e.g. the band waits an
  // instant before turning on the spot), which would otherwise command a
  // standstill forever.
  int k = 1;
  double dt = band.dt(0);
  while (dt < config_.control_period_s() && k + 1 < band.size()) {
    dt += band.dt(k++);
  }
  const auto& a = band.pose(0);
  const auto& b = band.pose(k);
  const Vec2 delta(b[0] - a[0], b[1] - a[1]);
  const double dir = delta.x() * std::cos(a[2]) + delta.y() * std::sin(a[2]);
  double turn = 0.0;  // summed, so that turns beyond pi are kept
  for (int i = 0; i < k; ++i) {
    turn += WrapAngle(band.pose(i + 1)[2] - band.pose(i)[2]);
  }
  Twist cmd;
  cmd.v = (dir >= 0.0 ? 1.0 : -1.0) * delta.norm() / dt;
  cmd.w = turn / dt;
  return cmd;
}

LocalPlanResult TebPlanner::Stop(const LocalPlanInput& input) const {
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

LocalPlanResult TebPlanner::DoPlan(const LocalPlanInput& input) {
  obstacles_.Build(input, obstacle_options_);
  const BandGoal goal = ComputeBandGoal(input);
  if (Distance(input.pose, goal.pose) < kCoincidentM) {
    LocalPlanResult result = Stop(input);
    result.termination = PlanTermination::kOk;
    return result;
  }
  PrepareBand(input, goal);
  TebProblem problem;
  problem.obstacles = &obstacles_;
  // Via-points in or near an obstacle (the path runs through something the
  // map lacks) would pull the band into it.
  for (const Vec2& v : goal.via_points) {
    if (StaticClearance(v) >= config_.min_obstacle_dist_m()) {
      problem.via_points.push_back(v);
    }
  }
  problem.start_velocity = input.velocity;
  problem.zero_goal_velocity = goal.zero_velocity;
  int iterations = 0;
  const TebSolveStats stats =
      OptimizeCandidates(input, goal, problem, &iterations);
  if (!stats.usable || band_.size() < 2 || !Feasible(band_, *input.costmap)) {
    band_.Clear();
    LocalPlanResult result = Stop(input);
    result.iterations = iterations;
    return result;
  }
  LocalPlanResult result;
  result.trajectory.reserve(band_.size());
  for (int i = 0; i < band_.size(); ++i)
    result.trajectory.push_back(band_.Pose(i));
  const Twist planned = BandCommand(band_);
  const std::optional<Evasion> evasion = GuardCommand(
      input.pose, input.velocity, robot(), obstacles_, config_.evasion(), planned);
  result.command = ClampToLimits(evasion ? evasion->command : planned,
                                 input.velocity, robot(),
                                 config_.control_period_s());
  result.termination =
      evasion ? PlanTermination::kEvasive
              : stats.converged ? PlanTermination::kOk
                                : PlanTermination::kApproximate;
  result.iterations = iterations;
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kTeb, "teb", &TebPlanner::Create);

}  // namespace aio
