#pragma once
// Small hand-made maps for the global planner tests.

#include <utility>

#include "perception/costmap.h"

namespace aio {
namespace testing_maps {

inline OccupancyGrid Empty(int w, int h, double res) {
  OccupancyGrid g;
  g.width = w;
  g.height = h;
  g.resolution_m = res;
  g.occupied.assign(w * h, 0);
  return g;
}

inline void FillBox(OccupancyGrid* g, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) g->occupied[g->Index(x, y)] = 1;
  }
}

// Outline of the box [x0, x1] x [y0, y1] (cells), one cell thick.
inline void Ring(OccupancyGrid* g, int x0, int y0, int x1, int y1) {
  FillBox(g, x0, y0, x1, y0);
  FillBox(g, x0, y1, x1, y1);
  FillBox(g, x0, y0, x0, y1);
  FillBox(g, x1, y0, x1, y1);
}

inline Costmap MakeCostmap(const OccupancyGrid& g, double min_distance_m,
                           double inflation_m) {
  perception::PerceptionConfig config;
  config.set_min_distance_m(min_distance_m);
  config.set_inflation_m(inflation_m);
  return *Costmap::Create(g, config);
}

}  // namespace testing_maps
}  // namespace aio
