#include "planning/local/safety/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSlack = 1e-3;  // m: "not closer than now" tolerance
// m: how much closer than now a person must be predicted to come to count
// as walking into the robot (dodge).
constexpr double kDodgeCloseIn = 0.05;
// m: a scan return this close to a person's surface is the person's
// (keep_wall_margin), allowing for the scan's cells and the tracker's lag.
constexpr double kOwnReturnM = 0.1;

struct Disc {  // a pedestrian in the robot frame at the start of the rollout
  Vec2 position;
  Vec2 velocity;
  double radius;
};

// A world-frame vector in the robot's frame (rotation only).
Vec2 RotateToRobotFrame(const Pose2& pose, const Vec2& world) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return Vec2(c * world.x() + s * world.y(), -s * world.x() + c * world.y());
}

// The scan's returns (robot frame) that a rollout can come near.
std::vector<Vec2> NearReturns(const Scan& scan, double reach_m) {
  std::vector<Vec2> points;
  for (int i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges[i];
    if (r >= scan.range_max_m || r > reach_m) continue;
    const double a = scan.angle(i);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

// The smallest distances at one robot position, or over a rollout: from
// the robot's centre to the nearest scan return (`wall`) and to the nearest
// person's surface (`people`).
struct Margins {
  double wall = kInf;
  double people = kInf;

  // On the pedestrian scale: a return at d counts as d + static_bonus
  // (pedestrian margin - static margin), so that one threshold serves both.
  double Combined(double static_bonus) const { return std::min(wall + static_bonus, people); }
  void Include(const Margins& other) {
    wall = std::min(wall, other.wall);
    people = std::min(people, other.people);
  }
};

// Margins at robot position `p`, time t into the rollout.
Margins MarginsAt(const Vec2& p, double t, const std::vector<Vec2>& returns,
                  const std::vector<Disc>& discs) {
  Margins m;
  double wall_sq = kInf;
  for (const Vec2& q : returns) wall_sq = std::min(wall_sq, (q - p).squaredNorm());
  m.wall = std::sqrt(wall_sq);
  for (const Disc& d : discs) {
    m.people = std::min(m.people, (d.position + t * d.velocity - p).norm() - d.radius);
  }
  return m;
}

// What the filter accepts, from the margins the robot has now
// (SafetyFilterConfig.keep_wall_margin: walls and people apart, or one
// threshold on the pedestrian scale).
class Judge {
 public:
  Judge(const planning::SafetyFilterConfig& config, const Margins& now)
      : apart_(config.keep_wall_margin()),
        bonus_(config.min_clearance_m() - config.min_static_clearance_m()),
        combined_(std::min(config.min_clearance_m(), now.Combined(bonus_)) - kSlack),
        wall_(std::min(config.min_static_clearance_m(), now.wall) - kSlack),
        people_(std::min(config.min_clearance_m(), now.people) - kSlack) {}

  // Clear by the filter's margins, or (already closer) not closer than now.
  bool Admissible(const Margins& m) const {
    return apart_ ? m.wall >= wall_ && m.people >= people_ : Score(m) >= combined_;
  }
  // Keeps `people_m` to the people (apart: and the wall margin); on the
  // pedestrian scale otherwise.
  bool KeepsClear(const Margins& m, double people_m) const {
    return apart_ ? m.wall >= wall_ && m.people >= people_m : Score(m) >= people_m;
  }
  // Ranks what is not admissible: the larger clearance; apart, a command
  // that keeps the wall margin before one that does not, and of those that
  // do not, the one farther from the walls.
  bool Better(const Margins& a, const Margins& b) const {
    if (apart_) {
      const bool a_ok = a.wall >= wall_, b_ok = b.wall >= wall_;
      if (a_ok != b_ok) return a_ok;
      if (!a_ok) return a.wall > b.wall + 1e-9;
    }
    return Score(a) > Score(b) + 1e-9;
  }
  double Score(const Margins& m) const { return m.Combined(bonus_); }

 private:
  bool apart_;
  double bonus_;
  double combined_, wall_, people_;  // thresholds
};

int Steps(double horizon_s, double step_s) {
  return std::max(1, static_cast<int>(std::ceil(horizon_s / step_s - 1e-9)));
}

// Smallest margins over a rollout's steps 1..K of `horizon_s`, the
// command of each step `command_at(heading)` (robot frame).
template <typename CommandAt>
Margins Clearance(const planning::SafetyFilterConfig& config, double horizon_s,
                  const CommandAt& command_at, const std::vector<Vec2>& returns,
                  const std::vector<Disc>& discs) {
  const double dt = config.step_s();
  double x = 0.0, y = 0.0, th = 0.0;
  Margins worst;
  for (int k = 1, n = Steps(horizon_s, dt); k <= n; ++k) {
    AdvanceMidpoint(command_at(th), dt, &x, &y, &th);
    worst.Include(MarginsAt(Vec2(x, y), k * dt, returns, discs));
  }
  return worst;
}

// ... of `command` held for `horizon_s`.
Margins RolloutClearance(const planning::SafetyFilterConfig& config, double horizon_s,
                         const Twist& command, const std::vector<Vec2>& returns,
                         const std::vector<Disc>& discs) {
  return Clearance(config, horizon_s, [&](double) { return command; }, returns, discs);
}

Margins RolloutClearance(const planning::SafetyFilterConfig& config,
                         const Twist& command, const std::vector<Vec2>& returns,
                         const std::vector<Disc>& discs) {
  return RolloutClearance(config, config.horizon_s(), command, returns, discs);
}

// The command that turns the robot (heading `th`, robot frame) towards
// `heading` on the spot at full rate, then drives along it at full speed.
Twist TowardsHeading(const RobotModel& robot, double heading, double th, double dt) {
  const double err = WrapAngle(heading - th);
  if (std::abs(err) > robot.w_max_radps * dt) {
    return Twist{0.0, std::copysign(robot.w_max_radps, err)};
  }
  return Twist{robot.v_max_mps, err / dt};
}

// Smallest margins of the turn-then-drive manoeuvre towards `heading`.
Margins ManoeuvreClearance(const planning::SafetyFilterConfig& config, const RobotModel& robot,
                          double heading, const std::vector<Vec2>& returns,
                          const std::vector<Disc>& discs) {
  return Clearance(
      config, config.dodge().horizon_s(),
      [&](double th) { return TowardsHeading(robot, heading, th, config.step_s()); }, returns,
      discs);
}

// Whether someone, predicted at constant velocity, comes within
// min_clearance_m of the robot standing still within the dodge horizon,
// and closer than they are now.
bool Threatened(const planning::SafetyFilterConfig& config, const std::vector<Disc>& discs) {
  const double dt = config.step_s();
  for (const Disc& d : discs) {
    const double now = d.position.norm() - d.radius;
    for (int k = 1, n = Steps(config.dodge().horizon_s(), dt); k <= n; ++k) {
      const double at = (d.position + k * dt * d.velocity).norm() - d.radius;
      if (at < config.min_clearance_m() && at < now - kDodgeCloseIn) return true;
    }
  }
  return false;
}

// The dodge (DodgeConfig): nullopt when there is no threat or the planned
// command keeps clear over the dodge horizon.
std::optional<SafetyDecision> Dodge(const planning::SafetyFilterConfig& config,
                                    const RobotModel& robot, const std::vector<Vec2>& returns,
                                    const std::vector<Disc>& discs, const Judge& judge,
                                    const Twist& command, const FilterHints& hints) {
  if (discs.empty() || !Threatened(config, discs)) return std::nullopt;
  const double horizon = config.dodge().horizon_s();
  if (judge.Admissible(RolloutClearance(config, horizon, command, returns, discs))) {
    return std::nullopt;
  }
  const double dt = config.step_s();
  if (hints.dodge_heading_rad) {  // the dodge under way, while it keeps clear
    const double heading = *hints.dodge_heading_rad;
    const Margins m = ManoeuvreClearance(config, robot, heading, returns, discs);
    if (judge.Admissible(m)) {
      return SafetyDecision{TowardsHeading(robot, heading, 0.0, dt), true, judge.Score(m),
                            heading};
    }
  }
  // The direction nearest the subgoal's whose manoeuvre keeps clear; none:
  // the clearest, if it keeps dodge.min_clearance_m; else the one-second
  // filter's fallbacks (in a corridor there is nowhere to dodge to, and
  // people who avoid the robot make their own room).
  const int n = config.dodge().headings();
  std::optional<SafetyDecision> best, clearest;
  Margins clearest_margins;
  double best_turn = kInf;
  for (int k = 0; k < n; ++k) {
    const double heading = WrapAngle(-M_PI + 2.0 * M_PI * k / n);
    const double turn = std::abs(WrapAngle(heading - hints.preferred_heading_rad));
    if (turn > config.dodge().max_turn_rad() + 1e-9) continue;  // a sidestep, not a retreat
    const Margins m = ManoeuvreClearance(config, robot, heading, returns, discs);
    const SafetyDecision d{TowardsHeading(robot, heading, 0.0, dt), true, judge.Score(m),
                           heading};
    if (judge.Admissible(m) && turn < best_turn) {
      best_turn = turn;
      best = d;
    }
    if (!clearest || judge.Better(m, clearest_margins)) {
      clearest = d;
      clearest_margins = m;
    }
  }
  if (best) return best;
  if (clearest && judge.KeepsClear(clearest_margins, config.dodge().min_clearance_m())) {
    return clearest;
  }
  return std::nullopt;
}

// Crossing behind (CrossBehindConfig): the slower command (same arc) that
// lets the people walking across the way pass in front, or nullopt when
// the planned command keeps clear of them, when standing still does not
// keep clear either (then it is the dodge's or the one-second check's
// business), or when the robot is not driving forward.
std::optional<Twist> CrossBehind(const planning::SafetyFilterConfig& config,
                                 const std::vector<Disc>& discs, const Twist& command) {
  const planning::CrossBehindConfig& cb = config.cross_behind();
  if (!(command.v > 0.0)) return std::nullopt;
  std::vector<Disc> moving;
  double now = kInf;  // the people's clearance now
  for (const Disc& d : discs) {
    now = std::min(now, d.position.norm() - d.radius);
    if (d.velocity.norm() >= cb.min_speed_mps()) moving.push_back(d);
  }
  if (moving.empty()) return std::nullopt;
  const double threshold = std::min(config.min_clearance_m(), now) - kSlack;
  const std::vector<Vec2> no_returns;  // walls: the one-second check's
  const double h = cb.horizon_s();
  if (RolloutClearance(config, h, command, no_returns, moving).people >= threshold) {
    return std::nullopt;
  }
  if (RolloutClearance(config, h, Twist{0.0, 0.0}, no_returns, discs).people < threshold) {
    return std::nullopt;
  }
  std::vector<double> scales(cb.speed_scales().begin(), cb.speed_scales().end());
  if (scales.empty()) scales = {0.5, 0.25, 0.0};
  std::sort(scales.rbegin(), scales.rend());
  for (double s : scales) {
    const Twist slower{s * command.v, command.w};
    if (RolloutClearance(config, h, slower, no_returns, discs).people >= threshold) return slower;
  }
  return std::nullopt;
}

}  // namespace

absl::Status CheckSafetyFilterConfig(const planning::SafetyFilterConfig& config) {
  auto bad = [](const char* field, double value, const char* want) {
    return absl::InvalidArgumentError(
        absl::StrCat("safety.", field, " = ", value, ": must be ", want));
  };
  if (!(config.horizon_s() > 0.0) || !std::isfinite(config.horizon_s())) {
    return bad("horizon_s", config.horizon_s(), "> 0");
  }
  if (!(config.step_s() > 0.0) || config.step_s() > config.horizon_s()) {
    return bad("step_s", config.step_s(), "in (0, horizon_s]");
  }
  if (!(config.min_clearance_m() >= 0.0) || !std::isfinite(config.min_clearance_m())) {
    return bad("min_clearance_m", config.min_clearance_m(), ">= 0");
  }
  if (config.window_speeds() < 2 || config.window_turn_rates() < 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "safety.window_speeds = ", config.window_speeds(), ", window_turn_rates = ",
        config.window_turn_rates(), ": each must be >= 2"));
  }
  if (!(config.min_static_clearance_m() >= 0.0) ||
      config.min_static_clearance_m() > config.min_clearance_m()) {
    return bad("min_static_clearance_m", config.min_static_clearance_m(),
               "in [0, min_clearance_m]");
  }
  if (config.has_dodge()) {
    const planning::DodgeConfig& d = config.dodge();
    if (!(d.horizon_s() >= config.step_s()) || !std::isfinite(d.horizon_s())) {
      return bad("dodge.horizon_s", d.horizon_s(), ">= step_s");
    }
    if (!(d.min_clearance_m() >= 0.0) || d.min_clearance_m() > config.min_clearance_m()) {
      return bad("dodge.min_clearance_m", d.min_clearance_m(), "in [0, min_clearance_m]");
    }
    if (!(d.max_turn_rad() > 0.0) || d.max_turn_rad() > M_PI) {
      return bad("dodge.max_turn_rad", d.max_turn_rad(), "in (0, pi]");
    }
    if (d.headings() < 4) {
      return absl::InvalidArgumentError(
          absl::StrCat("safety.dodge.headings = ", d.headings(), ": must be >= 4"));
    }
  }
  for (double s : config.speed_scales()) {
    if (!(s >= 0.0 && s < 1.0)) return bad("speed_scales[]", s, "in [0, 1)");
  }
  if (config.has_cross_behind()) {
    const planning::CrossBehindConfig& c = config.cross_behind();
    if (!(c.horizon_s() >= config.step_s()) || !std::isfinite(c.horizon_s())) {
      return bad("cross_behind.horizon_s", c.horizon_s(), ">= step_s");
    }
    if (!(c.min_speed_mps() >= 0.0) || !std::isfinite(c.min_speed_mps())) {
      return bad("cross_behind.min_speed_mps", c.min_speed_mps(), ">= 0");
    }
    if (!(c.max_wait_s() > 0.0)) {
      return bad("cross_behind.max_wait_s", c.max_wait_s(), "> 0");
    }
    for (double s : c.speed_scales()) {
      if (!(s >= 0.0 && s < 1.0)) return bad("cross_behind.speed_scales[]", s, "in [0, 1)");
    }
  }
  return absl::OkStatus();
}

SafetyDecision FilterCommand(const planning::SafetyFilterConfig& config,
                             const RobotModel& robot, const Pose2& pose,
                             const Scan& scan,
                             const std::vector<DynamicObstacle>& obstacles,
                             const Twist& planned, const FilterHints& hints) {
  Twist command = planned;
  const double horizon =
      config.has_dodge() ? std::max(config.horizon_s(), config.dodge().horizon_s())
                         : config.horizon_s();
  const double reach = std::max(std::abs(robot.v_max_mps), std::abs(robot.v_min_mps)) *
                           horizon +
                       config.min_clearance_m() + 0.5;  // the larger margin
  std::vector<Vec2> returns = NearReturns(scan, reach);
  std::vector<Disc> discs;
  if (config.predict_obstacles()) {
    for (const DynamicObstacle& o : obstacles) {
      discs.push_back({RotateToRobotFrame(pose, o.position - pose.position()),
                       RotateToRobotFrame(pose, o.velocity), o.radius});
    }
  }
  if (config.keep_wall_margin() && !discs.empty()) {
    // The people's own returns are theirs, not the walls': the discs stand
    // for them (else a person beside the robot would lower the wall margin
    // to their distance).
    returns.erase(std::remove_if(returns.begin(), returns.end(),
                                 [&](const Vec2& q) {
                                   for (const Disc& d : discs) {
                                     if ((q - d.position).norm() <= d.radius + kOwnReturnM) {
                                       return true;
                                     }
                                   }
                                   return false;
                                 }),
                  returns.end());
  }
  // Admissible: clear by the margins, or (already closer) not closer than
  // now.
  const Judge judge(config, MarginsAt(Vec2::Zero(), 0.0, returns, discs));
  auto admissible = [&](const Twist& c, Margins* margins) {
    *margins = RolloutClearance(config, c, returns, discs);
    return judge.Admissible(*margins);
  };
  if (config.has_dodge()) {
    if (std::optional<SafetyDecision> dodge =
            Dodge(config, robot, returns, discs, judge, planned, hints)) {
      return *dodge;
    }
  }
  // Crossing behind: the slower command stands in for the planned one.
  bool waited = false;
  if (config.has_cross_behind() && hints.allow_cross_behind) {
    if (std::optional<Twist> slower = CrossBehind(config, discs, planned)) {
      command = *slower;
      waited = true;
    }
  }
  auto done = [&](SafetyDecision d) {
    d.waited = waited;
    d.intervened = d.intervened || waited;
    return d;
  };
  Margins margins;
  if (admissible(command, &margins)) {
    return done({command, false, judge.Score(margins), std::nullopt});
  }

  std::vector<double> scales(config.speed_scales().begin(), config.speed_scales().end());
  if (scales.empty()) scales = {0.75, 0.5, 0.25, 0.0};
  std::sort(scales.rbegin(), scales.rend());
  // (command, its rollout's margins) of every fallback looked at.
  std::vector<std::pair<Twist, Margins>> tried;
  for (double s : scales) {
    // Slower along the same arc: the smallest change to what was planned.
    const Twist slower{s * command.v, command.w};
    if (admissible(slower, &margins)) return done({slower, true, judge.Score(margins)});
    tried.emplace_back(slower, margins);
  }
  const size_t scaled = tried.size();
  if (config.escape()) {
    // The command window: the admissible command nearest the planned one,
    // or (none admissible: someone walks into the robot) the one keeping
    // the largest clearance.
    const int nv = config.window_speeds();
    const int nw = config.window_turn_rates();
    for (int i = 0; i < nv; ++i) {
      const double v = robot.v_min_mps + (robot.v_max_mps - robot.v_min_mps) * i / (nv - 1);
      for (int j = 0; j < nw; ++j) {
        const Twist c{v, -robot.w_max_radps + 2.0 * robot.w_max_radps * j / (nw - 1)};
        tried.emplace_back(c, RolloutClearance(config, c, returns, discs));
      }
    }
  }
  const double v_span = std::max(1e-9, robot.v_max_mps - robot.v_min_mps);
  const double w_span = std::max(1e-9, 2.0 * robot.w_max_radps);
  SafetyDecision nearest{command, true, -kInf}, clearest{command, true, -kInf};
  std::optional<Margins> clearest_margins;
  double nearest_change = kInf;
  for (size_t k = 0; k < tried.size(); ++k) {
    const auto& [c, m] = tried[k];
    // The slower commands are known not admissible.
    const bool ok = k >= scaled && judge.Admissible(m);
    const double change = std::abs(c.v - command.v) / v_span + std::abs(c.w - command.w) / w_span;
    if (ok && change < nearest_change) {
      nearest_change = change;
      nearest = {c, true, judge.Score(m)};
    }
    if (!clearest_margins || judge.Better(m, *clearest_margins)) {
      clearest = {c, true, judge.Score(m)};
      clearest_margins = m;
    }
  }
  return done(nearest_change < kInf ? nearest : clearest);
}

SafetyFilteredPlanner::SafetyFilteredPlanner(
    std::unique_ptr<LocalPlanner> inner, const planning::SafetyFilterConfig& config)
    : LocalPlanner(inner->name(), inner->robot()),
      inner_(std::move(inner)),
      config_(config) {}

std::unique_ptr<LocalPlanner> SafetyFilteredPlanner::Clone() const {
  auto copy = std::make_unique<SafetyFilteredPlanner>(inner_->Clone(), config_);
  copy->interventions_ = interventions_;
  copy->dodge_heading_world_ = dodge_heading_world_;
  copy->waiting_since_s_ = waiting_since_s_;
  copy->no_wait_until_s_ = no_wait_until_s_;
  return copy;
}

LocalPlanResult SafetyFilteredPlanner::DoPlan(const LocalPlanInput& input) {
  absl::StatusOr<LocalPlanResult> planned = inner_->Plan(input);
  if (!planned.ok()) {
    // Cannot happen: the input passed this planner's validation, which is
    // the inner's. Stop rather than drive blind.
    LocalPlanResult stop;
    stop.termination = PlanTermination::kInfeasible;
    return stop;
  }
  LocalPlanResult result = *std::move(planned);
  // The subgoal's direction in the robot frame: where a dodge should lean.
  const Vec2 to_subgoal = input.subgoal.position() - input.pose.position();
  FilterHints hints;
  hints.preferred_heading_rad =
      WrapAngle(std::atan2(to_subgoal.y(), to_subgoal.x()) - input.pose.theta);
  if (dodge_heading_world_) {
    hints.dodge_heading_rad = WrapAngle(*dodge_heading_world_ - input.pose.theta);
  }
  hints.allow_cross_behind = input.time_s >= no_wait_until_s_;
  const SafetyDecision decision = FilterCommand(config_, robot(), input.pose, *input.scan,
                                                *input.obstacles, result.command, hints);
  if (!decision.waited) {
    waiting_since_s_.reset();
  } else if (!waiting_since_s_) {
    waiting_since_s_ = input.time_s;
  } else if (input.time_s - *waiting_since_s_ >= config_.cross_behind().max_wait_s()) {
    // Nobody waits forever: go on without waiting for as long.
    no_wait_until_s_ = input.time_s + config_.cross_behind().max_wait_s();
    waiting_since_s_.reset();
  }
  dodge_heading_world_.reset();
  if (decision.dodge_heading_rad) {
    dodge_heading_world_ = WrapAngle(*decision.dodge_heading_rad + input.pose.theta);
  }
  if (decision.intervened) {
    ++interventions_;
    result.command = decision.command;
    result.termination = PlanTermination::kFiltered;
  }
  if (result.driven_by.empty()) result.driven_by = inner_->name();
  return result;
}

}  // namespace aio
