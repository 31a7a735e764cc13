#include "planning/global/grid_reachability.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace aio {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

}  // namespace

std::vector<int> EscapeLethalBand(const Costmap& costmap, int cell) {
  const OccupancyGrid& g = costmap.grid();
  const int n = g.width * g.height;
  if (cell < 0 || cell >= n || g.occupied[cell]) return {};
  const int x0 = cell % g.width, y0 = cell / g.width;
  if (!costmap.LethalCell(x0, y0)) return {cell};
  // Dijkstra through non-occupied cells until the first non-lethal one.
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[cell] = 0.0;
  open.push({0.0, cell});
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist[c]) continue;
    const int cx = c % g.width, cy = c / g.width;
    if (!costmap.LethalCell(cx, cy)) {
      std::vector<int> chain;
      for (int k = c; k != -1; k = parent[k]) chain.push_back(k);
      std::reverse(chain.begin(), chain.end());
      return chain;
    }
    for (int i = 0; i < 8; ++i) {
      const int nx = cx + kDx[i], ny = cy + kDy[i];
      if (!g.InBounds(nx, ny) || g.occupied[g.Index(nx, ny)]) continue;
      const int nc = g.Index(nx, ny);
      const double nd = d + (i < 4 ? 1.0 : M_SQRT2);
      if (nd < dist[nc]) {
        dist[nc] = nd;
        parent[nc] = c;
        open.push({nd, nc});
      }
    }
  }
  return {};
}

bool NonLethalConnected(const Costmap& costmap, int from, int to) {
  const OccupancyGrid& g = costmap.grid();
  const int n = g.width * g.height;
  if (from < 0 || from >= n || to < 0 || to >= n) return false;
  if (from == to) return true;
  std::vector<uint8_t> seen(n, 0);
  std::vector<int> stack = {from};
  seen[from] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int cx = c % g.width, cy = c / g.width;
    for (int i = 0; i < 8; ++i) {
      const int nx = cx + kDx[i], ny = cy + kDy[i];
      if (!g.InBounds(nx, ny)) continue;
      const int nc = g.Index(nx, ny);
      if (seen[nc] || costmap.LethalCell(nx, ny)) continue;
      if (nc == to) return true;
      seen[nc] = 1;
      stack.push_back(nc);
    }
  }
  return false;
}

}  // namespace aio
