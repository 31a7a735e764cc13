// Homotopy-class exploration of TebPlanner (see teb_planner.h and the
// homotopy fields of TebConfig): candidate bands on either side of an
// obstacle, the cheapest collision-free one wins.
#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/local/teb/teb_planner.h"

namespace aio {
namespace {

constexpr double kSearchStepM = 0.1;

}  // namespace

double TebPlanner::ReversingFraction(const TimedElasticBand& band) {
  double total = 0.0, reversing = 0.0;
  for (int i = 1; i < band.size(); ++i) {
    const auto& a = band.pose(i - 1);
    const auto& b = band.pose(i);
    const Vec2 d(b[0] - a[0], b[1] - a[1]);
    const double len = d.norm();
    total += len;
    if (d.x() * std::cos(a[2]) + d.y() * std::sin(a[2]) < 0.0) reversing += len;
  }
  return total > 1e-9 ? reversing / total : 0.0;
}

double TebPlanner::StaticClearance(const Vec2& p) const {
  double d;
  obstacles_.Nearest(p, robot().radius_m + 2.0, &d);
  return d - robot().radius_m;
}

bool TebPlanner::FindContact(const TimedElasticBand& band, double threshold,
                             bool dynamic, Vec2* where, Vec2* dir,
                             double* when) const {
  const double step = 0.5 * robot().radius_m;
  double best = threshold;
  bool found = false;
  double t = 0.0;
  for (int i = 1; i < band.size(); t += band.dt(i - 1), ++i) {
    const Vec2 a(band.pose(i - 1)[0], band.pose(i - 1)[1]);
    const Vec2 b(band.pose(i)[0], band.pose(i)[1]);
    const double len = (b - a).norm();
    const int samples = 1 + static_cast<int>(len / step);
    for (int k = 1; k <= samples; ++k) {
      const double f = static_cast<double>(k) / samples;
      const Vec2 p = a + f * (b - a);
      const double time = t + f * band.dt(i - 1);
      const double c = dynamic ? Clearance(p, time) : StaticClearance(p);
      if (c >= best) continue;
      best = c;
      found = true;
      *where = p;
      *when = time;
      *dir = len > 1e-6
                 ? Vec2((b - a) / len)
                 : Vec2(std::cos(band.pose(i)[2]), std::sin(band.pose(i)[2]));
    }
    // Blockages: the first one along the band is the one to get around.
    if (found && threshold <= 0.0) return true;
  }
  return found;
}

double TebPlanner::Clearance(const Vec2& p, double t) const {
  return obstacles_.Clearance(p, t, robot().radius_m,
                              config_.dynamic_obstacle_prediction_horizon_s());
}

std::vector<std::vector<Vec2>> TebPlanner::AlternativePolylines(
    const LocalPlanInput& input, const BandGoal& goal, const Vec2& where,
    const Vec2& dir, double when) const {
  std::vector<std::vector<Vec2>> out;
  out.push_back(goal.polyline);  // afresh along the global path
  const Vec2 normal(-dir.y(), dir.x());
  const double wanted =
      config_.min_obstacle_dist_m() + config_.penalty_epsilon();
  const OccupancyGrid& grid = input.costmap->grid();
  for (double side : {1.0, -1.0}) {
    for (double s = kSearchStepM;
         s <= config_.homotopy_obstacle_search_dist_m(); s += kSearchStepM) {
      const Vec2 q = where + side * s * normal;
      if (grid.OccupiedAt(q.x(), q.y())) break;  // the side is walled off
      if (Clearance(q, when) < wanted) continue;
      out.push_back({q, goal.polyline.back()});
      break;
    }
  }
  return out;
}

TebSolveStats TebPlanner::OptimizeCandidates(const LocalPlanInput& input,
                                             const BandGoal& goal,
                                             const TebProblem& problem,
                                             int* iterations) {
  TebSolveStats stats = optimizer_.Optimize(problem, &band_);
  *iterations += stats.iterations;
  const bool always = config_.enable_homotopy_class_planning();
  const bool reversing =
      stats.usable &&
      ReversingFraction(band_) > config_.reversing_band_fraction();
  if (!always && !reversing && !config_.explore_detours_when_blocked()) {
    return stats;
  }
  Vec2 where, dir;
  double when = 0.0;
  const bool blocked =
      stats.usable && FindContact(band_, 0.0, false, &where, &dir, &when);
  if (!blocked && !always && !reversing && stats.usable) return stats;
  bool detours = true;
  if (!blocked && stats.usable &&
      !FindContact(band_, config_.inflation_dist_m(), true, &where, &dir,
                   &when)) {
    if (!reversing) return stats;  // nothing near the band to go around
    detours = false;  // only the fresh band along the path
  }
  if (!stats.usable) {  // seed the detours where the path starts
    where = input.pose.position();
    dir = Vec2(std::cos(input.pose.theta), std::sin(input.pose.theta));
  }
  Candidate best;
  best.band = band_;
  best.stats = stats;
  best.blocked = blocked || !stats.usable;
  best.cost = stats.usable ? optimizer_.Cost(problem, band_)
                           : std::numeric_limits<double>::infinity();
  const double current_cost = best.cost;
  std::vector<std::vector<Vec2>> polylines =
      detours ? AlternativePolylines(input, goal, where, dir, when)
              : std::vector<std::vector<Vec2>>{goal.polyline};
  const size_t budget = static_cast<size_t>(config_.max_number_classes() - 1);
  if (polylines.size() > budget) polylines.resize(budget);
  for (const std::vector<Vec2>& polyline : polylines) {
    Candidate c;
    InitBand(input.pose, polyline, goal.pose.theta, &c.band);
    c.stats = optimizer_.Optimize(problem, &c.band);
    *iterations += c.stats.iterations;
    if (!c.stats.usable) continue;
    Vec2 unused_where, unused_dir;
    double unused_when;
    c.blocked = FindContact(c.band, 0.0, false, &unused_where, &unused_dir,
                            &unused_when);
    c.cost = optimizer_.Cost(problem, c.band);
    // Unblocked beats blocked; then cost, with hysteresis against the
    // current band so that the choice does not flicker between calls.
    const double bar = best.blocked || best.cost != current_cost
                           ? best.cost
                           : config_.selection_cost_hysteresis() * best.cost;
    if ((best.blocked && !c.blocked) ||
        (best.blocked == c.blocked && c.cost < bar)) {
      best = std::move(c);
    }
  }
  band_ = std::move(best.band);
  return best.stats;
}

}  // namespace aio
