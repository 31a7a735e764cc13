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
// Per-step CSV text of one episode, for plots.
struct EpisodeRecording {
  // One line per control step (TrajectoryCsvHeader() columns): the robot's
  // pose and velocity, the command, the active planner and its termination,
  // the solve time, the collision count so far and the nearest scan range.
  std::string trajectory_csv;
  // One line per control step and dynamic obstacle / pedestrian
  // (AgentsCsvHeader() columns), at the same times as trajectory_csv.
  std::string agents_csv;
};

// When `recording` is non-null it receives the episode's per-step CSVs.
EpisodeRow RunEpisode(const EpisodeContext& context,
                      const proto::LocalPlannerConfig& planner_config,
                      int episode, uint64_t seed,
                      EpisodeRecording* recording = nullptr);

// "time_s,x_m,y_m,yaw_rad,v_mps,w_radps,cmd_v_mps,cmd_w_radps,planner,
//  termination,solve_ms,collisions,min_range_m,navigation\n" (navigation:
//  what the navigation stack led the local planner to, "" = the global
//  path, give_way, door_wait, door_clear)
const std::string& TrajectoryCsvHeader();

// "time_s,agent,x_m,y_m,vx_mps,vy_mps,radius_m\n" (world frame)
const std::string& AgentsCsvHeader();

// Nominal agent count of a world: the NN of a scenario named *_obsNN (the
// original tables' column; eval_outdoor_obs10 has 9 agents), else the
// scenario's agent count, else spec.obstacles.count.
int NominalAgents(const WorldMap& map, const proto::ExperimentSpec& spec);

}  // namespace aio
