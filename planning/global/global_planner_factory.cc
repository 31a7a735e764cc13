// GlobalPlanner::Create, kept apart from the interface so that the planners
// can depend on the interface and the factory on the planners.
#include "absl/strings/str_cat.h"
#include "planning/global/global_planner.h"
#include "planning/global/grid_search_planner.h"
#include "planning/global/ompl_planner.h"

namespace aio {

absl::StatusOr<std::unique_ptr<GlobalPlanner>> GlobalPlanner::Create(
    const planning::GlobalPlannerConfig& config) {
  switch (config.kind_case()) {
    case planning::GlobalPlannerConfig::kAstar:
      return GridSearchPlanner::Create(config.astar(),
                                       GridSearchPlanner::Heuristic::kOctile);
    case planning::GlobalPlannerConfig::kDijkstra:
      return GridSearchPlanner::Create(config.dijkstra(),
                                       GridSearchPlanner::Heuristic::kNone);
    case planning::GlobalPlannerConfig::kOmpl:
      return OmplPlanner::Create(config.ompl(), config.seed());
    case planning::GlobalPlannerConfig::KIND_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError(
      "global_planner: no planner kind set (one of: astar, dijkstra, ompl)");
}

}  // namespace aio
