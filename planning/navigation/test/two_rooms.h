#pragma once
// The door tests' map and people: two 6 x 8 m rooms (x 0-12, y 0-8, 0.05 m
// cells) walled round and joined by a door of `door` in the wall x 5.9-6.1
// centred at y = 4 (no wall when `door` is 0); with `corridor`, a 1.2 m
// wide, 4 m long corridor instead (x 4-8, y 3.4-4.6).

#include <cmath>

#include "core/geometry.h"
#include "core/occupancy_grid.h"

namespace aio {

inline OccupancyGrid TwoRooms(double door, bool corridor = false) {
  OccupancyGrid g;
  g.resolution_m = 0.05;
  g.width = 240;
  g.height = 160;
  g.occupied.assign(g.width * g.height, 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double cx = (x + 0.5) * g.resolution_m, cy = (y + 0.5) * g.resolution_m;
      const bool border = cx < 0.1 || cx > 11.9 || cy < 0.1 || cy > 7.9;
      bool wall;
      if (corridor) {
        wall = cx > 4.0 && cx < 8.0 && std::abs(cy - 4.0) > 0.6;
      } else {
        wall = door > 0.0 && cx > 5.9 && cx < 6.1 && std::abs(cy - 4.0) > door / 2;
      }
      g.occupied[g.Index(x, y)] = border || wall;
    }
  }
  return g;
}

// A person of 0.3 m radius at (x, y) walking at (vx, vy).
inline DynamicObstacle Person(double x, double y, double vx, double vy = 0.0) {
  DynamicObstacle p;
  p.position = Vec2(x, y);
  p.velocity = Vec2(vx, vy);
  p.radius = 0.3;
  return p;
}

}  // namespace aio
