#pragma once
// The one entry point that turns a WorldSpec into a static map (and, for an
// arena scenario, the scenario itself). Paths are resolved with
// ResolveInputPath. Generated maps are deterministic in `seed`.
//
// name: WorldSpec.name when set; else "indoor_d<difficulty>" /
// "outdoor_d<difficulty>" for generated maps, the YAML's folder name (or its
// stem when not called map.yaml) for ROS maps, and the scenario's map name
// ("eval_indoor") for arena scenarios.
// Errors: those of the loaders and generators, prefixed with the world name.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "core/occupancy_grid.h"
#include "proto/experiment_spec.pb.h"
#include "formats/arena_scenario.h"
#include "sim/start_goal_sampler.h"

namespace aio {

struct WorldMap {
  std::string name;
  OccupancyGrid grid;
  std::optional<ArenaScenario> scenario;
  // Free space of `grid` for the experiment's robot radius, computed once
  // here so that per-episode sampling is cheap. Optional: SampleEpisodeLayout
  // recomputes it when absent or built for another radius.
  std::shared_ptr<const FreeSpace> free_space;
};

absl::StatusOr<WorldMap> BuildWorldMap(const proto::WorldSpec& spec,
                                       const proto::ExperimentSpec& experiment,
                                       uint64_t seed);

}  // namespace aio
