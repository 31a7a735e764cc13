#pragma once
// One evaluation episode: world (sim/) + navigation stack (perception,
// global plan, subgoal) + one local planner, stepped at the control period
// until the goal is reached, the time limit passes, or (if the spec says
// so) the robot collides.

#include <cstdint>
#include <string>

#include "experiments/results_table.h"
#include "perception/costmap.h"
#include "proto/experiment_spec.pb.h"
#include "sim/world_map.h"

namespace aio {

struct EpisodeContext {
  const proto::ExperimentSpec* spec = nullptr;
  const WorldMap* map = nullptr;
  const Costmap* costmap = nullptr;
  int world_index = 0;
  int agents = 0;  // nominal agent count reported in results
};

// Never fails: problems become a row with outcome "error" and a note.
EpisodeRow RunEpisode(const EpisodeContext& context,
                      const proto::LocalPlannerConfig& planner_config,
                      int episode, uint64_t seed);

// Nominal agent count of a world: the NN of a scenario named *_obsNN (the
// original tables' column; eval_outdoor_obs10 has 9 agents), else the
// scenario's agent count, else spec.obstacles.count.
int NominalAgents(const WorldMap& map, const proto::ExperimentSpec& spec);

}  // namespace aio
