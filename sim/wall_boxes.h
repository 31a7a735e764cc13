#pragma once
// Covers the occupied cells of a grid with few axis-aligned rectangles:
// greedy row runs, each grown upwards while the rows above hold exactly the
// same free-to-take run. Every occupied cell is in exactly one box and no
// box contains a free cell. Each box becomes one MuJoCo wall geom.

#include <vector>

#include "core/occupancy_grid.h"

namespace aio {

struct WallBox {
  double center_x_m = 0.0;
  double center_y_m = 0.0;
  double half_x_m = 0.0;
  double half_y_m = 0.0;
};

std::vector<WallBox> MergeOccupiedCells(const OccupancyGrid& grid);

// Distance from (x, y) to the box (0 inside).
double DistanceToBox(const WallBox& box, double x, double y);

// An upper bound on how many boxes lie within `reach_m` of any point of the
// grid: per cell, the boxes whose reach-dilated bounding square overlaps the
// cell (2-D difference array, O(boxes + cells)).
int MaxBoxesWithinReach(const OccupancyGrid& grid,
                        const std::vector<WallBox>& boxes, double reach_m);

}  // namespace aio
