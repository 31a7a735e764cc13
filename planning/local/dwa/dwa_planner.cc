#include "planning/local/dwa/dwa_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "planning/local/local_planner_registry.h"

namespace aio {
namespace {

// Samples `n` values evenly over [lo, hi] (its midpoint when n == 1), plus
// `extra` when it lies inside; sorted, without duplicates.
void SampleRange(double lo, double hi, int n, double extra,
                 std::vector<double>* out) {
  out->clear();
  if (n == 1 || hi - lo < 1e-12) {
    out->push_back(n == 1 ? 0.5 * (lo + hi) : lo);
  } else {
    for (int i = 0; i + 1 < n; ++i) {
      out->push_back(lo + (hi - lo) * i / (n - 1));
    }
    out->push_back(hi);  // exactly, so that no sample exceeds the window
  }
  if (extra >= lo && extra <= hi) out->push_back(extra);
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end(),
                         [](double a, double b) { return b - a < 1e-12; }),
             out->end());
}

double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u =
      len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

absl::Status CheckConfig(const planning::DwaConfig& c) {
  const auto bad = [](const char* field, double value, const char* why) {
    return absl::InvalidArgumentError(
        absl::StrCat("dwa.", field, " = ", value, ": ", why));
  };
  if (c.v_samples() < 1) return bad("v_samples", c.v_samples(), "must be >= 1");
  if (c.w_samples() < 1) return bad("w_samples", c.w_samples(), "must be >= 1");
  if (!(c.sim_dt_s() > 0.0))
    return bad("sim_dt_s", c.sim_dt_s(), "must be > 0");
  if (!(c.sim_time_s() >= c.sim_dt_s())) {
    return bad("sim_time_s", c.sim_time_s(), "must be >= sim_dt_s");
  }
  if (!(c.control_period_s() > 0.0)) {
    return bad("control_period_s", c.control_period_s(), "must be > 0");
  }
  if (!(c.clearance_cap_m() > 0.0)) {
    return bad("clearance_cap_m", c.clearance_cap_m(), "must be > 0");
  }
  if (!(c.path_distance_scale_m() > 0.0)) {
    return bad("path_distance_scale_m", c.path_distance_scale_m(),
               "must be > 0");
  }
  const std::pair<const char*, double> non_negative[] = {
      {"goal_heading_weight", c.goal_heading_weight()},
      {"clearance_weight", c.clearance_weight()},
      {"path_alignment_weight", c.path_alignment_weight()},
      {"speed_weight", c.speed_weight()},
      {"goal_distance_weight", c.goal_distance_weight()},
      {"min_clearance_m", c.min_clearance_m()},
      {"heading_fade_distance_m", c.heading_fade_distance_m()},
      {"scan_no_hit_margin_m", c.scan_no_hit_margin_m()}};
  for (const auto& [field, value] : non_negative) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      return bad(field, value, "must be >= 0");
    }
  }
  if (!(c.guide_resolution_m() > 0.0)) {
    return bad("guide_resolution_m", c.guide_resolution_m(), "must be > 0");
  }
  if (!(c.guide_carrot_m() > 0.0)) {
    return bad("guide_carrot_m", c.guide_carrot_m(), "must be > 0");
  }
  if (!(c.guide_range_m() > 0.0)) {
    return bad("guide_range_m", c.guide_range_m(), "must be > 0");
  }
  if (!(c.guide_inflation_m() >= 0.0) ||
      !std::isfinite(c.guide_inflation_m())) {
    return bad("guide_inflation_m", c.guide_inflation_m(), "must be >= 0");
  }
  if (!(c.guide_margin_m() >= 0.0) || !std::isfinite(c.guide_margin_m())) {
    return bad("guide_margin_m", c.guide_margin_m(), "must be >= 0");
  }
  if (!(c.min_clearance_m() < c.clearance_cap_m())) {
    return bad("min_clearance_m", c.min_clearance_m(),
               "must be < clearance_cap_m");
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::unique_ptr<LocalPlanner>> DwaPlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const absl::Status status = CheckConfig(config.dwa());
  if (!status.ok()) return status;
  if (!(robot.v_max_mps > robot.v_min_mps)) {
    return absl::InvalidArgumentError(
        absl::StrCat("dwa: robot v_max_mps = ", robot.v_max_mps,
                     " must exceed v_min_mps = ", robot.v_min_mps));
  }
  return std::unique_ptr<LocalPlanner>(
      new DwaPlanner(LocalPlannerLabel(config), robot, config.dwa()));
}

DwaPlanner::DwaPlanner(std::string name, const RobotModel& robot,
                       const planning::DwaConfig& config)
    : LocalPlanner(std::move(name), robot), config_(config), guide_(config) {
  steps_ = std::max(1, static_cast<int>(std::lround(config.sim_time_s() /
                                                    config.sim_dt_s())));
  times_.resize(steps_ + 1);
  step_m_.resize(steps_ + 1);
  for (int k = 0; k <= steps_; ++k) times_[k] = k * config.sim_dt_s();
}

void DwaPlanner::BuildWindow(const Twist& current) {
  const RobotModel& r = robot();
  const double dv = r.acc_lin_mps2 * config_.control_period_s();
  const double dw = r.acc_ang_radps2 * config_.control_period_s();
  // The window around the current velocity, clipped to the limits. A
  // current velocity outside the limits (e.g. pushed) yields the limit.
  double v_lo = std::clamp(current.v - dv, r.v_min_mps, r.v_max_mps);
  double v_hi = std::clamp(current.v + dv, r.v_min_mps, r.v_max_mps);
  double w_lo = std::clamp(current.w - dw, -r.w_max_radps, r.w_max_radps);
  double w_hi = std::clamp(current.w + dw, -r.w_max_radps, r.w_max_radps);
  SampleRange(v_lo, v_hi, config_.v_samples(), 0.0, &v_window_);
  SampleRange(w_lo, w_hi, config_.w_samples(), 0.0, &w_window_);
  w_cos_.resize(w_window_.size());
  w_sin_.resize(w_window_.size());
  for (size_t j = 0; j < w_window_.size(); ++j) {
    w_cos_[j] = std::cos(w_window_[j] * config_.sim_dt_s());
    w_sin_[j] = std::sin(w_window_[j] * config_.sim_dt_s());
  }
}

void DwaPlanner::SelectPathSegments(const LocalPlanInput& input) {
  seg_a_.clear();
  seg_b_.clear();
  const Path2& path = *input.global_path;
  // Segments that a roll-out end can be nearest to within the scale.
  const double radius =
      std::max(std::abs(robot().v_max_mps), std::abs(robot().v_min_mps)) *
          config_.sim_time_s() +
      config_.path_distance_scale_m();
  const Vec2 p = input.pose.position();
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i].position(), b = path[i + 1].position();
    if (SegmentDistance(p, a, b) <= radius) {
      seg_a_.push_back(a);
      seg_b_.push_back(b);
    }
  }
}

void DwaPlanner::UseRouteForAlignment(const std::vector<Vec2>& route) {
  seg_a_.clear();
  seg_b_.clear();
  for (size_t i = 0; i + 1 < route.size(); ++i) {
    seg_a_.push_back(route[i]);
    seg_b_.push_back(route[i + 1]);
  }
}

double DwaPlanner::PathDistance(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < seg_a_.size(); ++i) {
    best = std::min(best, SegmentDistance(p, seg_a_[i], seg_b_[i]));
  }
  return best;
}

void DwaPlanner::Rollout(const Pose2& start, double v, size_t w_index,
                         Pose2* out) const {
  const double dt = config_.sim_dt_s();
  const double w = w_window_[w_index];
  const double cw = w_cos_[w_index], sw = w_sin_[w_index];
  double c = start_cos_, s = start_sin_;
  out[0] = start;
  const bool turning = std::abs(w) > 1e-9;
  const double r = turning ? v / w : 0.0;
  for (int k = 1; k <= steps_; ++k) {
    const double nc = c * cw - s * sw, ns = s * cw + c * sw;
    Pose2& p = out[k];
    const Pose2& q = out[k - 1];
    if (turning) {
      p.x = q.x + r * (ns - s);
      p.y = q.y - r * (nc - c);
    } else {
      p.x = q.x + v * dt * c;
      p.y = q.y + v * dt * s;
    }
    c = nc;
    s = ns;
    p.theta = start.theta + w * dt * k;  // unwrapped; Score wraps
  }
}

double DwaPlanner::Score(const CallContext& ctx, double v, double clearance,
                         const Pose2& end) const {
  const double dx = ctx.target.x() - end.x, dy = ctx.target.y() - end.y;
  const double dist = std::hypot(dx, dy);
  double heading = std::abs(WrapAngle(std::atan2(dy, dx) - end.theta)) / M_PI;
  if (config_.heading_fade_distance_m() > 0.0) {
    heading *= std::min(1.0, dist / config_.heading_fade_distance_m());
  }
  const double progress = ctx.start_goal_distance - dist;
  const double goal =
      std::clamp((ctx.reach_m - progress) / (2.0 * ctx.reach_m), 0.0, 1.0);
  const double clear =
      1.0 - std::clamp(clearance, 0.0, config_.clearance_cap_m()) /
                config_.clearance_cap_m();
  const double path = seg_a_.empty()
                          ? 0.0
                          : std::min(1.0, PathDistance(end.position()) /
                                              config_.path_distance_scale_m());
  const RobotModel& r = robot();
  const double speed = (r.v_max_mps - v) / (r.v_max_mps - r.v_min_mps);
  return config_.goal_heading_weight() * heading +
         config_.goal_distance_weight() * goal +
         config_.clearance_weight() * clear +
         config_.path_alignment_weight() * path +
         config_.speed_weight() * speed;
}

DwaPlanner::CallContext DwaPlanner::PrepareCall(const LocalPlanInput& input) {
  const RobotModel& r = robot();
  CallContext ctx;
  ctx.input = &input;
  ctx.reach_m =
      std::max(1e-6, std::max(std::abs(r.v_max_mps), std::abs(r.v_min_mps)) *
                         config_.sim_time_s());
  BuildWindow(input.velocity);
  SelectPathSegments(input);
  ctx.target = input.subgoal.position();
  if (config_.use_local_guide()) {
    const double inflation =
        r.radius_m + config_.min_clearance_m() + config_.guide_inflation_m();
    const std::optional<Vec2> carrot = guide_.Carrot(
        *input.costmap, config_.use_scan() ? input.scan : nullptr, input.pose,
        ctx.target, inflation, config_.scan_no_hit_margin_m());
    if (carrot.has_value()) {
      ctx.target = *carrot;
      if (guide_.detour()) UseRouteForAlignment(guide_.route());
    }
  }
  ctx.start_goal_distance = (ctx.target - input.pose.position()).norm();
  clearance_.Reset(input.costmap, input.pose, r.radius_m,
                   config_.clearance_cap_m(), ctx.reach_m);
  if (config_.use_scan()) {
    clearance_.AddScan(*input.scan, config_.scan_no_hit_margin_m());
  }
  if (config_.use_obstacle_predictions()) {
    clearance_.SetObstacles(input.obstacles, config_.sim_time_s());
  }
  // Already too close: allow roll-outs that never get closer (escapes),
  // within a tolerance for the float arithmetic of the scan points.
  constexpr double kEscapeToleranceM = 1e-4;
  const double start_clearance =
      clearance_.PointClearance(input.pose.position(), 0.0);
  ctx.stop_below =
      std::min(config_.min_clearance_m(), start_clearance - kEscapeToleranceM);
  start_cos_ = std::cos(input.pose.theta);
  start_sin_ = std::sin(input.pose.theta);
  return ctx;
}

void DwaPlanner::EvaluateRow(const CallContext& ctx, double v, Best* best,
                             int* iterations) {
  const Pose2& start = ctx.input->pose;
  const int n = steps_ + 1;
  row_poses_.resize(w_window_.size() * n);
  // Roll out the whole row, select the scan points near it once.
  double lo_x = start.x, hi_x = lo_x, lo_y = start.y, hi_y = lo_y;
  for (size_t j = 0; j < w_window_.size(); ++j) {
    Pose2* traj = &row_poses_[j * n];
    Rollout(start, v, j, traj);
    for (int k = 1; k < n; ++k) {
      lo_x = std::min(lo_x, traj[k].x), hi_x = std::max(hi_x, traj[k].x);
      lo_y = std::min(lo_y, traj[k].y), hi_y = std::max(hi_y, traj[k].y);
    }
  }
  clearance_.SelectNear(lo_x, lo_y, hi_x, hi_y);
  std::fill(step_m_.begin(), step_m_.end(), std::abs(v) * config_.sim_dt_s());
  for (size_t j = 0; j < w_window_.size(); ++j) {
    const Pose2* traj = &row_poses_[j * n];
    ++*iterations;
    const double clearance =
        clearance_.Evaluate(traj + 1, times_.data() + 1, step_m_.data() + 1,
                            steps_, ctx.stop_below);
    if (clearance < ctx.stop_below) continue;
    const double cost = Score(ctx, v, clearance, traj[steps_]);
    if (cost < best->cost) {
      best->cost = cost;
      best->command = Twist{v, w_window_[j]};
      best_poses_.assign(traj, traj + n);
    }
  }
}

LocalPlanResult DwaPlanner::DoPlan(const LocalPlanInput& input) {
  const CallContext ctx = PrepareCall(input);
  LocalPlanResult result;
  Best best;
  for (double v : v_window_) EvaluateRow(ctx, v, &best, &result.iterations);
  if (!std::isfinite(best.cost)) {
    result.termination = PlanTermination::kInfeasible;
    result.command = ClampToLimits(Twist{0.0, 0.0}, input.velocity, robot(),
                                   config_.control_period_s());
    result.trajectory = {input.pose};
    return result;
  }
  result.command = best.command;
  result.trajectory = best_poses_;
  for (Pose2& p : result.trajectory) p.theta = WrapAngle(p.theta);
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kDwa, "dwa", &DwaPlanner::Create);

}  // namespace aio
