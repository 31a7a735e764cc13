#include "sim/map_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"

namespace aio {
namespace {

OccupancyGrid MakeGrid(double width_m, double height_m, double res,
                       uint8_t fill) {
  OccupancyGrid g;
  g.width = std::max(1, static_cast<int>(std::lround(width_m / res)));
  g.height = std::max(1, static_cast<int>(std::lround(height_m / res)));
  g.resolution_m = res;
  g.occupied.assign(static_cast<size_t>(g.width) * g.height, fill);
  return g;
}

// Sets every cell whose centre lies in [x0, x1] x [y0, y1] (metres).
void FillRect(double x0, double y0, double x1, double y1, uint8_t value,
              OccupancyGrid* g) {
  const double r = g->resolution_m;
  const int cx0 = std::max(0, static_cast<int>(std::ceil(x0 / r - 0.5)));
  const int cx1 =
      std::min(g->width - 1, static_cast<int>(std::floor(x1 / r - 0.5)));
  const int cy0 = std::max(0, static_cast<int>(std::ceil(y0 / r - 0.5)));
  const int cy1 =
      std::min(g->height - 1, static_cast<int>(std::floor(y1 / r - 0.5)));
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) g->occupied[g->Index(cx, cy)] = value;
  }
}

void FillDisc(double x, double y, double radius, OccupancyGrid* g) {
  const double r = g->resolution_m;
  for (int cy = 0; cy < g->height; ++cy) {
    const double py = (cy + 0.5) * r - y;
    if (std::abs(py) > radius) continue;
    for (int cx = 0; cx < g->width; ++cx) {
      const double px = (cx + 0.5) * r - x;
      if (px * px + py * py <= radius * radius)
        g->occupied[g->Index(cx, cy)] = 1;
    }
  }
}

// Perfect maze on nx x ny rooms: returns, per room, whether the passage to
// the east (bit 0) and to the north (bit 1) is open.
std::vector<uint8_t> CarveMaze(int nx, int ny, std::mt19937_64* rng) {
  std::vector<uint8_t> open(nx * ny, 0);
  std::vector<bool> visited(nx * ny, false);
  std::vector<int> stack = {0};
  visited[0] = true;
  constexpr std::array<std::pair<int, int>, 4> kDirs = {
      {{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  while (!stack.empty()) {
    const int cur = stack.back();
    const int x = cur % nx, y = cur / nx;
    std::array<int, 4> candidates;
    int n = 0;
    for (int d = 0; d < 4; ++d) {
      const int ax = x + kDirs[d].first, ay = y + kDirs[d].second;
      if (ax < 0 || ay < 0 || ax >= nx || ay >= ny) continue;
      if (!visited[ay * nx + ax]) candidates[n++] = d;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int d =
        candidates[std::uniform_int_distribution<int>(0, n - 1)(*rng)];
    const int ax = x + kDirs[d].first, ay = y + kDirs[d].second;
    const int next = ay * nx + ax;
    if (kDirs[d].first != 0) {
      open[std::min(cur, next)] |= 1;  // east passage of the western room
    } else {
      open[kDirs[d].second > 0 ? cur : next] |= 2;  // north of the southern
    }
    visited[next] = true;
    stack.push_back(next);
  }
  return open;
}

}  // namespace

absl::StatusOr<OccupancyGrid> GenerateIndoorMap(
    const proto::IndoorMapSpec& spec, double difficulty, uint64_t seed) {
  if (!(spec.resolution_m() > 0.0)) {
    return absl::InvalidArgumentError("indoor.resolution_m must be > 0");
  }
  const double t = std::clamp(difficulty, 0.0, 1.0);
  const double cw =
      spec.corridor_width_easy_m() +
      t * (spec.corridor_width_hard_m() - spec.corridor_width_easy_m());
  const double wt = spec.wall_thickness_m();
  const double pitch = cw + wt;
  const int nx = static_cast<int>(std::floor((spec.width_m() - wt) / pitch));
  const int ny = static_cast<int>(std::floor((spec.height_m() - wt) / pitch));
  if (!(cw > 0.0) || !(wt > 0.0) || nx < 1 || ny < 1 || nx * ny < 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "indoor: corridor width ", cw, " m + wall_thickness_m ", wt,
        " m leaves fewer than 2 rooms in width_m x height_m = ", spec.width_m(),
        " x ", spec.height_m()));
  }
  std::mt19937_64 rng(seed);
  OccupancyGrid g =
      MakeGrid(spec.width_m(), spec.height_m(), spec.resolution_m(), 1);
  const std::vector<uint8_t> open = CarveMaze(nx, ny, &rng);
  const double ox = 0.5 * (spec.width_m() - (nx * pitch + wt)) + wt;
  const double oy = 0.5 * (spec.height_m() - (ny * pitch + wt)) + wt;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double x0 = ox + i * pitch, y0 = oy + j * pitch;
      const uint8_t o = open[j * nx + i];
      const double x1 = x0 + cw + ((o & 1) ? pitch : 0.0);
      const double y1 = y0 + cw + ((o & 2) ? pitch : 0.0);
      FillRect(x0, y0, x0 + cw, y1, 0, &g);
      FillRect(x0, y0, x1, y0 + cw, 0, &g);
    }
  }
  return g;
}

absl::StatusOr<OccupancyGrid> GenerateOutdoorMap(
    const proto::OutdoorMapSpec& spec, double difficulty, uint64_t seed) {
  if (!(spec.resolution_m() > 0.0)) {
    return absl::InvalidArgumentError("outdoor.resolution_m must be > 0");
  }
  const double t = std::clamp(difficulty, 0.0, 1.0);
  const int count = static_cast<int>(
      std::lround(spec.obstacles_easy() +
                  t * (spec.obstacles_hard() - spec.obstacles_easy())));
  const double size =
      spec.obstacle_size_easy_m() +
      t * (spec.obstacle_size_hard_m() - spec.obstacle_size_easy_m());
  const double border = spec.border_walls() ? spec.border_thickness_m() : 0.0;
  const double w = spec.width_m(), h = spec.height_m();
  if (count < 0 || !(size > 0.0) || w - 2 * border <= 2 * size ||
      h - 2 * border <= 2 * size) {
    return absl::InvalidArgumentError(
        absl::StrCat("outdoor: ", count, " obstacles of size ", size,
                     " m do not fit in width_m x height_m = ", w, " x ", h));
  }
  std::mt19937_64 rng(seed);
  OccupancyGrid g = MakeGrid(w, h, spec.resolution_m(), 0);
  if (border > 0.0) {
    FillRect(0, 0, w, border, 1, &g);
    FillRect(0, h - border, w, h, 1, &g);
    FillRect(0, 0, border, h, 1, &g);
    FillRect(w - border, 0, w, h, 1, &g);
  }
  std::uniform_real_distribution<double> ux(border + size, w - border - size);
  std::uniform_real_distribution<double> uy(border + size, h - border - size);
  std::uniform_real_distribution<double> usize(0.5 * size, size);
  std::bernoulli_distribution is_disc(0.5);
  for (int k = 0; k < count; ++k) {
    const double x = ux(rng), y = uy(rng);
    if (is_disc(rng)) {
      FillDisc(x, y, 0.5 * usize(rng), &g);
    } else {
      const double hx = 0.5 * usize(rng), hy = 0.5 * usize(rng);
      FillRect(x - hx, y - hy, x + hx, y + hy, 1, &g);
    }
  }
  return g;
}

}  // namespace aio
