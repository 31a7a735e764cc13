#include "planning/navigation/passage.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace aio {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::vector<double> Arclengths(const Path2& path) {
  std::vector<double> s(path.size(), 0.0);
  for (size_t i = 1; i < path.size(); ++i) s[i] = s[i - 1] + Distance(path[i - 1], path[i]);
  return s;
}

double ProjectOnSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

PathPlace NearestPlace(const Path2& path, const std::vector<double>& s, const Vec2& p) {
  PathPlace place;
  place.distance = kInf;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i].position(), b = path[i + 1].position();
    const double t = ProjectOnSegment(a, b, p);
    const double d = (a + t * (b - a) - p).norm();
    if (d < place.distance) {
      place.distance = d;
      place.segment = static_cast<int>(i);
      place.s = s[i] + t * (s[i + 1] - s[i]);
    }
  }
  return place;
}

double PassageWidth(const OccupancyGrid& g, const Vec2& point, const Vec2& along,
                    double cap_m) {
  const Vec2 n = Vec2(-along.y(), along.x()).normalized();
  double width = 0.0;
  for (const double side : {1.0, -1.0}) {
    double d = 0.0;
    for (; d < cap_m; d += g.resolution_m) {
      const Vec2 q = point + side * d * n;
      int cx, cy;
      g.WorldToCell(q.x(), q.y(), &cx, &cy);
      if (!g.InBounds(cx, cy) || g.Occupied(cx, cy)) break;
    }
    width += d;
  }
  return std::min(width, cap_m);
}

WayTree::WayTree(const Costmap& costmap, const Vec2& from, double radius_m,
                 double clearance_m, const std::vector<DynamicObstacle>& people)
    : grid_(&costmap.grid()) {
  const OccupancyGrid& g = *grid_;
  const double res = g.resolution_m;
  const int half = static_cast<int>(std::ceil(radius_m / res)) + 1;
  side_ = 2 * half + 1;
  int fcx, fcy;
  g.WorldToCell(from.x(), from.y(), &fcx, &fcy);
  x0_ = fcx - half;
  y0_ = fcy - half;
  auto traversable = [&](int cx, int cy) {
    if (!g.InBounds(cx, cy) || costmap.CellDistance(cx, cy) < clearance_m) return false;
    const Vec2 c = Centre((cy - y0_) * side_ + (cx - x0_));
    for (const DynamicObstacle& p : people) {
      if ((c - p.position).norm() < p.radius + clearance_m) return false;
    }
    return true;
  };
  std::vector<double> cost(side_ * side_, kInf);
  parent_.assign(side_ * side_, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int start = half * side_ + half;
  cost[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [c, k] = open.top();
    open.pop();
    if (c > cost[k]) continue;
    const int cx = x0_ + k % side_, cy = y0_ + k / side_;
    Cell cell;
    cell.key = k;
    cell.centre = Centre(k);
    cell.way_m = c;
    cell.wall_m = g.InBounds(cx, cy) ? costmap.CellDistance(cx, cy) : -1.0;
    settled_.push_back(cell);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (nx < x0_ || ny < y0_ || nx >= x0_ + side_ || ny >= y0_ + side_) continue;
        const double nc = c + res * ((dx != 0 && dy != 0) ? M_SQRT2 : 1.0);
        const int nk = (ny - y0_) * side_ + (nx - x0_);
        if (nc > radius_m || nc >= cost[nk] || !traversable(nx, ny)) continue;
        cost[nk] = nc;
        parent_[nk] = k;
        open.push({nc, nk});
      }
    }
  }
}

Vec2 WayTree::Centre(int key) const {
  const OccupancyGrid& g = *grid_;
  const int cx = x0_ + key % side_, cy = y0_ + key / side_;
  return Vec2(g.origin_x_m + (cx + 0.5) * g.resolution_m,
              g.origin_y_m + (cy + 0.5) * g.resolution_m);
}

Path2 WayTree::WayTo(const Pose2& from, int key) const {
  std::vector<int> keys;
  for (int k = key; k >= 0; k = parent_[k]) keys.push_back(k);
  std::reverse(keys.begin(), keys.end());
  Path2 way;
  way.push_back(from);
  for (size_t i = 1; i < keys.size(); ++i) {
    const Vec2 p = Centre(keys[i]);
    const Vec2 prev = way.back().position();
    way.push_back({p.x(), p.y(), std::atan2(p.y() - prev.y(), p.x() - prev.x())});
  }
  return way;
}

}  // namespace aio
