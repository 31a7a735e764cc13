#include "sim/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/distance_transform.h"

namespace aio {

DistanceField::DistanceField(const OccupancyGrid& grid)
    : grid_(grid), nearest_(NearestOccupiedCells(grid)) {
  any_occupied_ = !nearest_.empty() && nearest_[0] >= 0;
}

double DistanceField::EdgeDistance(const Vec2& p) const {
  const double dx = std::min(p.x() - grid_.origin_x_m,
                             grid_.origin_x_m + grid_.width_m() - p.x());
  const double dy = std::min(p.y() - grid_.origin_y_m,
                             grid_.origin_y_m + grid_.height_m() - p.y());
  return std::max(0.0, std::min(dx, dy));
}

bool DistanceField::NearestObstaclePoint(const Vec2& p, Vec2* nearest) const {
  if (!any_occupied_) return false;
  int cx, cy;
  grid_.WorldToCell(p.x(), p.y(), &cx, &cy);
  cx = std::clamp(cx, 0, grid_.width - 1);
  cy = std::clamp(cy, 0, grid_.height - 1);
  const int idx = nearest_[Index(cx, cy)];
  const int ox = idx % grid_.width, oy = idx / grid_.width;
  const double r = grid_.resolution_m;
  const double x0 = grid_.origin_x_m + ox * r, y0 = grid_.origin_y_m + oy * r;
  *nearest = Vec2(std::clamp(p.x(), x0, x0 + r), std::clamp(p.y(), y0, y0 + r));
  return true;
}

double DistanceField::Clearance(const Vec2& p) const {
  int cx, cy;
  grid_.WorldToCell(p.x(), p.y(), &cx, &cy);
  if (!grid_.InBounds(cx, cy)) return 0.0;
  double best = EdgeDistance(p);
  Vec2 q;
  if (NearestObstaclePoint(p, &q)) best = std::min(best, (p - q).norm());
  return best;
}

double DistanceField::CellClearance(int cx, int cy) const {
  if (!grid_.InBounds(cx, cy)) return 0.0;
  return Clearance(grid_.CellCenter(cx, cy));
}

}  // namespace aio
