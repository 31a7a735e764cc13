#pragma once
// Paired comparison of planners that faced the same trials: per cell (map,
// agents), every planner against a baseline, over the episodes both ran
// (same world and episode index = same seed = same start, goal and
// pedestrians). Success by the exact McNemar test on the discordant pairs;
// collisions per episode, and travel time and path length over the pairs
// both completed successfully, by a paired bootstrap of the differences
// (planner minus baseline, 95%). Clean success (the goal reached with no
// collision on the way) by its own exact McNemar test. A cell is
// significant when a McNemar p < 0.05 or the collision interval excludes 0.

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/results_table.h"
#include "experiments/statistics.h"

namespace aio {

struct PairedComparison {
  std::string planner, baseline, map;
  int agents = 0;
  int pairs = 0;
  double success = 0.0, baseline_success = 0.0;
  int only_planner = 0, only_baseline = 0;  // discordant successes
  double mcnemar_p = 1.0;
  double clean = 0.0, baseline_clean = 0.0;    // clean success rates
  int only_planner_clean = 0, only_baseline_clean = 0;
  double clean_mcnemar_p = 1.0;
  MeanInterval collisions;   // per episode, planner minus baseline
  int both_succeeded = 0;
  MeanInterval travel_time_s, path_length_m;  // over both-succeeded pairs
  bool significant = false;
};

// Every planner of `rows` other than `baseline`, per cell, in first-seen
// order. Cells where the baseline has no episodes are left out.
std::vector<PairedComparison> CompareToBaseline(
    const std::vector<EpisodeRow>& rows, const std::string& baseline,
    uint64_t seed = 1);

std::string ComparisonToCsv(const std::vector<PairedComparison>& rows);
// Fixed-width table; each row marked s (success differs), k (clean success
// differs), c (collisions differ), t (travel time differs).
std::string FormatComparisonTable(const std::vector<PairedComparison>& rows);

}  // namespace aio
