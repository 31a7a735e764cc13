#pragma once
// Exact Euclidean feature transform of an occupancy grid (Felzenszwalb and
// Huttenlocher's separable lower-envelope algorithm, two 1-D passes): for
// every cell the flat index of the nearest occupied cell (cell centres,
// Euclidean), or -1 everywhere when no cell is occupied. O(width * height).
// Shared by the simulator's distance field and perception's costmap.

#include <cstdint>
#include <vector>

#include "core/occupancy_grid.h"

namespace aio {

std::vector<int32_t> NearestOccupiedCells(const OccupancyGrid& grid);

}  // namespace aio
