#include "planning/local/lattice/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <queue>
#include <string>
#include <tuple>

#include "absl/container/flat_hash_map.h"
#include "planning/local/common/path_window.h"
#include "planning/local/common/social_rollout.h"
#include "planning/local/config_check.h"
#include "planning/local/local_planner_registry.h"
#include "planning/switch/world_lookahead.h"

namespace aio {
namespace {

// Largest route grid side (cells); beyond it the heuristic is straight-line.
constexpr int kMaxRouteSide = 500;
// People slower than this block the route grid (the heuristic) as walls.
constexpr double kStandingMps = 0.1;

double Sq(double x) { return x * x; }

// cos and sin of a small angle (|a| <= 0.25: to double precision) by their
// series, else by libm.
void CosSin(double a, double* c, double* s) {
  if (std::abs(a) > 0.25) {
    *c = std::cos(a);
    *s = std::sin(a);
    return;
  }
  const double a2 = a * a;
  *s = a * (1 - a2 / 6 * (1 - a2 / 20 * (1 - a2 / 42 * (1 - a2 / 72 * (1 - a2 / 110)))));
  *c = 1 - a2 / 2 * (1 - a2 / 12 * (1 - a2 / 30 * (1 - a2 / 56 * (1 - a2 / 90 * (1 - a2 / 132)))));
}

double Approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

absl::StatusOr<std::unique_ptr<LocalPlanner>> LatticePlanner::Create(
    const proto::LocalPlannerConfig& config, const RobotModel& robot) {
  const planning::LatticeConfig& c = config.lattice();
  constexpr absl::string_view kName = "lattice";
  const absl::Status checks[] = {
      CheckConfigField(kName, c.step_s() > 0.0, "step_s", c.step_s(), "> 0"),
      CheckConfigField(kName, c.horizon_s() >= c.step_s(), "horizon_s", c.horizon_s(),
                       ">= step_s"),
      CheckConfigField(kName, c.horizon_s() / c.step_s() <= 200.0, "horizon_s", c.horizon_s(),
                       "<= 200 steps of step_s"),
      CheckConfigField(kName, c.target_ahead_m() > 0.0, "target_ahead_m", c.target_ahead_m(),
                       "> 0"),
      CheckConfigField(kName, c.target_radius_m() > 0.0, "target_radius_m",
                       c.target_radius_m(), "> 0"),
      CheckConfigField(kName, c.cell_m() > 0.0, "cell_m", c.cell_m(), "> 0"),
      CheckConfigField(kName, c.heading_bins() >= 4, "heading_bins", c.heading_bins(), ">= 4"),
      CheckConfigField(kName, c.max_expansions() >= 1, "max_expansions", c.max_expansions(),
                       ">= 1"),
      CheckConfigField(kName, c.person_margin_m() >= 0.0, "person_margin_m",
                       c.person_margin_m(), ">= 0"),
      CheckConfigField(kName, c.person_clearance_m() > 0.0, "person_clearance_m",
                       c.person_clearance_m(), "> 0"),
      CheckConfigField(kName, c.person_weight() >= 0.0, "person_weight", c.person_weight(),
                       ">= 0"),
      CheckConfigField(kName, c.clearance_growth_mps() >= 0.0, "clearance_growth_mps",
                       c.clearance_growth_mps(), ">= 0"),
      CheckConfigField(kName, c.margin_growth_mps() >= 0.0, "margin_growth_mps",
                       c.margin_growth_mps(), ">= 0"),
      CheckConfigField(kName, c.wall_margin_m() >= 0.0, "wall_margin_m", c.wall_margin_m(),
                       ">= 0"),
      CheckConfigField(kName, c.wall_clearance_m() > 0.0, "wall_clearance_m",
                       c.wall_clearance_m(), "> 0"),
      CheckConfigField(kName, c.wall_weight() >= 0.0, "wall_weight", c.wall_weight(), ">= 0"),
      CheckConfigField(kName, c.prediction_s() >= 0.0, "prediction_s", c.prediction_s(),
                       ">= 0"),
      CheckConfigField(kName, c.people_range_m() > 0.0, "people_range_m", c.people_range_m(),
                       "> 0"),
      CheckConfigField(kName, c.grid_margin_m() >= 0.0, "grid_margin_m", c.grid_margin_m(),
                       ">= 0"),
      CheckConfigField(kName, c.substeps() >= 1, "substeps", c.substeps(), ">= 1"),
      CheckConfigField(kName, c.escape_weight() >= 0.0, "escape_weight", c.escape_weight(),
                       ">= 0"),
      CheckConfigField(kName, c.turn_rates() >= 1, "turn_rates", c.turn_rates(), ">= 1"),
      CheckConfigField(kName, c.heuristic_weight() >= 1.0, "heuristic_weight",
                       c.heuristic_weight(), ">= 1"),
      CheckConfigField(kName, c.switch_weight() >= 0.0, "switch_weight", c.switch_weight(),
                       ">= 0"),
      CheckConfigField(kName, c.reverse_weight() >= 0.0, "reverse_weight", c.reverse_weight(),
                       ">= 0"),
      CheckConfigField(kName, c.unforeseen_turn_weight() >= 0.0, "unforeseen_turn_weight",
                       c.unforeseen_turn_weight(), ">= 0"),
      CheckConfigField(kName, c.nudge_after_s() >= 0.0, "nudge_after_s", c.nudge_after_s(),
                       ">= 0"),
      CheckConfigField(kName, c.nudge_margin_m() >= 0.0, "nudge_margin_m", c.nudge_margin_m(),
                       ">= 0"),
      CheckConfigField(kName, c.nudge_move_m() > 0.0, "nudge_move_m", c.nudge_move_m(), "> 0"),
      CheckConfigField(kName, c.nudge_speed_mps() >= 0.0, "nudge_speed_mps", c.nudge_speed_mps(),
                       ">= 0"),
      CheckConfigField(kName, c.fallback_survive_s() >= 0.0, "fallback_survive_s",
                       c.fallback_survive_s(), ">= 0"),
      CheckConfigField(kName, c.traffic_weight() >= 0.0, "traffic_weight", c.traffic_weight(),
                       ">= 0"),
      CheckConfigField(kName, c.traffic_memory_s() > 0.0, "traffic_memory_s",
                       c.traffic_memory_s(), "> 0"),
  };
  if (absl::Status s = FirstError(checks); !s.ok()) return s;
  if (absl::Status s = CheckSocialPrediction(kName, c.social_prediction()); !s.ok()) return s;
  return std::unique_ptr<LocalPlanner>(
      new LatticePlanner(LocalPlannerLabel(config), robot, c));
}

Vec2 LatticePlanner::Target(const LocalPlanInput& input) const {
  const Path2 none;
  const Path2& path = input.global_path->size() >= 2 ? *input.global_path : none;
  // Along the path to its end (the subgoal when there is no path): the
  // goal, or where a navigation behaviour leads (a refuge to give way in).
  const Pose2& end = path.empty() ? input.subgoal : path.back();
  return PathWindow(input.pose, path, end, config_.target_ahead_m()).end();
}

void LatticePlanner::BuildRoute(const Costmap& costmap, const Vec2& from,
                                const Vec2& target) {
  const OccupancyGrid& g = costmap.grid();
  const double res = config_.cell_m();
  const double margin = config_.grid_margin_m() + config_.horizon_s() * robot().v_max_mps;
  const double x0 = std::max(g.origin_x_m, std::min(from.x(), target.x()) - margin);
  const double y0 = std::max(g.origin_y_m, std::min(from.y(), target.y()) - margin);
  const double x1 = std::min(g.origin_x_m + g.width * g.resolution_m,
                             std::max(from.x(), target.x()) + margin);
  const double y1 = std::min(g.origin_y_m + g.height * g.resolution_m,
                             std::max(from.y(), target.y()) + margin);
  route_x0_ = x0;
  route_y0_ = y0;
  route_w_ = static_cast<int>(std::ceil((x1 - x0) / res));
  route_h_ = static_cast<int>(std::ceil((y1 - y0) / res));
  if (route_w_ <= 0 || route_h_ <= 0 || route_w_ > kMaxRouteSide || route_h_ > kMaxRouteSide) {
    route_w_ = route_h_ = 0;
    route_.clear();
    return;
  }
  const int n = route_w_ * route_h_;
  route_.assign(n, -1.0f);
  const double clear = robot().radius_m + config_.wall_margin_m();
  std::vector<uint8_t> free(n);
  for (int k = 0; k < n; ++k) {
    free[k] = costmap.DistanceAt(x0 + (k % route_w_ + 0.5) * res,
                                 y0 + (k / route_w_ + 0.5) * res) >= clear;
  }
  // People standing (or nearly) block the route as walls do: the way round
  // them is what the search should look at first.
  for (const Standing& p : standing_) {
    const double r = p.radius + robot().radius_m + config_.person_margin_m();
    const int i0 = std::max(0, static_cast<int>((p.at.x() - r - x0) / res));
    const int i1 = std::min(route_w_ - 1, static_cast<int>((p.at.x() + r - x0) / res));
    const int j0 = std::max(0, static_cast<int>((p.at.y() - r - y0) / res));
    const int j1 = std::min(route_h_ - 1, static_cast<int>((p.at.y() + r - y0) / res));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Vec2 c(x0 + (i + 0.5) * res, y0 + (j + 0.5) * res);
        if ((c - p.at).squaredNorm() < r * r) free[j * route_w_ + i] = 0;
      }
    }
  }
  // traffic_weight: a metre costs the more where people have been, as the
  // search's seconds do at full speed (so the field stays a lower bound).
  std::vector<float> toll;
  const double traffic_weight = config_.traffic_weight();
  if (traffic_weight > 0.0) {
    toll.resize(n);
    for (int k = 0; k < n; ++k) {
      toll[k] = static_cast<float>(
          1.0 + traffic_weight * traffic_.Share(x0 + (k % route_w_ + 0.5) * res,
                                                y0 + (k / route_w_ + 0.5) * res));
    }
  }
  const int ti = std::clamp(static_cast<int>((target.x() - x0) / res), 0, route_w_ - 1);
  const int tj = std::clamp(static_cast<int>((target.y() - y0) / res), 0, route_h_ - 1);
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int start = tj * route_w_ + ti;
  route_[start] = 0.0f;
  open.push({0.0f, start});
  const float diagonal = static_cast<float>(res * std::sqrt(2.0));
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > route_[c]) continue;
    const int i = c % route_w_, j = c / route_w_;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= route_w_ || nj >= route_h_) continue;
        const int nc = nj * route_w_ + ni;
        if (!free[nc]) continue;
        // No corner cutting past a wall.
        if (di != 0 && dj != 0 && (!free[j * route_w_ + ni] || !free[nj * route_w_ + i])) {
          continue;
        }
        float step = di != 0 && dj != 0 ? diagonal : static_cast<float>(res);
        if (!toll.empty()) step *= 0.5f * (toll[c] + toll[nc]);
        const float nd = d + step;
        if (route_[nc] < 0.0f || nd < route_[nc]) {
          route_[nc] = nd;
          open.push({nd, nc});
        }
      }
    }
  }
}

double LatticePlanner::Heuristic(double x, double y) const {
  const double dx = x - target_.x(), dy = y - target_.y();
  if (route_w_ > 0) {
    const int i = static_cast<int>(std::floor((x - route_x0_) / config_.cell_m()));
    const int j = static_cast<int>(std::floor((y - route_y0_) / config_.cell_m()));
    if (i >= 0 && j >= 0 && i < route_w_ && j < route_h_) {
      const double r = route_[j * route_w_ + i];
      // The way round the walls, when surely longer than the straight line
      // (the test leaves a margin for hypot's rounding).
      if (r >= 0.0 && r * r > (dx * dx + dy * dy) * (1.0 + 1e-9)) return r / robot().v_max_mps;
      // Off the route (in a wall's margin, or cut off): straight-line
      // distance plus the grid's margin, so routed states are preferred.
      const double straight = std::hypot(dx, dy);
      return (r >= 0.0 ? std::max(r, straight) : straight + config_.grid_margin_m()) /
             robot().v_max_mps;
    }
  }
  return std::hypot(dx, dy) / robot().v_max_mps;
}

bool LatticePlanner::Simulate(const Costmap& costmap, const Node& from, const Heading& heading,
                              double v_cmd, double w_cmd, const std::vector<int>& near,
                              bool escaping, Node* to) const {
  const int substeps = config_.substeps();
  const double h = config_.step_s() / substeps;
  const double wall_hard = robot().radius_m + config_.wall_margin_m();
  const size_t num_people = people_.size();
  double x = from.x, y = from.y, theta = from.theta, v = from.v, w = from.w;
  double cost = 0.0;
  double last_wall = from.wall;
  // DistanceAt is sqrt(2)-Lipschitz (bilinear over an exact distance
  // field): until the robot has gone wall_slack (m) from where it was last
  // looked up, it cannot be within the wall band, and is not looked up.
  const double wall_band = wall_hard + config_.wall_clearance_m();
  double wall_slack = (from.wall - wall_band) / std::sqrt(2.0);
  double gone = 0.0;
  const double target_r2 = Sq(config_.target_radius_m());
  // Each near person's squared distance at the start (sample k * substeps);
  // the gaps (distance less both radii) only where they can matter.
  std::vector<double>& last_d2 = gap_scratch_;
  const int sample0 = from.k * substeps;
  const size_t count = near.size();
  last_d2.resize(count);
  for (size_t n = 0; n < count; ++n) {
    const Vec2& p = predicted_[sample0 * num_people + near[n]];
    last_d2[n] = Sq(x - p.x()) + Sq(y - p.y());
  }
  const double traffic_weight = config_.traffic_weight();
  // The spec's numbers in locals (read once, not after every store).
  const double acc_v = robot().acc_lin_mps2 * h, acc_w = robot().acc_ang_radps2 * h;
  const double reverse_cost = h * (1.0 + config_.reverse_weight());
  const double wall_weight = config_.wall_weight(), wall_clearance = config_.wall_clearance_m();
  const double clearance = config_.person_clearance_m();
  const double clearance_growth = config_.clearance_growth_mps();
  const double margin_growth = config_.margin_growth_mps();
  const double person_weight = config_.person_weight(), escape_weight = config_.escape_weight();
  const double robot_radius = robot().radius_m;
  const Person* const people = people_.data();
  const int* const near_q = near.data();
  double* const gaps = last_d2.data();
  bool terminal = false;
  // The heading's cos and sin, turned on by each substep's half turns (to
  // its middle, where the step is taken, and on to its end).
  double cos_theta = heading.cos, sin_theta = heading.sin;
  double c = 1.0, sn = 0.0, turned_w = 0.0;  // the half turn's cos, sin at turned_w
  for (int s = 1; s <= substeps; ++s) {
    v = Approach(v, v_cmd, acc_v);
    w = Approach(w, w_cmd, acc_w);
    if (w != turned_w) {  // held once reached: the same turn each substep
      const TurnEntry& turn = HalfTurn(w, h);
      c = turn.c;
      sn = turn.s;
      turned_w = w;
    }
    const double cos_mid = cos_theta * c - sin_theta * sn;
    const double sin_mid = sin_theta * c + cos_theta * sn;
    x += v * h * cos_mid;
    y += v * h * sin_mid;
    cos_theta = cos_mid * c - sin_mid * sn;
    sin_theta = sin_mid * c + cos_mid * sn;
    theta = WrapAngle(theta + w * h);
    const double t = (sample0 + s) * h;
    cost += v < 0.0 ? reverse_cost : h;
    if (traffic_weight > 0.0) cost += traffic_weight * h * traffic_.Share(x, y);
    gone += std::abs(v) * h;
    if (gone >= wall_slack) {
      const double wall = costmap.DistanceAt(x, y);
      if (wall < wall_hard && wall < last_wall - 1e-9) return false;
      last_wall = wall;
      const double wall_depth = wall_band - wall;
      if (wall_depth > 0.0) {
        cost += wall_weight * h * Sq(std::min(1.0, wall_depth / wall_clearance));
      }
      wall_slack = -wall_depth / std::sqrt(2.0);
      gone = 0.0;
    }
    const double band = clearance + clearance_growth * t;
    const double growth = std::min(margin_growth * t, clearance);  // at most the clearance
    const Vec2* at = predicted_.data() + (sample0 + s) * num_people;
    for (size_t n = 0; n < count; ++n) {
      const int q = near_q[n];
      const Person& p = people[q];
      const double margin = p.margin + growth;
      const double d2 = Sq(x - at[q].x()) + Sq(y - at[q].y());
      const double radii = p.radius + robot_radius;
      const double prev_d2 = gaps[n];
      gaps[n] = d2;
      // Beyond the band: neither a limit nor a cost.
      if (d2 >= Sq(radii + margin + band)) continue;
      const double gap = std::sqrt(d2) - radii;
      if (!p.doubt && gap < margin && gap < std::sqrt(prev_d2) - radii - 1e-9) {
        if (!escaping) return false;
        cost += escape_weight * h * (1.0 + (margin - gap) / 0.1);
      }
      const double depth = margin + band - gap;
      if (depth > 0.0) cost += p.weight * person_weight * h * Sq(std::min(1.0, depth / band));
    }
    if (Sq(x - target_.x()) + Sq(y - target_.y()) <= target_r2) terminal = true;
  }
  if (terminal) to->terminal = true;
  to->x = x;
  to->y = y;
  to->theta = theta;
  to->v = v;
  to->w = w;
  // Not looked up since: a lower bound, still beyond the band (and so
  // beyond the hard margin, where the next step checks it the same).
  to->wall = last_wall - std::sqrt(2.0) * gone;
  to->g = from.g + cost;
  to->k = from.k + 1;
  to->v_cmd = static_cast<float>(v_cmd);
  to->w_cmd = static_cast<float>(w_cmd);
  return true;
}

const LatticePlanner::TurnEntry& LatticePlanner::FillTurn(TurnEntry& e, double w,
                                                          double h) const {
  CosSin(0.5 * w * h, &e.c, &e.s);
  e.w = w;
  return e;
}

std::vector<std::pair<double, double>> LatticePlanner::Commands(
    const RobotModel& r, const planning::LatticeConfig& config) {
  std::vector<double> speeds = {r.v_max_mps, 0.5 * r.v_max_mps, 0.0};
  if (r.v_min_mps < 0.0) speeds.push_back(r.v_min_mps);
  std::vector<std::pair<double, double>> commands;
  const int n = config.turn_rates();
  for (double v : speeds) {
    for (int d = -n; d <= n; ++d) commands.push_back({v, r.w_max_radps * d / n});
  }
  return commands;
}

LatticePlanner::SearchResult LatticePlanner::Search(const Costmap& costmap,
                                                    const LocalPlanInput& input,
                                                    int steps, bool escaping) {
  const RobotModel& r = robot();
  const int substeps = config_.substeps();
  const double bin = 2.0 * M_PI / config_.heading_bins();
  const int64_t heading_bins = config_.heading_bins();
  auto key = [&](const Node& n) {
    const int64_t i = static_cast<int64_t>(std::floor(n.x / config_.cell_m())) & 0xFFFFF;
    const int64_t j = static_cast<int64_t>(std::floor(n.y / config_.cell_m())) & 0xFFFFF;
    // The bin in [0, bins): |b| <= bins / 2 + 1 < bins (heading_bins >= 4), so
    // a remainder comes down to one wrap of the negative ones.
    const int64_t b = std::lround(WrapAngle(n.theta) / bin);
    const int64_t bb = b < 0 ? b + heading_bins : b;
    return (static_cast<uint64_t>(n.k) << 52) | (static_cast<uint64_t>(bb) << 40) |
           (static_cast<uint64_t>(j) << 20) | static_cast<uint64_t>(i);
  };
  nodes_.clear();
  Node root{input.pose.x, input.pose.y, input.pose.theta, input.velocity.v, input.velocity.w,
            costmap.DistanceAt(input.pose.x, input.pose.y), 0.0, 0.0, 0, -1, 0.0f, 0.0f, false};
  root.f = config_.heuristic_weight() * Heuristic(root.x, root.y);
  nodes_.push_back(root);
  absl::flat_hash_map<uint64_t, double> best_g;
  using Entry = std::tuple<double, int64_t, int>;  // f, order, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  int64_t order = 0;
  open.push({root.f, order++, 0});
  SearchResult result;
  int& best = result.best;
  int& expansions = result.expansions;
  std::vector<int> near;
  const double reach = r.v_max_mps * config_.step_s();
  while (!open.empty()) {
    const auto [f, unused, index] = open.top();
    open.pop();
    const Node node = nodes_[index];
    if (node.terminal) {
      best = index;
      result.complete = true;
      break;
    }
    if (expansions >= config_.max_expansions()) {
      result.budget_spent = true;
      break;
    }
    ++expansions;
    // The people who could come within the band during this step.
    near.clear();
    const int sample0 = node.k * substeps;
    const double t_end = (node.k + 1) * config_.step_s();
    const double band = config_.person_margin_m() +
                        std::min(config_.margin_growth_mps() * t_end,
                                 config_.person_clearance_m()) +
                        config_.person_clearance_m() +
                        config_.clearance_growth_mps() * t_end;
    for (size_t q = 0; q < people_.size(); ++q) {
      const Vec2& at = predicted_[sample0 * people_.size() + q];
      const double limit = people_[q].radius + r.radius_m + band + reach +
                           people_[q].speed * config_.step_s();
      if (Sq(node.x - at.x()) + Sq(node.y - at.y()) <= Sq(limit)) {
        near.push_back(static_cast<int>(q));
      }
    }
    const Heading heading(node.theta);
    for (const auto& [v_cmd, w_cmd] : commands_) {
      Node child{};
      if (!Simulate(costmap, node, heading, v_cmd, w_cmd, near, escaping, &child)) continue;
      child.parent = index;
      if (index == 0 && has_last_command_) {
        child.g += config_.switch_weight() *
                   (std::abs(v_cmd - last_command_.v) / r.v_max_mps +
                    std::abs(w_cmd - last_command_.w) / r.w_max_radps);
      }
      if (child.terminal) {
        child.f = child.g;  // reached the target: the time it took
      } else {
        child.terminal = child.k >= steps;
        child.f = child.g + config_.heuristic_weight() * Heuristic(child.x, child.y);  // + way left
      }
      auto [it, inserted] = best_g.try_emplace(key(child), child.g);
      if (!inserted) {
        if (it->second <= child.g) continue;
        it->second = child.g;
      }
      nodes_.push_back(child);
      open.push({child.f, order++, static_cast<int>(nodes_.size()) - 1});
    }
  }
  // Out of budget, or every way ends short: the most promising state found
  // (held up: the one nearest the target, the way left the least).
  if (best < 0) {
    // fallback_survive_s: only states that far ahead (or the farthest).
    int min_k = 0;
    if (config_.fallback_survive_s() > 0.0) {
      for (size_t i = 1; i < nodes_.size(); ++i) min_k = std::max(min_k, nodes_[i].k);
      min_k = std::min<int>(min_k, std::lround(config_.fallback_survive_s() / config_.step_s()));
    }
    double best_f = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < nodes_.size(); ++i) {
      if (nodes_[i].k < min_k) continue;
      const double f = nudging_ ? nodes_[i].f - nodes_[i].g : nodes_[i].f;
      if (f < best_f) {
        best_f = f;
        best = static_cast<int>(i);
      }
    }
  }
  return result;
}

int LatticePlanner::FollowLastPlan(const Costmap& costmap, double time_s, int steps) {
  const long gone = std::lround(std::max(0.0, time_s - last_plan_s_) / config_.step_s());
  if (last_plan_.empty() || gone >= static_cast<long>(last_plan_.size())) return -1;
  last_plan_.erase(last_plan_.begin(), last_plan_.begin() + gone);
  last_plan_s_ += gone * config_.step_s();
  std::vector<int> everyone(people_.size());
  for (size_t q = 0; q < everyone.size(); ++q) everyone[q] = static_cast<int>(q);
  int at = 0;
  for (int k = 0; k < steps; ++k) {
    const auto& [v_cmd, w_cmd] = last_plan_[std::min<size_t>(k, last_plan_.size() - 1)];
    Node next{};
    if (!Simulate(costmap, nodes_[at], Heading(nodes_[at].theta), v_cmd, w_cmd, everyone,
                  /*escaping=*/false, &next)) {
      return -1;
    }
    next.parent = at;
    next.f = next.g;
    nodes_.push_back(next);
    at = static_cast<int>(nodes_.size()) - 1;
    if (next.terminal) break;
  }
  return at;
}

LocalPlanResult LatticePlanner::DoPlan(const LocalPlanInput& input) {
  const Costmap& costmap = *input.costmap;
  const int steps = static_cast<int>(std::lround(config_.horizon_s() / config_.step_s()));
  const int substeps = config_.substeps();
  const double h = config_.step_s() / substeps;
  const Vec2 robot_at = input.pose.position();

  // The people near enough to matter, where they will be at every sample.
  const std::vector<DynamicObstacle>& all = *input.obstacles;
  prediction_.Remember(all, input.time_s);
  ObserveTraffic(input);
  std::vector<int> kept;
  for (size_t q = 0; q < all.size(); ++q) {
    if ((all[q].position - robot_at).norm() - all[q].radius <= config_.people_range_m()) {
      kept.push_back(static_cast<int>(q));
    }
  }
  // Held up: not nudge_move_m on from where the robot was nudge_after_s ago.
  if (!held_up_ || (robot_at - held_up_->at).norm() >= config_.nudge_move_m() ||
      input.time_s < held_up_->since_s) {
    held_up_ = HeldUp{robot_at, input.time_s};
  }
  nudging_ = config_.nudge_after_s() > 0.0 &&
             input.time_s - held_up_->since_s >= config_.nudge_after_s();
  people_.clear();
  prediction_.SetMap(&costmap);
  std::vector<PeoplePrediction::Track>& tracks = tracks_;
  tracks.clear();
  // foresee_people: the true future, when the world can tell it.
  std::optional<ForeseenPeople> future;
  if (config_.foresee_people() && input.lookahead != nullptr) {
    absl::StatusOr<ForeseenPeople> f =
        input.lookahead->ForeseePeople(config_.horizon_s());
    if (f.ok() && !f->at.empty() && f->at.front().size() == all.size()) {
      future = *std::move(f);
    } else if (!warned_unforeseen_) {
      // A diagnostic run that silently used the prediction would mislead.
      warned_unforeseen_ = true;
      std::fprintf(stderr, "%s: foresee_people: %s; this episode uses the prediction\n",
                   name().c_str(),
                   f.ok() ? "the world foresaw another number of people"
                          : std::string(f.status().message()).c_str());
    }
  }
  // social_prediction: everyone walked on together, for those not foreseen.
  std::vector<std::vector<Vec2>> social;
  const double social_step = config_.step_s() / substeps;
  if (config_.has_social_prediction() && !future) {
    social = SocialRollout(all, &costmap, config_.social_prediction(), social_step,
                           static_cast<int>(std::lround(config_.prediction_s() / social_step)));
  }
  for (int q : kept) {
    bool foreseen = false;
    if (future) {
      PeoplePrediction::Track& track = tracks.emplace_back();
      for (size_t k = 0; k < future->at.size(); ++k) {
        track.push_back({k * future->period_s, future->at[k][q]});
      }
      foreseen = true;
    } else {
      tracks.push_back(prediction_.Predict(all, q, &foreseen));
      if (!foreseen && !social.empty() &&
          PeoplePrediction::Walking(all[q])) {
        PeoplePrediction::Track& track = tracks.back();
        track.assign(1, {0.0, all[q].position});
        for (size_t k = 0; k < social.size(); ++k) {
          track.push_back({(k + 1) * social_step, social[k][q]});
        }
      }
    }
    const double speed = all[q].velocity.norm();
    // Standing for the robot: taken to stand on (not to walk as before).
    const bool nudged = nudging_ && speed < config_.nudge_speed_mps();
    if (nudged) tracks.back() = {{0.0, all[q].position}};
    people_.push_back({all[q].radius, speed,
                       nudged ? config_.nudge_margin_m() : config_.person_margin_m(),
                       nudged ? 0.0 : 1.0});
    // Walking, their turn not foreseen: they may walk back from now on.
    if (config_.unforeseen_turn_weight() > 0.0 && !foreseen &&
        speed >= PeoplePrediction::kWalkingMps) {
      const double hold = config_.prediction_s();
      tracks.push_back({{0.0, all[q].position}, {hold, all[q].position - hold * all[q].velocity}});
      people_.push_back({all[q].radius, speed, config_.person_margin_m(),
                         config_.unforeseen_turn_weight(), /*doubt=*/true});
    }
  }
  const int samples = steps * substeps + 1;
  const size_t count = people_.size();
  predicted_.resize(static_cast<size_t>(samples) * count);
  for (size_t n = 0; n < count; ++n) {
    for (int s = 0; s < samples; ++s) {
      predicted_[s * count + n] = PeoplePrediction::At(tracks[n], s * h);
    }
  }

  standing_.clear();
  for (int q : config_.route_around_standing() ? kept : std::vector<int>()) {
    if (all[q].velocity.norm() < kStandingMps)
      standing_.push_back({all[q].position, all[q].radius});
  }
  target_ = Target(input);
  BuildRoute(costmap, robot_at, target_);

  const RobotModel& r = robot();
  // First with the people's margins as hard limits; when every command
  // breaks one (someone walks into the robot), again with them as costs.
  int best = -1;
  SearchResult search;
  bool followed = false;
  for (bool escaping : {false, true}) {
    search = Search(costmap, input, steps, escaping);
    best = search.best;
    escaping_ = escaping;
    if (best > 0 && search.complete) break;
    if (!escaping && config_.follow_last_plan()) {
      const int again = FollowLastPlan(costmap, input.time_s, steps);
      if (again > 0) {
        best = again;
        followed = true;
        break;
      }
    }
    if (best > 0 && (escaping || search.budget_spent || !config_.escape_dead_ends())) break;
  }
  LocalPlanResult result;
  result.iterations = search.expansions;
  if (best <= 0) {  // every command breaks a limit: stop
    has_last_command_ = false;
    result.termination = PlanTermination::kInfeasible;
    result.trajectory = {input.pose};
    return result;
  }
  std::vector<int> chain;
  for (int i = best; i > 0; i = nodes_[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  result.trajectory.push_back(input.pose);
  for (int i : chain) result.trajectory.push_back({nodes_[i].x, nodes_[i].y, nodes_[i].theta});
  if (!followed) {
    last_plan_.clear();
    last_plan_s_ = input.time_s;
    if (!escaping_ && search.complete) {
      for (int i : chain) last_plan_.push_back({nodes_[i].v_cmd, nodes_[i].w_cmd});
    }
  }
  const Node& first = nodes_[chain.front()];
  has_last_command_ = true;
  last_command_ = {first.v_cmd, first.w_cmd};
  // The first substep of the first command, as the search simulated it.
  result.command = ClampToLimits(last_command_, input.velocity, r, h);
  result.termination = escaping_                           ? PlanTermination::kEvasive
                       : search.budget_spent || !search.complete ? PlanTermination::kApproximate
                                                                 : PlanTermination::kOk;
  return result;
}

AIO_REGISTER_LOCAL_PLANNER(kLattice, "lattice", &LatticePlanner::Create);

}  // namespace aio
