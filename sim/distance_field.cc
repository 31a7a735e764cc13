#include "sim/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aio {
namespace {

constexpr double kInf = 1e20;

// 1-D squared distance transform of f (lower envelope of parabolas). For each
// output position q writes the minimum value to d[q] and the source index
// to arg[q].
void Transform1D(const std::vector<double>& f, int n, std::vector<double>* d,
                 std::vector<int>* arg, std::vector<int>* v,
                 std::vector<double>* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kInf) continue;
    double s = -kInf;
    while (k >= 0) {
      const int p = (*v)[k];
      s = ((f[q] + 1.0 * q * q) - (f[p] + 1.0 * p * p)) / (2.0 * (q - p));
      if (s > (*z)[k]) break;
      --k;
    }
    ++k;
    (*v)[k] = q;
    (*z)[k] = k == 0 ? -kInf : s;
    (*z)[k + 1] = kInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) {
      (*d)[q] = kInf;
      (*arg)[q] = 0;
    }
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[k + 1] < q) ++k;
    const int p = (*v)[k];
    (*arg)[q] = p;
    (*d)[q] = 1.0 * (q - p) * (q - p) + f[p];
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid) : grid_(grid) {
  const int w = grid.width, h = grid.height;
  nearest_.assign(static_cast<size_t>(w) * h, -1);
  if (w == 0 || h == 0) return;
  // Pass 1 along x for every row: squared distance and nearest column.
  std::vector<double> colpass(static_cast<size_t>(w) * h);
  std::vector<int> colarg(static_cast<size_t>(w) * h);
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> arg(n), v(n);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool occ = grid.occupied[Index(x, y)] != 0;
      any_occupied_ |= occ;
      f[x] = occ ? 0.0 : kInf;
    }
    Transform1D(f, w, &d, &arg, &v, &z);
    for (int x = 0; x < w; ++x) {
      colpass[Index(x, y)] = d[x];
      colarg[Index(x, y)] = arg[x];
    }
  }
  if (!any_occupied_) return;
  // Pass 2 along y for every column.
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = colpass[Index(x, y)];
    Transform1D(f, h, &d, &arg, &v, &z);
    for (int y = 0; y < h; ++y) {
      const int sy = arg[y];
      nearest_[Index(x, y)] = Index(colarg[Index(x, sy)], sy);
    }
  }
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
