#pragma once
// Exact Euclidean distance from every cell of an OccupancyGrid to the nearest
// occupied cell (Felzenszwalb-Huttenlocher separable transform), with the
// nearest occupied cell itself, so that callers get both a clearance and a
// direction away from the nearest wall. The area outside the grid counts as
// free here; Clearance() adds the distance to the grid edge separately.

#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/occupancy_grid.h"

namespace aio {

class DistanceField {
 public:
  explicit DistanceField(const OccupancyGrid& grid);

  // Distance in metres from the centre of cell (cx, cy) to the boundary of
  // the nearest occupied cell (0 inside an occupied cell), also limited by the
  // distance to the grid edge. Out-of-bounds cells read 0.
  double CellClearance(int cx, int cy) const;

  // Clearance of a world point: distance to the nearest occupied cell's
  // square (found via the cell containing the point) and to the grid edge.
  double Clearance(const Vec2& p) const;

  // Nearest point on the nearest occupied cell to `p`; false when the grid
  // has no occupied cell. The vector p - *nearest points away from the wall.
  bool NearestObstaclePoint(const Vec2& p, Vec2* nearest) const;

  const OccupancyGrid& grid() const { return grid_; }

 private:
  int Index(int cx, int cy) const { return cy * grid_.width + cx; }
  double EdgeDistance(const Vec2& p) const;

  OccupancyGrid grid_;
  bool any_occupied_ = false;
  std::vector<int32_t> nearest_;  // flat index of the nearest occupied cell
};

}  // namespace aio
