#pragma once
// Benchmark-local reader for the arena evaluation data, so that the planner
// benchmark does not depend on sim/ (planning may not): a ROS map_server
// map (YAML via yaml-cpp, PNG via libpng) and the robot start/goal of an
// arena-tools scenario JSON.
//
// Map semantics match sim/ros_map_loader.h: p = (255 - mean(R, G, B)) / 255
// (pixel / 255 with negate: 1); a cell is free only when p < free_thresh,
// everything else (obstacle and unknown band) is occupied; the image's top
// row is the largest y. Only PNG images and origin yaw 0 are supported.
// Errors name the file and the field.

#include <string>

#include "absl/status/statusor.h"
#include "core/geometry.h"
#include "core/occupancy_grid.h"

namespace aio {

absl::StatusOr<OccupancyGrid> ReadArenaMap(const std::string& yaml_path);

struct ArenaStartGoal {
  Pose2 start;
  Pose2 goal;
  std::vector<Vec2> pedestrians;  // the agents' start positions
};

absl::StatusOr<ArenaStartGoal> ReadArenaStartGoal(const std::string& json_path);

}  // namespace aio
