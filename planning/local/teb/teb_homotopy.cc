// Homotopy-class exploration of TebPlanner (see teb_planner.h).
#include <algorithm>
#include <cmath>

#include "planning/local/teb/teb_planner.h"

namespace aio {

std::vector<std::vector<Vec2>> TebPlanner::AlternativePolylines(
    const LocalPlanInput& input, const BandGoal& goal) const {
  (void)input;
  (void)goal;
  return {};
}

TebSolveStats TebPlanner::OptimizeCandidates(const LocalPlanInput& input,
                                             const BandGoal& goal,
                                             const TebProblem& problem,
                                             int* iterations) {
  TebSolveStats stats = optimizer_.Optimize(problem, &band_);
  *iterations += stats.iterations;
  if (!config_.enable_homotopy_class_planning()) return stats;
  (void)input;
  (void)goal;
  return stats;
}

}  // namespace aio
