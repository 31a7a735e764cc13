#pragma once
// Grid A* and Dijkstra on the inflated costmap (the paper's global planner).
//
// Search graph: cells of the costmap, 8-connected (4 when allow_diagonal is
// false). Entering cell b from a neighbour costs
//   step_m * (1 + cost_weight * Costmap::CellCost(b)),
// step_m = resolution or resolution * sqrt(2). Lethal cells are forbidden
// and a diagonal step may not cut the corner of a lethal cell. A* uses the
// octile (Manhattan when 4-connected) distance, which never overestimates,
// so both variants return optimal paths of equal cost (ties may be broken
// differently). Start and goal in the lethal band escape it first (see
// global_planner.h). Search buffers are reused between calls.

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "planning/global/global_planner.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

class GridSearchPlanner : public GlobalPlanner {
 public:
  enum class Heuristic { kNone, kOctile };  // kNone = Dijkstra

  // InvalidArgument when cost_weight is negative or not finite.
  static absl::StatusOr<std::unique_ptr<GlobalPlanner>> Create(
      const planning::GridSearchConfig& config, Heuristic heuristic);

  // Cells the last search expanded (for tests and benchmarks).
  int last_expansions() const { return last_expansions_; }

 private:
  GridSearchPlanner(const planning::GridSearchConfig& config,
                    Heuristic heuristic);

  GlobalPlanResult DoPlan(const Costmap& costmap, const Vec2& start,
                          const Vec2& goal) override;
  // Cost-optimal cell chain from `from` to `to` (both non-lethal) in
  // `chain`; false when `to` cannot be reached.
  bool Search(const Costmap& costmap, int from, int to, std::vector<int>* chain,
              double* cost);
  double HeuristicCost(const OccupancyGrid& g, int from, int to) const;
  void PrepareBuffers(size_t cells);

  double cost_weight_;
  bool diagonal_;
  Heuristic heuristic_;
  int last_expansions_ = 0;
  // Per-cell search state, valid where stamp_ == current_stamp_.
  std::vector<uint32_t> stamp_;
  std::vector<double> g_cost_;
  std::vector<int> parent_;
  std::vector<uint8_t> closed_;
  uint32_t current_stamp_ = 0;
  std::vector<std::pair<double, int>> heap_;
};

}  // namespace aio
