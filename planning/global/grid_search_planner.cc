#include "planning/global/grid_search_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "absl/strings/str_cat.h"
#include "planning/global/grid_reachability.h"

namespace aio {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

// Metric cost of an escape chain: every cell entered is lethal (cost 1)
// except the last.
double ChainCost(const Costmap& costmap, const std::vector<int>& chain,
                 double cost_weight) {
  const OccupancyGrid& g = costmap.grid();
  double cost = 0.0;
  for (size_t i = 1; i < chain.size(); ++i) {
    const int ax = chain[i - 1] % g.width, ay = chain[i - 1] / g.width;
    const int bx = chain[i] % g.width, by = chain[i] / g.width;
    const double step = std::hypot(bx - ax, by - ay) * g.resolution_m;
    cost += step * (1.0 + cost_weight * costmap.CellCost(bx, by));
  }
  return cost;
}

}  // namespace

absl::StatusOr<std::unique_ptr<GlobalPlanner>> GridSearchPlanner::Create(
    const planning::GridSearchConfig& config, Heuristic heuristic) {
  if (!(config.cost_weight() >= 0.0) || !std::isfinite(config.cost_weight())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "global_planner.", heuristic == Heuristic::kNone ? "dijkstra" : "astar",
        ".cost_weight = ", config.cost_weight(), ": must be >= 0"));
  }
  return std::unique_ptr<GlobalPlanner>(
      new GridSearchPlanner(config, heuristic));
}

GridSearchPlanner::GridSearchPlanner(const planning::GridSearchConfig& config,
                                     Heuristic heuristic)
    : GlobalPlanner(heuristic == Heuristic::kNone ? "dijkstra" : "astar"),
      cost_weight_(config.cost_weight()),
      diagonal_(config.allow_diagonal()),
      heuristic_(heuristic) {}

GlobalPlanResult GridSearchPlanner::DoPlan(const Costmap& costmap,
                                           const Vec2& start,
                                           const Vec2& goal) {
  const OccupancyGrid& g = costmap.grid();
  GlobalPlanResult result;
  int sx, sy, gx, gy;
  g.WorldToCell(start.x(), start.y(), &sx, &sy);
  g.WorldToCell(goal.x(), goal.y(), &gx, &gy);
  const std::vector<int> head = EscapeLethalBand(costmap, g.Index(sx, sy));
  if (head.empty()) {
    result.detail = "start is enclosed by the lethal band";
    return result;
  }
  std::vector<int> tail = EscapeLethalBand(costmap, g.Index(gx, gy));
  if (tail.empty()) {
    result.detail = "goal is enclosed by the lethal band";
    return result;
  }
  std::reverse(tail.begin(), tail.end());
  std::vector<int> middle;
  double cost = 0.0;
  if (!Search(costmap, head.back(), tail.front(), &middle, &cost)) {
    result.detail = "goal unreachable through non-lethal cells";
    return result;
  }
  result.status = GlobalPlanStatus::kOk;
  result.cost = cost + ChainCost(costmap, head, cost_weight_) +
                ChainCost(costmap, tail, cost_weight_);
  // Cells: head, middle (shares its ends with head and tail), tail.
  std::vector<int> cells = head;
  cells.insert(cells.end(), middle.begin() + 1, middle.end());
  cells.insert(cells.end(), tail.begin() + 1, tail.end());
  result.path.push_back(Pose2{start.x(), start.y(), 0.0});
  for (size_t i = 1; i + 1 < cells.size(); ++i) {
    const Vec2 c = g.CellCenter(cells[i] % g.width, cells[i] / g.width);
    result.path.push_back(Pose2{c.x(), c.y(), 0.0});
  }
  result.path.push_back(Pose2{goal.x(), goal.y(), 0.0});
  return result;
}

double GridSearchPlanner::HeuristicCost(const OccupancyGrid& g, int from,
                                        int to) const {
  if (heuristic_ == Heuristic::kNone) return 0.0;
  const int dx = std::abs(from % g.width - to % g.width);
  const int dy = std::abs(from / g.width - to / g.width);
  if (!diagonal_) return (dx + dy) * g.resolution_m;
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  return ((hi - lo) + M_SQRT2 * lo) * g.resolution_m;
}

void GridSearchPlanner::PrepareBuffers(size_t cells) {
  if (stamp_.size() != cells || current_stamp_ == UINT32_MAX) {
    stamp_.assign(cells, 0);
    g_cost_.resize(cells);
    parent_.resize(cells);
    closed_.resize(cells);
    current_stamp_ = 0;
  }
  ++current_stamp_;
  heap_.clear();
}

bool GridSearchPlanner::Search(const Costmap& costmap, int from, int to,
                               std::vector<int>* chain, double* cost) {
  const OccupancyGrid& g = costmap.grid();
  PrepareBuffers(g.occupied.size());
  const int neighbours = diagonal_ ? 8 : 4;
  const double res = g.resolution_m;
  auto touch = [&](int c) {
    if (stamp_[c] != current_stamp_) {
      stamp_[c] = current_stamp_;
      g_cost_[c] = std::numeric_limits<double>::infinity();
      closed_[c] = 0;
    }
  };
  const auto cmp = std::greater<std::pair<double, int>>();
  touch(from);
  g_cost_[from] = 0.0;
  parent_[from] = -1;
  heap_.push_back({HeuristicCost(g, from, to), from});
  last_expansions_ = 0;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const int c = heap_.back().second;
    heap_.pop_back();
    if (closed_[c]) continue;
    closed_[c] = 1;
    ++last_expansions_;
    if (c == to) break;
    const int cx = c % g.width, cy = c / g.width;
    for (int i = 0; i < neighbours; ++i) {
      const int nx = cx + kDx[i], ny = cy + kDy[i];
      if (!g.InBounds(nx, ny) || costmap.LethalCell(nx, ny)) continue;
      if (i >= 4 &&
          (costmap.LethalCell(nx, cy) || costmap.LethalCell(cx, ny))) {
        continue;  // no corner cutting
      }
      const int nc = g.Index(nx, ny);
      touch(nc);
      if (closed_[nc]) continue;
      const double step = (i < 4 ? res : res * M_SQRT2) *
                          (1.0 + cost_weight_ * costmap.CellCost(nx, ny));
      const double ng = g_cost_[c] + step;
      if (ng < g_cost_[nc]) {
        g_cost_[nc] = ng;
        parent_[nc] = c;
        heap_.push_back({ng + HeuristicCost(g, nc, to), nc});
        std::push_heap(heap_.begin(), heap_.end(), cmp);
      }
    }
  }
  if (stamp_[to] != current_stamp_ || !closed_[to]) return false;
  *cost = g_cost_[to];
  chain->clear();
  for (int k = to; k != -1; k = parent_[k]) chain->push_back(k);
  std::reverse(chain->begin(), chain->end());
  return true;
}

}  // namespace aio
