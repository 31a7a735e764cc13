#include "sim/wall_boxes.h"

#include <algorithm>
#include <cmath>

namespace aio {

std::vector<WallBox> MergeOccupiedCells(const OccupancyGrid& g) {
  std::vector<WallBox> boxes;
  std::vector<bool> used(g.occupied.size(), false);
  const auto take = [&](int x, int y) {
    const int i = g.Index(x, y);
    return g.occupied[i] != 0 && !used[i];
  };
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      if (!take(x, y)) continue;
      int x1 = x;
      while (x1 + 1 < g.width && take(x1 + 1, y)) ++x1;
      int y1 = y;
      while (y1 + 1 < g.height) {
        bool same = (x == 0 || !take(x - 1, y1 + 1)) &&
                    (x1 + 1 == g.width || !take(x1 + 1, y1 + 1));
        for (int cx = x; cx <= x1 && same; ++cx) same = take(cx, y1 + 1);
        if (!same) break;
        ++y1;
      }
      for (int cy = y; cy <= y1; ++cy) {
        for (int cx = x; cx <= x1; ++cx) used[g.Index(cx, cy)] = true;
      }
      const double r = g.resolution_m;
      WallBox b;
      b.half_x_m = 0.5 * (x1 - x + 1) * r;
      b.half_y_m = 0.5 * (y1 - y + 1) * r;
      b.center_x_m = g.origin_x_m + x * r + b.half_x_m;
      b.center_y_m = g.origin_y_m + y * r + b.half_y_m;
      boxes.push_back(b);
    }
  }
  return boxes;
}

double DistanceToBox(const WallBox& b, double x, double y) {
  const double dx = std::max(0.0, std::abs(x - b.center_x_m) - b.half_x_m);
  const double dy = std::max(0.0, std::abs(y - b.center_y_m) - b.half_y_m);
  return std::hypot(dx, dy);
}

int MaxBoxesWithinReach(const OccupancyGrid& g,
                        const std::vector<WallBox>& boxes, double reach_m) {
  if (g.width <= 0 || g.height <= 0) return 0;
  const int w = g.width + 1;
  std::vector<int> diff(static_cast<size_t>(w) * (g.height + 1), 0);
  const double r = g.resolution_m;
  for (const WallBox& b : boxes) {
    const auto cell = [&](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / r)), 0,
                        n - 1);
    };
    const int x0 =
        cell(b.center_x_m - b.half_x_m - reach_m, g.origin_x_m, g.width);
    const int x1 =
        cell(b.center_x_m + b.half_x_m + reach_m, g.origin_x_m, g.width);
    const int y0 =
        cell(b.center_y_m - b.half_y_m - reach_m, g.origin_y_m, g.height);
    const int y1 =
        cell(b.center_y_m + b.half_y_m + reach_m, g.origin_y_m, g.height);
    ++diff[y0 * w + x0];
    --diff[y0 * w + x1 + 1];
    --diff[(y1 + 1) * w + x0];
    ++diff[(y1 + 1) * w + x1 + 1];
  }
  int best = 0;
  for (int y = 0; y < g.height; ++y) {  // 2-D prefix sum in place
    for (int x = 0; x < g.width; ++x) {
      int v = diff[y * w + x];
      if (x > 0) v += diff[y * w + x - 1];
      if (y > 0) v += diff[(y - 1) * w + x];
      if (x > 0 && y > 0) v -= diff[(y - 1) * w + x - 1];
      diff[y * w + x] = v;
      best = std::max(best, v);
    }
  }
  return best;
}

}  // namespace aio
