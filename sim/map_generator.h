#pragma once
// Random static maps for training and evaluation, deterministic per seed
// (std::mt19937_64 seeded with `seed`).
//
// Indoor: a perfect corridor maze (iterative recursive backtracker on a
// coarse grid of rooms) centred in width_m x height_m. The corridor width is
// corridor_width_easy_m at difficulty 0 and corridor_width_hard_m at 1
// (linear in between); walls are wall_thickness_m thick; everything outside
// the maze is wall.
// Outdoor: an open field (optionally with border walls) with static
// obstacles, rectangles and discs, whose count (obstacles_easy ->
// obstacles_hard) and size (obstacle_size_easy_m -> obstacle_size_hard_m)
// grow with difficulty.
// Errors: InvalidArgument naming the field when the sizes leave no room.

#include <cstdint>

#include "absl/status/statusor.h"
#include "core/occupancy_grid.h"
#include "proto/experiment_spec.pb.h"

namespace aio {

absl::StatusOr<OccupancyGrid> GenerateIndoorMap(
    const proto::IndoorMapSpec& spec, double difficulty, uint64_t seed);

absl::StatusOr<OccupancyGrid> GenerateOutdoorMap(
    const proto::OutdoorMapSpec& spec, double difficulty, uint64_t seed);

}  // namespace aio
