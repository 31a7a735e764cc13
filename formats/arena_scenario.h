#pragma once
// Loads an arena-tools scenario JSON (the AIO evaluation scenarios):
// `robot_position` [x, y], `robot_goal` [x, y] and `pedsim_agents`, each with
// `pos` [x, y], `vmax`, `waypoints` [[x, y], ...], `waypoint_mode`
// (0: cycle through the waypoints, 1: pick the next one at random) and the
// social-force factors `force_factor_desired|obstacle|social|robot`.
// Other pedsim fields are ignored; a non-empty `static_obstacles` is rejected
// (no scenario uses it and its format is undocumented).
//
// The map is resolved by the scenario's file name, not by its `map_path`
// (an absolute path on the original authors' machine): the stem without a
// trailing `_obsNN` names a folder of maps_dir holding map.yaml,
// eval_indoor_obs05.json -> <maps_dir>/eval_indoor/map.yaml. An empty
// maps_dir means <json dir>/../maps.
//
// Errors: NotFound for a missing file, InvalidArgument naming the file and
// the JSON field path (e.g. "pedsim_agents[2].waypoints[0]").

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry.h"

namespace aio {

struct ArenaAgent {
  Vec2 position = Vec2::Zero();  // m, map frame
  double vmax_mps = 1.0;
  std::vector<Vec2> waypoints;
  int waypoint_mode = 0;
  double force_factor_desired = 1.0;
  double force_factor_obstacle = 1.0;
  double force_factor_social = 5.0;
  double force_factor_robot = 0.0;
};

struct ArenaScenario {
  std::string name;           // file stem, e.g. "eval_indoor_obs05"
  std::string map_name;       // e.g. "eval_indoor"
  std::string map_yaml_path;  // resolved <maps_dir>/<map_name>/map.yaml
  Vec2 robot_position = Vec2::Zero();
  Vec2 robot_goal = Vec2::Zero();
  std::vector<ArenaAgent> agents;
  // Not in the file: from ArenaScenarioSpec, set by BuildWorldMap.
  double pedestrian_radius_m = 0.3;
  // ArenaScenarioSpec.sample_start_goal: ignore robot_position/robot_goal and
  // draw them per episode (see episode_layout.h).
  bool sample_start_goal = false;
};

absl::StatusOr<ArenaScenario> LoadArenaScenario(const std::string& json_path,
                                                const std::string& maps_dir);

}  // namespace aio
