#pragma once
// A static 2-D occupancy grid in map metres. Row 0 is the lowest y (the
// ROS convention after flipping the image), column 0 the lowest x.

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace aio {

struct OccupancyGrid {
  int width = 0;              // cells along x
  int height = 0;             // cells along y
  double resolution_m = 0.0;  // metres per cell
  double origin_x_m = 0.0;    // world x of the lower-left corner of cell (0, 0)
  double origin_y_m = 0.0;
  std::vector<uint8_t> occupied;  // width * height, 1 = obstacle, row-major

  bool InBounds(int cx, int cy) const {
    return cx >= 0 && cy >= 0 && cx < width && cy < height;
  }
  int Index(int cx, int cy) const { return cy * width + cx; }
  bool Occupied(int cx, int cy) const {
    return !InBounds(cx, cy) || occupied[Index(cx, cy)] != 0;
  }
  // Cell containing world point (x, y); may be out of bounds.
  void WorldToCell(double x, double y, int* cx, int* cy) const {
    *cx = static_cast<int>(std::floor((x - origin_x_m) / resolution_m));
    *cy = static_cast<int>(std::floor((y - origin_y_m) / resolution_m));
  }
  Vec2 CellCenter(int cx, int cy) const {
    return Vec2(origin_x_m + (cx + 0.5) * resolution_m,
                origin_y_m + (cy + 0.5) * resolution_m);
  }
  double width_m() const { return width * resolution_m; }
  double height_m() const { return height * resolution_m; }
  bool OccupiedAt(double x, double y) const {
    int cx, cy;
    WorldToCell(x, y, &cx, &cy);
    return Occupied(cx, cy);
  }
};

}  // namespace aio
