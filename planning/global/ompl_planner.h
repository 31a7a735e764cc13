#pragma once
// OMPL 1.5 sampling-based global planners in R^2: RRTConnect, RRT*, PRM.
//
// State space: ompl::base::RealVectorStateSpace(2) bounded by the map; a
// state is valid iff !Costmap::LethalAt(x, y); edges are checked every
// validity_resolution_m, so an edge may clip the corner of a lethal cell
// by less than that (the lethal band already keeps min_distance_m from
// obstacles). The found path is simplified (shortcuts, vertex reduction)
// when `simplify` is set, then densified so that consecutive poses are at
// most one costmap cell apart.
//
// Status mapping: exact solution -> kOk; no exact solution within
// time_limit_s -> kTimeout; goal proven unreachable by the grid precheck
// (reachability_precheck) -> kNoPath without sampling; any OMPL exception or
// unexpected planner status -> kNoPath with the reason in `detail`.
//
// Determinism: every Plan() call reseeds OMPL's random streams that decide
// the result (the state sampler, the planner's own RNG, the simplifier's)
// from the config's seed, so a call is a function of its inputs, without
// ompl::RNG::setSeed and independent of other planners in the process.
// Limits: (1) RRT* and PRM stop at the wall-clock time limit, so their
// result depends on machine speed and load, as does any RRTConnect run that
// times out; (2) PRM grows its roadmap in a second thread, so its samples
// interleave nondeterministically. RRTConnect runs that succeed within the
// limit are reproducible. OMPL's console logging is lowered to warnings
// process-wide on first use.

#include <cstdint>
#include <memory>

#include "absl/status/statusor.h"
#include "planning/global/global_planner.h"
#include "planning/global/global_planner_config.pb.h"

namespace aio {

class OmplPlanner : public GlobalPlanner {
 public:
  // InvalidArgument for an unspecified algorithm, a non-positive time
  // limit, validity resolution or goal tolerance, or a negative range.
  static absl::StatusOr<std::unique_ptr<GlobalPlanner>> Create(
      const planning::OmplConfig& config, uint64_t seed);

 private:
  OmplPlanner(const planning::OmplConfig& config, uint64_t seed);

  GlobalPlanResult DoPlan(const Costmap& costmap, const Vec2& start,
                          const Vec2& goal) override;
  // Runs OMPL between two non-lethal points; fills path/status/detail.
  void Solve(const Costmap& costmap, const Vec2& from, const Vec2& to,
             GlobalPlanResult* result);

  planning::OmplConfig config_;
  uint32_t seed_;
};

}  // namespace aio
