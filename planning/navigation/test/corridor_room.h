#pragma once
// The navigation tests' map: a 14 x 10 m room (0.1 m cells) with a block in
// the middle that leaves a 1.6 m corridor at y 4.2-5.8 through it and,
// unless `closed_above`, a 2 m passage above it (y > 8).

#include "core/occupancy_grid.h"

namespace aio {

inline OccupancyGrid CorridorRoom(bool closed_above = false) {
  OccupancyGrid g;
  g.width = 140;
  g.height = 100;
  g.resolution_m = 0.1;
  g.occupied.assign(g.width * g.height, 0);
  const double top = closed_above ? 10.0 : 8.0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const double cx = (x + 0.5) * 0.1, cy = (y + 0.5) * 0.1;
      const bool border = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      const bool block = cx >= 4.0 && cx <= 10.0 && (cy <= 4.2 || (cy >= 5.8 && cy <= top));
      g.occupied[g.Index(x, y)] = border || block;
    }
  }
  return g;
}

}  // namespace aio
