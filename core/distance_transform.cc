#include "core/distance_transform.h"

#include <algorithm>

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

std::vector<int32_t> NearestOccupiedCells(const OccupancyGrid& grid) {
  const int w = grid.width, h = grid.height;
  std::vector<int32_t> nearest(static_cast<size_t>(w) * h, -1);
  if (w == 0 || h == 0) return nearest;
  // Pass 1 along x for every row: squared distance and nearest column.
  std::vector<double> colpass(static_cast<size_t>(w) * h);
  std::vector<int> colarg(static_cast<size_t>(w) * h);
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> arg(n), v(n);
  bool any_occupied = false;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool occ = grid.occupied[grid.Index(x, y)] != 0;
      any_occupied |= occ;
      f[x] = occ ? 0.0 : kInf;
    }
    Transform1D(f, w, &d, &arg, &v, &z);
    for (int x = 0; x < w; ++x) {
      colpass[grid.Index(x, y)] = d[x];
      colarg[grid.Index(x, y)] = arg[x];
    }
  }
  if (!any_occupied) return nearest;
  // Pass 2 along y for every column.
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f[y] = colpass[grid.Index(x, y)];
    Transform1D(f, h, &d, &arg, &v, &z);
    for (int y = 0; y < h; ++y) {
      const int sy = arg[y];
      nearest[grid.Index(x, y)] = grid.Index(colarg[grid.Index(x, sy)], sy);
    }
  }
  return nearest;
}

}  // namespace aio
