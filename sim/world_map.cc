#include "sim/world_map.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/file_io.h"
#include "core/status_macros.h"
#include "sim/map_generator.h"
#include "formats/ros_map.h"
#include "sim/start_goal_sampler.h"

namespace aio {
namespace {

std::string RosMapName(const std::string& yaml_path) {
  const size_t slash = yaml_path.find_last_of('/');
  const std::string base =
      slash == std::string::npos ? yaml_path : yaml_path.substr(slash + 1);
  if (base == "map.yaml" && slash != std::string::npos) {
    const std::string dir = DirName(yaml_path);
    const size_t s2 = dir.find_last_of('/');
    return s2 == std::string::npos ? dir : dir.substr(s2 + 1);
  }
  const size_t dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

absl::StatusOr<WorldMap> BuildFromSource(const proto::WorldSpec& spec,
                                         uint64_t seed) {
  WorldMap map;
  const double d = spec.difficulty();
  switch (spec.source_case()) {
    case proto::WorldSpec::kIndoor: {
      map.name = absl::StrFormat("indoor_d%g", d);
      ASSIGN_OR_RETURN(map.grid, GenerateIndoorMap(spec.indoor(), d, seed));
      return map;
    }
    case proto::WorldSpec::kOutdoor: {
      map.name = absl::StrFormat("outdoor_d%g", d);
      ASSIGN_OR_RETURN(map.grid, GenerateOutdoorMap(spec.outdoor(), d, seed));
      return map;
    }
    case proto::WorldSpec::kRosMap: {
      const std::string path = ResolveInputPath(spec.ros_map().yaml_path());
      map.name = RosMapName(path);
      ASSIGN_OR_RETURN(map.grid, LoadRosMap(path));
      return map;
    }
    case proto::WorldSpec::kArenaScenario: {
      ASSIGN_OR_RETURN(ArenaScenario s,
                       LoadArenaScenario(spec.arena_scenario().json_path(),
                                         spec.arena_scenario().maps_dir()));
      map.name = s.map_name;
      s.pedestrian_radius_m = spec.arena_scenario().pedestrian_radius_m();
      s.sample_start_goal = spec.arena_scenario().sample_start_goal();
      if (spec.arena_scenario().has_force_factor_robot()) {
        for (ArenaAgent& a : s.agents) {
          a.force_factor_robot = spec.arena_scenario().force_factor_robot();
        }
      }
      ASSIGN_OR_RETURN(map.grid, LoadRosMap(s.map_yaml_path));
      map.scenario = std::move(s);
      return map;
    }
    case proto::WorldSpec::SOURCE_NOT_SET:
      break;
  }
  return absl::InvalidArgumentError(
      "world needs one of indoor, outdoor, ros_map, arena_scenario");
}

}  // namespace

absl::StatusOr<WorldMap> BuildWorldMap(const proto::WorldSpec& spec,
                                       const proto::ExperimentSpec& experiment,
                                       uint64_t seed) {
  auto map = BuildFromSource(spec, seed);
  if (map.ok()) {
    const double r = experiment.robot().radius_m();
    map->free_space = std::make_shared<const FreeSpace>(map->grid, r);
    if (map->free_space->CellsWithClearance(r).empty()) {
      map = absl::FailedPreconditionError(absl::StrCat(
          "map has no cell where the robot (robot.radius_m = ", r, ") fits"));
    }
  }
  if (!map.ok()) {
    const std::string label = spec.has_name() ? spec.name() : "world";
    return absl::Status(map.status().code(),
                        absl::StrCat(label, ": ", map.status().message()));
  }
  if (spec.has_name() && !spec.name().empty()) map->name = spec.name();
  return map;
}

}  // namespace aio
